"""The fwuav command line: one subcommand per user task.

Run through ``./fwuav``, which prepares the venv and the colcon workspace first. This module imports
only the standard library at the top, so that ``--help`` and usage errors work before any set-up;
each subcommand imports what it needs when it runs.
"""
from __future__ import annotations

import signal
import sys

try:
    import argparse
    import os
    import re
    import subprocess
    from pathlib import Path
except KeyboardInterrupt:  # Ctrl-C while Python is still importing (as in main, below: nothing was done)
    print("\nfwuav: interrupted (SIGINT) before the command started", file=sys.stderr)
    sys.exit(130)

ROOT = Path(__file__).resolve().parent.parent
HELP_PRINTED = 100  # exit status of --parse-only when help was shown (see ./fwuav)


def cmd_build(args: argparse.Namespace) -> int:
    """The launcher already rebuilt the workspace (forced for this command)."""
    print(f"workspace built: {ROOT / 'fwuav_ws' / 'install'}")
    return 0


def cmd_test(args: argparse.Namespace) -> int:
    """Run every unit test of the packages and the headless integration tests with pytest."""
    paths = sorted(str(p) for p in (ROOT / "fwuav_ws" / "src").glob("*/test")) + [str(ROOT / "tests")]
    if any(Path(a.split("::")[0]).exists() for a in args.pytest_args if not a.startswith("-")):
        paths = []  # the user named what to run
    cmd = [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", *paths, *args.pytest_args]
    print("running: " + " ".join(cmd[2:]), flush=True)
    return subprocess.call(cmd, cwd=ROOT)


def cmd_shell(args: argparse.Namespace) -> int:
    """Replace this process by an interactive shell with the venv and the workspace sourced."""
    import tempfile

    venv_bin = Path(sys.executable).parent
    # ~/.bashrc may put other Pythons (pyenv shims) first on PATH: put the venv back in front after it.
    rc = tempfile.NamedTemporaryFile("w", prefix="fwuav-shell-", suffix=".rc", delete=False)
    rc.write('[ -f ~/.bashrc ] && . ~/.bashrc\n'
             f'export PATH="{venv_bin}:$PATH"\n'
             'PS1="(fwuav) $PS1"\n')
    rc.close()
    env = "venv" if os.environ.get("VIRTUAL_ENV") else f"ROS 2 {os.environ.get('ROS_DISTRO', '')}".strip()
    print(f"fwuav shell: {env} and fwuav_ws sourced; DDS discovery range "
          f"{os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE')}. 'exit' to leave.")
    os.execvp("bash", ["bash", "--rcfile", rc.name, "-i"])
    return 0  # not reached


def cmd_exec(args: argparse.Namespace) -> int:
    """Replace this process by ``CMD ARGS...`` in the project's environment (the venv or the sourced
    ROS 2 first on PATH, the workspace sourced, DDS on this host): the non-interactive form of
    ``shell``, for scripts and batch systems (a Dask scheduler or worker on a cluster node)."""
    command = list(args.command)
    if command[:1] == ["--"]:
        command = command[1:]
    if not command:
        print("fwuav exec: no command given; usage: ./fwuav exec -- CMD [ARGS...]", file=sys.stderr)
        return 2
    os.environ["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"
    try:
        os.execvp(command[0], command)
    except FileNotFoundError:
        print(f"fwuav exec: {command[0]}: command not found (PATH starts with {Path(sys.executable).parent})",
              file=sys.stderr)
        return 127
    except PermissionError:
        print(f"fwuav exec: {command[0]}: not executable", file=sys.stderr)
        return 126
    return 0  # not reached


#: The commands that live in the packages, one verb module each (``add_arguments``, ``main``).
VERBS = (
    "fwuav_mpc.verb.demo", "fwuav_mpc.verb.mpc", "fwuav_mpc.verb.controller", "fwuav_sim.verb.hover", "fwuav_sim.verb.orbit",
    "fwuav_sim.verb.sensitivity",
    "fwuav_sim.verb.abdomen_study", "fwuav_sim.verb.simulate", "fwuav_sim.verb.sim", "fwuav_sim.verb.record",
    "fwuav_sim.verb.replay", "fwuav_sim.verb.plot", "fwuav_mpc.verb.bench", "fwuav_mpc.verb.campaign",
    "fwuav_mpc.verb.campaign_plot", "fwuav_mpc.verb.fig4_replay", "fwuav_mpc.verb.train", "fwuav_mpc.verb.wind", "fwuav_mpc.verb.sensing",
)
# Before the workspace is built (--help, usage errors) the verbs are read from the sources; a verb
# module imports only the standard library at its top.
sys.path += [str(ROOT / "fwuav_ws" / "src" / pkg) for pkg in ("fwuav_sim", "fwuav_mpc")]


class Parser(argparse.ArgumentParser):
    """argparse with a usage error in one line (no usage block), the nearest option or command named
    when a word is misspelled, and where to read the rest: ``./fwuav demo --peroids 3`` says
    "fwuav demo: error: unrecognized arguments: --peroids 3 (did you mean --periods?); ./fwuav demo --help
    lists the options". Subcommand parsers are of this class too (argparse makes them of their parent's)."""

    #: A value that is a vector starting with a minus sign (``--wind -0.5,0,0``, ``--velocity -0.1,0,0``) is a
    #: value, as a negative number is: argparse takes "-0.5,0,0" for an unknown option otherwise. (Its
    #: negative-number pattern is an attribute of the parser, read where it tells options from values.)
    NEGATIVE_VALUE = re.compile(r"^-\d+$|^-\d*\.\d+$|^-[0-9.]+(?:[eE][-+]?\d+)?(?:,[-+]?[0-9.]+(?:[eE][-+]?\d+)?)+$")

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = self.NEGATIVE_VALUE

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}{self.suggestion(message)}; ./{self.prog} --help lists the "
                     f"{'commands' if self.prog == 'fwuav' else 'options'}\n")

    def suggestion(self, message: str) -> str:
        import difflib

        m = re.search(r"unrecognized arguments: (\S+)", message)
        if m and m.group(1).startswith("-"):
            word, known = m.group(1).split("=")[0], [o for o in self._option_string_actions if o.startswith("--")]
        else:
            m = re.search(r"invalid choice: '([^']*)'", message)
            if not m:
                return ""
            action = next((a for a in self._actions if a.choices and m.group(1) not in a.choices
                           and f"'{m.group(1)}'" in message), None)
            word, known = m.group(1), [str(c) for c in action.choices] if action else []
        close = difflib.get_close_matches(word, known, n=1, cutoff=0.6)
        return f" (did you mean {close[0]}?)" if close else ""


