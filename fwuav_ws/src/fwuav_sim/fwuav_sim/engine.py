"""Map a pure function over work items on Dask distributed: an embedded local cluster or a given
scheduler; results are yielded as they finish, with a progress line, and Ctrl-C stops cleanly.

Used by the robustness campaign (fwuav_mpc/campaign.py) and meant for the hover multistart
(studies/multistart.py). No scheduler or sockets of our own: the local cluster is Dask's
``LocalCluster`` (one worker process per core, one thread each, bound to 127.0.0.1, no
dashboard); ``scheduler='tcp://HOST:PORT'`` connects to a cluster started with Dask's own
``dask scheduler`` / ``dask worker``.

The function and its items must be picklable and the function must be pure (its result depends
on the item only): which worker runs an item, and in which order items finish, must not matter.
"""
from __future__ import annotations

import logging
import os
import re
import signal
import sys
import threading
import time
import traceback
import uuid
from typing import Any, Callable, Iterable, Iterator, NamedTuple

#: Accepted scheduler addresses: Dask's tcp:// or tls:// with a host and a port.
ADDRESS = re.compile(r"^(tcp|tls)://(\[[0-9a-fA-F:.]+\]|[A-Za-z0-9_.-]+):(\d{1,5})$")


class EngineError(RuntimeError):
    """The engine cannot start or reach its scheduler; the message names the address or setting."""


def check_address(address: str) -> str:
    """The address if it has Dask's form tcp://HOST:PORT (or tls://), else EngineError naming it."""
    m = ADDRESS.match(address or "")
    if not m or not (0 < int(m.group(3)) < 65536):
        raise EngineError(f"--scheduler {address!r}: expected a Dask scheduler address tcp://HOST:PORT")
    return address


class Done(NamedTuple):
    """One finished item: its index in the submitted sequence, the item, the function's result,
    and error (None, or the text of the exception the function raised on the worker)."""

    index: int
    item: Any
    result: Any
    error: str | None


def _task_error(exc: BaseException) -> str:
    return "".join(traceback.format_exception_only(type(exc), exc)).strip()


def _rss_bytes() -> int:
    import psutil

    return int(psutil.Process().memory_info().rss)


#: How often [s] a waiting ``map_unordered`` or ``first_done`` looks for finished items.
POLL_S = 0.05
#: Items submitted ahead per worker (map_unordered), and at least this many in all.
IN_FLIGHT_PER_WORKER, IN_FLIGHT_MIN = 4, 16
#: How often [s] map_unordered looks at the number of workers again to size its window.
WINDOW_REFRESH_S = 2.0


class SigintLatch:
    """``with SigintLatch() as latch:``: SIGINT as Python's default (KeyboardInterrupt at once), that also
    sets ``hit``; then ``latch.check()`` raises one that Python swallowed.

    Why: Python only reports an exception raised inside a gc callback (``sys.unraisablehook``: "Exception
    ignored in ..." and a traceback), and the scheduler of the embedded cluster, in this process, registers
    one (distributed.gc.GCDiagnosis) that runs at every full collection: a Ctrl-C or SIGTERM landing there
    was lost, with a traceback on the terminal (measured: a campaign flew on for 2 minutes after its
    SIGTERM, tests/test_interrupts.py). While the latch is in place, such a KeyboardInterrupt is not
    reported (it is raised at ``check``). Changes nothing outside the main thread or when SIGINT is not at
    Python's default (ignored, or the caller's own handler)."""

    def __init__(self) -> None:
        self.hit = False
        self._old = None
        self._old_hook = None

    def _handle(self, signum, frame) -> None:
        self.hit = True
        raise KeyboardInterrupt

    def _unraisable(self, unraisable) -> None:
        if not (self.hit and issubclass(unraisable.exc_type, KeyboardInterrupt)):
            self._old_hook(unraisable)

    def __enter__(self) -> "SigintLatch":
        if threading.current_thread() is threading.main_thread() and \
                signal.getsignal(signal.SIGINT) is signal.default_int_handler:
            self._old = signal.signal(signal.SIGINT, self._handle)
            self._old_hook, sys.unraisablehook = sys.unraisablehook, self._unraisable
        return self

    def __exit__(self, *exc) -> None:
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)
            if sys.unraisablehook == self._unraisable:  # not replaced since
                sys.unraisablehook = self._old_hook
            self._old = self._old_hook = None

    def check(self) -> None:
        """KeyboardInterrupt if SIGINT came while the latch was in place and its KeyboardInterrupt has not
        ended the block (Python swallowed it)."""
        if self.hit:
            raise KeyboardInterrupt


