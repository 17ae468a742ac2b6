"""The Dask engine (fwuav_sim/engine.py) on an embedded one-worker LocalCluster: results, failures as
data, and Ctrl-C in the main thread: held during a blocking Dask call and raised when it returns,
raised at once elsewhere (the wait between items, the caller's own work), nothing logged, the engine
still usable."""
from __future__ import annotations

import os
import signal

import pytest

from fwuav_sim.engine import DeferredSigint, Engine, _blocking

#: How long an interrupted item keeps its worker busy after sending the signal [s].
HANG_S = 1.0


@pytest.fixture(autouse=True)
def sigint_as_under_a_terminal():
    """SIGINT at Python's default in every test, even when the test run was started in the background
    (which hands it SIG_IGN: DeferredSigint then rightly changes nothing)."""
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, old)


@pytest.fixture(scope="module")
def engine():
    with Engine(workers=1) as eng:
        yield eng


def _negate(x: int) -> int:
    if x == 3:
        raise ValueError("three refused")
    return -x


def test_every_item_once_and_failures_are_data(engine):
    done = sorted(engine.map_unordered(_negate, [1, 2, 3, 4]), key=lambda d: d.index)
    assert [(d.index, d.item, d.result) for d in done] == [(0, 1, -1), (1, 2, -2), (2, 3, None), (3, 4, -4)]
    assert [d.error for d in done] == [None, None, "ValueError: three refused", None]


@pytest.mark.parametrize("delay_s", [0.0, 0.001, 0.01, 0.1])
def test_ctrl_c_surfaces_from_map_unordered_and_nothing_is_logged(engine, delay_s, capfd):
    main_pid = os.getpid()

    def interrupt_then_hang(item):  # runs on the worker: a Ctrl-C to this process while it waits
        import os
        import signal
        import time

        time.sleep(delay_s)
        os.kill(main_pid, signal.SIGINT)
        time.sleep(HANG_S)
        return item

    capfd.readouterr()
    with pytest.raises(KeyboardInterrupt):
        for _ in engine.map_unordered(interrupt_then_hang, ["only"]):
            pass
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # restored
    # the engine goes on (the interrupted item is cancelled; its worker is free after HANG_S)
    assert [d.result for d in engine.map_unordered(_negate, [5])] == [-5]
    err = capfd.readouterr().err
    assert "Traceback" not in err and "Error" not in err, err


def test_a_blocking_client_call_finishes_before_its_ctrl_c_is_raised(engine):
    finished = []

    def call():
        os.kill(os.getpid(), signal.SIGINT)  # a Ctrl-C just as the call starts
        info = engine.client.scheduler_info(n_workers=-1)
        finished.append(len(info["workers"]))
        return info

    with pytest.raises(KeyboardInterrupt):
        _blocking(call)
    assert finished == [1]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


@pytest.mark.parametrize("items", [[1], [1, 2]], ids=["last item", "more to come"])
def test_ctrl_c_while_the_caller_handles_an_item_stops_the_loop_there(engine, items):
    handled = []
    with pytest.raises(KeyboardInterrupt):
        for done in engine.map_unordered(_negate, items):
            handled.append(done.item)
            os.kill(os.getpid(), signal.SIGINT)  # as a Ctrl-C while the campaign writes a part
            handled.append("after the signal")
    assert len(handled) == 1 and signal.getsignal(signal.SIGINT) is signal.default_int_handler
    assert [d.result for d in engine.map_unordered(_negate, [5])] == [-5]


def test_a_ctrl_c_that_python_swallowed_in_a_gc_callback_stops_the_loop_at_its_next_poll(engine, capfd, monkeypatch):
    """Python only reports an exception raised inside a gc callback (sys.unraisablehook: a traceback), and
    the embedded scheduler registers one in this process: a Ctrl-C (or SIGTERM) handled there used to be
    lost, with a traceback, and the loop flew on (a campaign for 2 minutes). Here it lands in a gc callback
    while the caller handles the first item: nothing is printed and the loop stops at its next look, before
    the second item."""
    import gc
    import sys

    handled, reported = [], []

    def callback(phase, info):  # the signal is handled as os.kill returns: inside this callback
        if phase == "start" and handled == [1]:
            handled.append("signal sent")
            os.kill(os.getpid(), signal.SIGINT)

    capfd.readouterr()
    monkeypatch.setattr(sys, "unraisablehook", lambda u: reported.append(u.exc_type))  # what Python would print
    gc.callbacks.append(callback)
    try:
        with pytest.raises(KeyboardInterrupt):
            for done in engine.map_unordered(_negate, [1, 2]):
                handled.append(done.item)
                gc.collect()
                handled.append("after the collection")  # reached only if the collection swallowed it
    finally:
        gc.callbacks.remove(callback)
    assert handled == [1, "signal sent", "after the collection"], handled
    assert reported == [], reported
    err = capfd.readouterr().err
    assert "Traceback" not in err and "Exception ignored" not in err, err
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    assert [d.result for d in engine.map_unordered(_negate, [5])] == [-5]


def test_an_inner_deferral_sees_the_outer_ones_signal():
    with DeferredSigint() as outer:
        with DeferredSigint() as inner:
            os.kill(os.getpid(), signal.SIGINT)
        assert outer.hit
        with pytest.raises(KeyboardInterrupt):
            inner.check()


def test_deferred_sigint_raises_at_check_only():
    with DeferredSigint() as sigint:
        os.kill(os.getpid(), signal.SIGINT)  # handled at once, in this (the main) thread
        assert sigint.hit
        with pytest.raises(KeyboardInterrupt):
            sigint.check()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_deferred_sigint_leaves_an_ignored_sigint_alone():
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with DeferredSigint() as sigint:
            assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
        assert not sigint.hit
    finally:
        signal.signal(signal.SIGINT, old)


def test_only_a_window_of_items_is_submitted_at_a_time(engine, monkeypatch):
    """map_unordered submits IN_FLIGHT_PER_WORKER items per worker (at least IN_FLIGHT_MIN), the next as
    each finishes: 200 items never have more than that window on the scheduler, and every one is done."""
    from fwuav_sim import engine as engine_module

    submitted, yielded, worst = [0], [0], [0]
    real = engine.client.submit

    def counting(*args, **kwargs):
        submitted[0] += 1
        worst[0] = max(worst[0], submitted[0] - yielded[0])
        return real(*args, **kwargs)

    monkeypatch.setattr(engine.client, "submit", counting)
    done = []
    for d in engine.map_unordered(abs, list(range(-200, 0))):
        done.append(d.result)
        yielded[0] += 1
    window = max(engine_module.IN_FLIGHT_MIN, engine_module.IN_FLIGHT_PER_WORKER * engine.n_workers)
    assert sorted(done) == list(range(1, 201)) and submitted[0] == 200
    assert worst[0] == window + 1 < 200  # + 1: the finished item being handed to this loop, counted here
