"""``./fwuav bench`` (section model): wall time of one flapping period of the flight model (a benchmark, not a test).

Reports the median over repetitions, for one trajectory and for a batch, the numpy reference and
the compiled kernel side by side in the same run with their ratio, and the real-time factor
(flight time of one period / wall time). ``--json FILE`` writes the same figures.
"""
from __future__ import annotations

import os
import platform
import time

import numpy as np

from fwuav_sim.model.kinematics import FlappingKinematics
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState, make_model
from fwuav_sim.scenario import load_scenario


def time_period(model, kin, s0, substeps: int, repeats: int, backend: str) -> tuple[float, float]:
    """Median wall time and median CPU time of this process (all threads) [s] of one period
    through simulate() end to end, after one warm-up. On a shared machine the CPU time is the
    steadier figure: it does not count the time other jobs hold the cores."""
    simulate(model, kin, s0, 1, substeps, backend=backend)  # warm-up (numba: loads the cache)
    wall, cpu = [], []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        simulate(model, kin, s0, 1, substeps, backend=backend)
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return float(np.median(wall)), float(np.median(cpu))


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    import numba

    return (f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, numpy {np.__version__}, "
            f"numba {numba.__version__} ({numba.get_num_threads()} threads)")


def load_average() -> str | None:
    """The 1, 5 and 15 min load averages as /proc/loadavg prints them ("0.86 0.84 1.08"); None where
    the system has none. The one reader of the load for every benchmark and summary."""
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return None


def model_section(args) -> dict:
    """numpy reference and compiled kernel side by side in one run, and their ratio (issue #10);
    returns the figures (``--json``)."""
    sc = load_scenario("hover_abdomen")
    model = make_model("paper")
    T = float(sc.kinematics.T)
    B = args.batch
    print(f"machine: {machine()}")
    load_before = load_average() or "unknown"
    print(f"load average before: {load_before}")
    print(f"flight model, paper variant, hover_abdomen orbit, 100 substeps per period (T = {T * 1e3:.1f} ms), "
          f"median of {args.repeats} through simulate() end to end")
    print(f"{'trajectories':<14}{'numpy ms/period':>17}{'fast ms/period':>16}{'numpy/fast':>12}"
          f"{'fast real-time factor':>23}{'fast CPU ms/period':>20}")
    res = {}
    for n in (1, B):
        kin = FlappingKinematics.stack([sc.kinematics] * n)
        s0 = BodyState(*(np.repeat(a, n, axis=0) for a in sc.state0))
        fast, fast_cpu = time_period(model, kin, s0, 100, args.repeats, "numba")
        ref, _ = time_period(model, kin, s0, 100, args.repeats if n == 1 else max(1, args.repeats // 3), "numpy")
        res[n] = (ref, fast, fast_cpu)
        print(f"{n:<14d}{ref * 1e3:>17.2f}{fast * 1e3:>16.3f}{ref / fast:>11.0f}x{n * T / fast:>22.1f}x"
              f"{fast_cpu * 1e3:>20.3f}", flush=True)
    print(f"load average after: {load_average() or 'unknown'}")
    return {
        "single_ms_per_period": res[1][1] * 1e3,
        f"batch{B}_ms_per_period": res[B][1] * 1e3,
        "numpy_single_ms_per_period": res[1][0] * 1e3,
        f"numpy_batch{B}_ms_per_period": res[B][0] * 1e3,
        "ratio_numpy_fast_single": res[1][0] / res[1][1],
        "single_cpu_ms_per_period": res[1][2] * 1e3,
        f"batch{B}_cpu_ms_per_period": res[B][2] * 1e3,
        "repeats": args.repeats, "substeps_per_period": 100, "variant": "paper",
        "machine": machine(), "load_average_before": load_before, "load_average_after": load_average() or "unknown",
        "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
