"""The front door and the docs stay true: every relative link and image of README.md and docs/
resolves (a file, and a heading when the link names one), and every ``./fwuav`` command line shown
in them parses with the real argument parser (``--help`` level: nothing runs). A synopsis such as
``./fwuav demo [--periods N]`` is checked for its option names.

Static: no ROS, no build (cli/fwuav_cli.py reads the verbs from the sources).
"""
from __future__ import annotations

import argparse
import contextlib
import importlib.util
import io
import re
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "docker" / "README.md"]
#: [text](target) and ![alt](target); the target ends at the first blank or closing parenthesis.
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
#: Inline code spans.
CODE_SPAN = re.compile(r"`([^`\n]+)`")
#: What marks a synopsis rather than a command line: optional parts, alternatives, ellipses, a
#: placeholder in capitals (``-o DIR``, ``--rate R``).
SYNOPSIS = re.compile(r"[\[\]|…<>]|\.\.\.|(?<![\w$/.:-])[A-Z][A-Z0-9_]*(?![\w/.:-])")


def _rel(p: Path) -> str:
    return str(p.relative_to(ROOT))


def _outside_code(text: str) -> str:
    """The text without fenced or indented code blocks (links there are not links)."""
    out, fenced = [], False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if not fenced and not line.startswith("    "):
            out.append(line)
    return "\n".join(out)