class DeferredSigint:
    """``with DeferredSigint() as sigint: <one blocking Dask call>`` then ``sigint.check()``: while the
    block runs, SIGINT in the main thread only sets ``hit``; ``check()`` raises KeyboardInterrupt.

    Why: a KeyboardInterrupt raised inside distributed's ``sync()`` (every blocking Client call)
    before its coroutine has started makes its cancel callback fail with a NameError, which tornado
    logs as a traceback on the user's terminal (distributed 2026.11.0, ``utils.sync.cancel``). Only
    those calls are wrapped (``_blocking``); waiting between them is a plain ``time.sleep`` poll, which
    a Ctrl-C interrupts at once. Outside the main thread, or when SIGINT is neither Python's default
    handler nor another DeferredSigint's (ignored, or the caller's own), nothing is changed; inside
    another DeferredSigint, ``check()`` also sees the outer one's signal.
    """

    def __init__(self) -> None:
        self.hit = False
        self._old = None
        self._outer: DeferredSigint | None = None

    def _handle(self, signum, frame) -> None:
        self.hit = True

    def __enter__(self) -> "DeferredSigint":
        if threading.current_thread() is not threading.main_thread():
            return self
        current = signal.getsignal(signal.SIGINT)
        if current is signal.default_int_handler or isinstance(getattr(current, "__self__", None), SigintLatch):
            self._old = signal.signal(signal.SIGINT, self._handle)
        elif isinstance(getattr(current, "__self__", None), DeferredSigint):
            self._outer = current.__self__
        return self

    def __exit__(self, *exc) -> None:
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)
            self._old = None

    def check(self) -> None:
        """KeyboardInterrupt if SIGINT arrived since the block began."""
        if self.hit or (self._outer is not None and self._outer.hit):
            raise KeyboardInterrupt