def build_parser() -> argparse.ArgumentParser:
    import importlib

    parser = Parser(
        prog="fwuav",
        description="Simulate and control a Monarch-like flapping-wing UAV (ROS 2).",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("build", help="(re)build the colcon workspace fwuav_ws")
    p.set_defaults(func=cmd_build)

    p = sub.add_parser("test", help="run all unit and headless integration tests (pytest)",
                       description="Extra arguments (e.g. -k EXPR, -x) are passed on to pytest.")
    p.set_defaults(func=cmd_test)

    p = sub.add_parser("shell", help="an interactive shell with the workspace sourced")
    p.set_defaults(func=cmd_shell)

    p = sub.add_parser("exec", help="run CMD ARGS... in the project's environment (scripts, batch jobs)",
                       description="Runs CMD with the venv (or the sourced ROS 2) first on PATH and the workspace "
                                   "sourced, as inside ./fwuav shell, without a shell: e.g. "
                                   "./fwuav exec -- dask worker tcp://HOST:8786")
    p.add_argument("command", nargs=argparse.REMAINDER, metavar="-- CMD [ARGS...]")
    p.set_defaults(func=cmd_exec)

    for name in VERBS:
        verb = importlib.import_module(name)
        p = sub.add_parser(verb.NAME, help=verb.HELP, description=getattr(verb, "DESCRIPTION", None))
        verb.add_arguments(p)
        p.set_defaults(func=verb.main)
    parser.set_defaults(verb_parsers=sub.choices)
    return parser


#: Exit status after SIGINT (Ctrl-C) and SIGTERM: 128 + the signal number, as a shell reports it.
INTERRUPTED = {signal.SIGINT: 130, signal.SIGTERM: 143}


def run_verb(args: argparse.Namespace) -> int:
    """``args.func(args)`` with SIGTERM taking Ctrl-C's path (whatever SIGINT handler is in place
    then: Python's KeyboardInterrupt, the engine's deferral, a node's stop flag), and an interrupt
    that reaches this level ended in one line and 130 (143 after SIGTERM), without a traceback."""
    got: list[int] = []

    def on_term(signum, frame):
        got.append(signum)
        handler = signal.getsignal(signal.SIGINT)
        if callable(handler):
            handler(signal.SIGINT, frame)
        else:
            raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_term)
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        # A shell starts a background job with SIGINT ignored. The nodes a verb starts stop on SIGINT
        # regardless (each installs its own handler, as rclpy does), so a SIGINT to the group must stop
        # the verb as well: otherwise it carries on without its nodes and reports a failed flight.
        signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        rc = int(args.func(args) or 0)
    except KeyboardInterrupt:
        sig = signal.SIGTERM if got else signal.SIGINT
        print(f"\nfwuav {args.command}: interrupted ({sig.name})", file=sys.stderr, flush=True)
        return INTERRUPTED[sig]
    return INTERRUPTED[signal.SIGTERM] if got and rc == INTERRUPTED[signal.SIGINT] else rc


def main(argv: list[str]) -> int:
    parse_only = bool(argv) and argv[0] == "--parse-only"
    if parse_only:
        argv = argv[1:]
    parser = build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if extra and getattr(args, "command", None) != "test":  # the verb's own usage, not the top level's
            args.verb_parsers[args.command].error("unrecognized arguments: " + " ".join(extra))
        args.pytest_args = extra
    except SystemExit as exc:  # argparse: 0 after --help, 2 on a usage error
        return HELP_PRINTED if (parse_only and exc.code == 0) else int(exc.code or 0)
    if parse_only:
        return 0
    return run_verb(args)


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:  # before the verb ran (reading the command line): nothing was done
        print("\nfwuav: interrupted (SIGINT) before the command started", file=sys.stderr)
        sys.exit(INTERRUPTED[signal.SIGINT])