def _slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, blanks to hyphens."""
    text = re.sub(r"[`*]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def _anchors(page: Path) -> set[str]:
    return {_slug(m.group(1)) for m in re.finditer(r"^#{1,6} (.+)$", page.read_text(), re.M)}


def _links() -> list[tuple[str, str]]:
    out = []
    for page in PAGES:
        for m in LINK.finditer(_outside_code(page.read_text())):
            target = m.group(1)
            if not re.match(r"^[a-z]+:", target):  # http:, https:, mailto: are not checked here
                out.append((_rel(page), target))
    return out


def test_the_pages_link_to_each_other():
    """The check below has something to check: the README links to the docs and shows an image."""
    links = _links()
    assert sum(1 for page, t in links if page == "README.md" and t.startswith("docs/")) >= 8
    assert any(page == "README.md" and t.endswith(".png") for page, t in links)


@pytest.mark.parametrize("page, target", _links())
def test_every_relative_link_resolves(page, target):
    path, _, anchor = target.partition("#")
    where = (ROOT / page).parent / path if path else ROOT / page
    assert where.exists(), f"{page}: link to {target}: {where} does not exist"
    if anchor:
        assert where.suffix == ".md", f"{page}: {target}: an anchor into a file that is not a page"
        assert anchor in _anchors(where), f"{page}: {target}: no heading with anchor #{anchor} in {path or page}"


def test_the_slug_is_githubs():
    assert _slug("The model-predictive controller (`fwuav_mpc`)") == "the-model-predictive-controller-fwuav_mpc"
    assert _slug("8.1 Robustness campaign") == "81-robustness-campaign"


# -- command lines -----------------------------------------------------------------------------------
def _cli():
    spec = importlib.util.spec_from_file_location("fwuav_cli_for_docs", ROOT / "cli" / "fwuav_cli.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _command_lines() -> list[tuple[str, str]]:
    """Every ``./fwuav ...`` in a code block or an inline code span, as (page, line)."""
    out = []
    for page in PAGES:
        text = page.read_text()
        for m in CODE_SPAN.finditer(text):
            if m.group(1).startswith("./fwuav"):
                out.append((_rel(page), m.group(1)))
        fenced = False
        for line in text.splitlines():
            if line.lstrip().startswith("```"):
                fenced = not fenced
                continue
            stripped = line.strip()
            if (fenced or line.startswith("    ")) and stripped.startswith("./fwuav"):
                out.append((_rel(page), stripped))
    return sorted(set(out))


def _words(line: str) -> list[str]:
    """The arguments after ./fwuav, as a shell would split them: comments dropped, a $(...) as one
    word, and the line cut at the first shell operator (a pipe, &&, ;, a redirection)."""
    line = re.sub(r"\$\([^)]*\)", "SUBSTITUTED", line)
    lexer = shlex.shlex(line, posix=True, punctuation_chars=";&|<>")
    lexer.whitespace_split = True
    lexer.commenters = "#"
    words = []
    for w in lexer:
        if w and set(w) <= set(";&|<>"):
            break
        words.append(w)
    return words[1:]


def _subparser(parser: argparse.ArgumentParser, verb: str) -> argparse.ArgumentParser:
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert verb in sub.choices, f"no command {verb!r} (commands: {', '.join(sub.choices)})"
    return sub.choices[verb]


def test_there_are_command_lines_and_synopses():
    lines = _command_lines()
    assert sum(1 for _, line in lines if not SYNOPSIS.search(line)) >= 20
    assert sum(1 for _, line in lines if SYNOPSIS.search(line)) >= 5


@pytest.mark.parametrize("page, line", _command_lines())
def test_every_command_line_parses(page, line):
    """A command line parses as ./fwuav would parse it (the same parse_known_args and the same rule
    for extra arguments); a synopsis names only options its command has."""
    cli = _cli()
    words = _words(line)
    if not words or words[0].startswith("-"):
        assert words in ([], ["--help"]), f"{page}: `{line}`"
        return
    if len(words) == 1:  # `./fwuav campaign` in a sentence names the command
        _subparser(cli.build_parser(), words[0])
        return
    if words[0] == "COMMAND":  # `./fwuav COMMAND --help`: any command
        assert words[1:] in ([], ["--help"]), f"{page}: `{line}`"
        return
    if SYNOPSIS.search(line):
        options = _subparser(cli.build_parser(), words[0])._option_string_actions
        unknown = [w for w in re.findall(r"(?<![\w-])(--?[a-zA-Z][\w-]*)", line)
                   if w not in options and w != "--ros-args"]
        assert not unknown, f"{page}: `{line}`: {words[0]} has no option {', '.join(unknown)}"
        return
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = cli.main(["--parse-only", *words])
    assert code in (0, cli.HELP_PRINTED), f"{page}: `{line}` does not parse:\n{err.getvalue()}"


def test_the_command_check_can_fail():
    cli = _cli()
    with contextlib.redirect_stderr(io.StringIO()):
        assert cli.main(["--parse-only", "demo", "--perods", "3"]) == 2
        assert cli.main(["--parse-only", "demo", "--periods", "0"]) == 2
    assert _words("./fwuav campaign --scheduler $(jq -r .address f) -o d  # comment") == \
        ["campaign", "--scheduler", "SUBSTITUTED", "-o", "d"]
    assert _words("./fwuav record -o runs/x & sleep 1") == ["record", "-o", "runs/x"]
    assert SYNOPSIS.search("./fwuav replay DIR --rate R") and SYNOPSIS.search("./fwuav demo [--periods N]")
    assert not SYNOPSIS.search("./fwuav campaign --scheduler tcp://HEAD:8786 --runs 5000 -o runs/c5000")
    assert not SYNOPSIS.search("./fwuav test -k orbit -x")


# -- the Python shown in the README ----------------------------------------------------------------
def _python_blocks(page: Path) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", page.read_text(), re.M | re.S)


def test_the_readmes_python_runs_without_ros():
    """The README's Python example runs as shown, in a fresh interpreter with the two package
    sources on the path and rclpy made unimportable; its closed loop lowers the error fivefold."""
    import os
    import subprocess
    import sys

    blocks = _python_blocks(ROOT / "README.md")
    assert blocks, "the README shows how to use the model from Python"
    guard = ("import sys\n"
             "class NoRos:\n"
             "    def find_spec(self, name, path=None, target=None):\n"
             "        if name.split('.')[0] in ('rclpy', 'fwuav_msgs'):\n"
             "            raise ImportError('no ROS here: ' + name)\n"
             "sys.meta_path.insert(0, NoRos())\n")
    check = "\nassert flight.status is None and flight.errors[-1] < flight.errors[0] / 5, flight\nprint('ok')\n"
    src = ROOT / "fwuav_ws" / "src"
    env = {**os.environ, "PYTHONPATH": f"{src / 'fwuav_sim'}:{src / 'fwuav_mpc'}"}
    r = subprocess.run([sys.executable, "-c", guard + "\n".join(blocks) + check], capture_output=True,
                       text=True, env=env, cwd=ROOT, timeout=600)
    assert r.returncode == 0 and r.stdout.strip().endswith("ok"), r.stdout + r.stderr