def _blocking(call: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """``call(*args, **kwargs)``, a short blocking Client call, with a Ctrl-C meanwhile raised when it
    has returned or raised (KeyboardInterrupt then replaces its exception)."""
    with DeferredSigint() as sigint:
        try:
            return call(*args, **kwargs)
        finally:
            sigint.check()


def first_done(futures: set) -> tuple[set, set]:
    """(done, not done) once one of the futures (Dask's or concurrent.futures') has finished; waits by
    polling ``done()`` (no Dask call) every ``POLL_S``, where a Ctrl-C that Python swallowed meanwhile is
    raised (SigintLatch)."""
    with SigintLatch() as latch:
        while not any(f.done() for f in futures):
            latch.check()
            time.sleep(POLL_S)
    done = {f for f in futures if f.done()}
    return done, set(futures) - done


def result_of(future: Any) -> Any:
    """``future.result()`` (Dask's or concurrent.futures'), waiting as ``first_done`` does."""
    first_done({future})
    return _blocking(future.result)


#: What ``code_identity`` hashes: the Python sources of the two packages, by path inside each package.
_PACKAGES = ("fwuav_sim", "fwuav_mpc")

#: Source of the probe a scheduler or worker runs: defined in a module of its own that no process
#: has (cloudpickle then sends it by value), so that it also runs where fwuav is not importable,
#: and says why. It computes code_identity as below.
_PROBE_SOURCE = '''
def probe(packages=%r):
    import hashlib, importlib, os
    h, roots = hashlib.sha256(), []
    try:
        for name in packages:
            root = os.path.dirname(os.path.realpath(importlib.import_module(name).__file__))
            roots.append(root)
            for folder, _, files in sorted(os.walk(root, followlinks=True)):
                for f in sorted(files):
                    if f.endswith(".py"):
                        path = os.path.join(folder, f)
                        h.update(os.path.relpath(path, os.path.dirname(root)).encode() + b"\\0")
                        with open(path, "rb") as fh:
                            h.update(fh.read() + b"\\0")
    except Exception as exc:
        return {"error": type(exc).__name__ + ": " + str(exc)}
    return {"id": h.hexdigest()[:12], "root": os.path.dirname(roots[0])}
''' % (_PACKAGES,)


def _probe() -> Callable[[], dict]:
    namespace = {"__name__": "fwuav_engine_probe"}
    exec(_PROBE_SOURCE, namespace)  # noqa: S102 - our own source, above
    return namespace["probe"]


def code_identity() -> dict:
    """{"id": a 12-hex hash of the packages' Python sources, "root": where they are} in this process
    (or {"error": ...}): a scheduler or worker with another id runs other code than this client."""
    return _probe()()


class Engine:
    """``with Engine(workers=2) as eng: for done in eng.map_unordered(fn, items): ...``

    workers: worker processes of the embedded local cluster (default: one per core).
    scheduler: the address of an existing Dask scheduler instead (workers are then whatever
    connected to it). connect_timeout_s: how long to wait for the scheduler, or for at least one
    worker on it, before giving up with EngineError.
    """

    def __init__(self, workers: int | None = None, scheduler: str | None = None,
                 connect_timeout_s: float = 20.0) -> None:
        if workers is not None and scheduler is not None:
            raise EngineError("--workers and --scheduler: give one or the other")
        if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
            raise EngineError(f"--workers {workers!r}: expected an integer >= 1")
        self.workers = workers
        self.scheduler = check_address(scheduler) if scheduler is not None else None
        self.connect_timeout_s = connect_timeout_s
        self.cluster = None
        self.client = None

    # -- life cycle -------------------------------------------------------------------------------
    def __enter__(self) -> "Engine":
        if self.client is None:  # an engine already started (start()) is entered as it is
            self.start()
        return self

    def __exit__(self, exc_type, *exc) -> None:
        if self.close() and exc_type is None:
            raise KeyboardInterrupt  # a Ctrl-C while closing, with nothing else on its way out

    def start(self) -> None:
        from distributed import Client, LocalCluster

        if self.scheduler is None:
            n = self.workers or os.cpu_count() or 1
            # A terminal's Ctrl-C goes to the whole process group: the worker processes ignore it
            # (inherited SIG_IGN, which Python and asyncio then leave alone) and this process stops
            # them, instead of every worker printing its own KeyboardInterrupt traceback.
            main = threading.current_thread() is threading.main_thread()
            old = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
            try:
                # dashboard off; the scheduler's own small HTTP server (health, metrics) on a free
                # loopback port rather than 8787, which another campaign on this host may hold. Logs
                # below CRITICAL silenced: on an interrupt the scheduler may close before a worker,
                # whose heartbeat then logs an ERROR with a traceback; the engine reports task errors.
                self.cluster = LocalCluster(n_workers=n, processes=True, threads_per_worker=1, host="127.0.0.1",
                                            dashboard_address=None, silence_logs=logging.CRITICAL,
                                            scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
            finally:
                if main:
                    signal.signal(signal.SIGINT, old)
            try:
                with DeferredSigint() as sigint:
                    self.client = Client(self.cluster)
                sigint.check()
            except BaseException:
                self.close()
                raise
            return
        try:
            # not deferred: connecting may take up to connect_timeout_s, and a Ctrl-C must stop it at once
            self.client = Client(self.scheduler, timeout=self.connect_timeout_s)
        except (OSError, TimeoutError) as exc:
            raise EngineError(f"--scheduler {self.scheduler}: cannot reach a Dask scheduler there ({exc})") from None
        try:
            self._wait_for_a_worker()
            self.check_environment()
        except BaseException:
            self.close()
            raise

    def _wait_for_a_worker(self) -> None:
        """Until a worker is connected to the scheduler (polled; EngineError after connect_timeout_s)."""
        end = time.monotonic() + self.connect_timeout_s
        while self.n_workers < 1:
            if time.monotonic() > end:
                raise EngineError(f"--scheduler {self.scheduler}: no worker connected within "
                                  f"{self.connect_timeout_s:g} s (start some with `./fwuav exec -- dask worker {self.scheduler}`)")
            time.sleep(POLL_S * 4)

    def check_environment(self) -> None:
        """The scheduler and every connected worker import this project's code, the same as this
        client's (same source hash, ``code_identity``): EngineError in one line naming the first one
        that does not and what to do, before any task is sent. Checked once, on connecting: a worker
        that joins later is not."""
        mine = code_identity()
        fix = f"start it with `./fwuav exec -- dask {{what}} ...` from a checkout of this code ({mine['id']})"
        probe = _probe()
        places = [("scheduler", self.scheduler, _blocking(self.client.run_on_scheduler, probe))]
        places += [("worker", addr, found) for addr, found in sorted(_blocking(self.client.run, probe).items())]
        for what, addr, found in places:
            where = f"--scheduler {self.scheduler}: {what} {addr}" if what == "worker" else \
                f"--scheduler {self.scheduler}: the scheduler"
            if found.get("error"):
                raise EngineError(f"{where} cannot import the project ({found['error']}); " + fix.format(what=what))
            if found["id"] != mine["id"]:
                raise EngineError(f"{where} runs other fwuav code ({found['id']} at {found['root']}, this client "
                                  f"{mine['id']} at {mine['root']}); " + fix.format(what=what))

    def close(self) -> bool:
        """Close the client and the embedded cluster; a Ctrl-C meanwhile does not stop the closing.
        True if one came (the caller decides: raise it, or it is already stopping)."""
        with DeferredSigint() as sigint:
            for thing in (self.client, self.cluster):
                if thing is not None:
                    try:
                        thing.close()
                    except Exception:  # noqa: BLE001 - closing after Ctrl-C or a lost scheduler
                        pass
        self.client = self.cluster = None
        return sigint.hit

    # -- what runs where --------------------------------------------------------------------------
    @property
    def n_workers(self) -> int:
        return len(_blocking(self.client.scheduler_info, n_workers=-1)["workers"]) if self.client else 0

    def describe(self) -> str:
        if self.scheduler is None:
            n = self.n_workers
            return f"embedded Dask LocalCluster, {n} worker process{'' if n == 1 else 'es'} on 127.0.0.1"
        return f"Dask scheduler {self.scheduler}, {self.n_workers} workers"

    def worker_memory_mb(self) -> dict[str, float]:
        """Resident memory [MB] of each worker process now (psutil, on the worker)."""
        return {addr: rss / 1e6 for addr, rss in _blocking(self.client.run, _rss_bytes).items()}

    # -- the work -----------------------------------------------------------------------------------
    def submit(self, fn: Callable[..., Any], *args: Any):
        """``fn(*args)`` on a worker (run every time, never cached); a Dask future (``.result()``)."""
        return self.client.submit(fn, *args, pure=False)

    def map_unordered(self, fn: Callable[[Any], Any], items: Iterable, key_prefix: str = "item") -> Iterator[Done]:
        """Submit ``fn(item)`` for every item; yield a Done per item as it finishes (any order).

        At most ``IN_FLIGHT_PER_WORKER`` items per worker (and at least ``IN_FLIGHT_MIN``) are submitted
        at a time, the next one as each finishes: a million-run campaign holds a window of futures on the
        scheduler, not a million. A function that raises yields Done with ``error`` set (the others go
        on). Leaving the loop early (break, an exception, Ctrl-C) cancels whatever has not finished. The
        wait between items is a ``time.sleep`` poll, where a Ctrl-C raises KeyboardInterrupt at once;
        the Dask calls (a result, the cancel) hold it until they return (``_blocking``); one that Python
        swallowed (SigintLatch) is raised at the next poll.
        """
        from distributed import as_completed

        futures, token = {}, uuid.uuid4().hex[:8]
        todo = iter(enumerate(items))
        finished = as_completed()

        def submit_next() -> bool:  # submit only queues a message: no blocking call
            for i, item in todo:
                fut = self.client.submit(fn, item, key=f"{key_prefix}-{i}-{token}", pure=False)
                futures[fut.key] = (i, item, fut)
                finished.add(fut)
                return True
            return False

        def fill() -> float:  # up to the window of the workers connected now (a cluster may grow)
            window = max(IN_FLIGHT_MIN, IN_FLIGHT_PER_WORKER * self.n_workers)
            while len(futures) < window and submit_next():
                pass
            return time.monotonic()

        latch = SigintLatch().__enter__()  # left in the finally below (a generator: no with-block across yield)
        filled = fill()
        try:
            while not finished.is_empty():
                latch.check()  # a Ctrl-C that Python swallowed since the last look (SigintLatch)
                if time.monotonic() - filled > WINDOW_REFRESH_S:
                    filled = fill()
                if not finished.has_ready():
                    time.sleep(POLL_S)
                    continue
                fut = next(finished)
                i, item, _ = futures.pop(fut.key)
                try:
                    result, error = _blocking(fut.result), None
                except Exception as exc:  # noqa: BLE001 - the function's failure is data here
                    result, error = None, _task_error(exc)
                fut.release()
                submit_next()
                yield Done(i, item, result, error)
        finally:
            latch.__exit__()
            if futures and self.client is not None:  # submitted, not finished
                try:
                    _blocking(self.client.cancel, [f for _, _, f in futures.values()])
                except Exception:  # noqa: BLE001 - the scheduler may already be gone
                    pass


class Progress:
    """A one-line progress report on stderr: done of total, failures, rate and ETA.

    On a terminal the line is redrawn in place; otherwise a line is written at most every
    ``every_s`` seconds (and at the end). ``already`` items were done before this run (resume)."""

    def __init__(self, total: int, label: str = "runs", already: int = 0, stream=None, every_s: float = 10.0) -> None:
        self.total, self.label, self.already = total, label, already
        self.done = self.failed = 0
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.every_s = every_s
        self.t0 = time.perf_counter()
        self._last = 0.0

    def update(self, failed: bool = False) -> None:
        self.done += 1
        self.failed += int(failed)
        self.show()

    def line(self) -> str:
        el = time.perf_counter() - self.t0
        todo = self.total - self.already - self.done
        rate = self.done / el * 60.0 if el > 0 and self.done else 0.0
        eta = f"ETA {_hms(todo / rate * 60.0)}" if rate > 0 and todo > 0 else ("done" if todo <= 0 else "ETA --")
        return (f"{self.already + self.done}/{self.total} {self.label} done, {self.failed} failed, "
                f"{rate:.1f} {self.label}/min, elapsed {_hms(el)}, {eta}")

    def show(self, force: bool = False) -> None:
        now = time.perf_counter()
        if self.tty:
            self.stream.write("\r" + self.line() + "\x1b[K")
            self.stream.flush()
        elif force or now - self._last >= self.every_s or self.already + self.done >= self.total:
            self._last = now
            self.stream.write(self.line() + "\n")
            self.stream.flush()

    def close(self) -> None:
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()


def _hms(s: float) -> str:
    s = int(round(s))
    return f"{s // 3600:d}:{s // 60 % 60:02d}:{s % 60:02d}"
