"""``./fwuav bench`` (section realtime): the free-running closed loop over DDS, recorder + MPC node +
simulator as processes (demo.fly_closed_loop), at several real-time factors. A measurement, not a
test."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fwuav_sim.benchmark import load_average


#: A factor holds only if the simulator flew at least this fraction of it: behind its pace (it cannot
#: publish a period's messages in time) it slows the loop down and leaves a slow controller time.
PACE_TOLERANCE = 0.95


def achieved_pace(sim_log: str) -> float | None:
    """The real-time factor the simulator reports it flew at ("done: ... (1.00x real time)"), or None."""
    import re

    m = re.search(r"done: .* \(([0-9.]+)x real time\)", sim_log)
    return float(m.group(1)) if m else None


#: The real-time factors of the section by default (./fwuav bench --rt-factors).
RT_FACTORS = (0.5, 1.0, 1.5, 2.0, 3.0)


def _load() -> str:
    return load_average() or "?"


def realtime_section(args) -> dict:
    """The free-running closed loop over DDS (recorder, controller ahead, simulator; demo.fly_closed_loop)
    at each real-time factor of ``--rt-factors``: the loop holds at a factor when the demo would call
    the flight stabilised (demo.outcome: every period flew its own command, demo.not_flown_as_commanded,
    and the error at the last boundary is below the initial one) and the simulator kept that pace
    (PACE_TOLERANCE). Solve times depend on the machine
    and its load, so this is a measurement."""
    import tempfile

    from fwuav_mpc.ros import demo

    periods = int(getattr(args, "rt_periods", 10))
    factors = sorted(float(f) for f in getattr(args, "rt_factors", RT_FACTORS))
    controller = str(getattr(args, "rt_controller", "rt-mpc"))
    print(f"\nFree-running closed loop over DDS, {periods} periods from the paper's initial state (controller "
          f"{controller}, {demo.FREE_RUNNING_LEAD} periods ahead, sim_node lockstep:=false wait_first_command:=true)")
    rows, loads = [], [_load()]
    with tempfile.TemporaryDirectory(prefix="fwuav-rt-") as tmp:
        for rtf in factors:
            out = Path(tmp) / f"rtf{rtf:g}"
            out.mkdir()
            scenario = demo.demo_scenario(out, "paper", periods)
            run = demo.fly_closed_loop(out, scenario, periods, "paper", {"controller": controller}, rtf)
            flight = demo.analyse(out, scenario, periods, "paper", "paper")
            flown, _ = demo.outcome(flight.boundaries, flight.solves, flight.cmds, periods, run["sim_rc"], flight.late)
            pace = achieved_pace(run["sim_log"])
            held = flown and pace is not None and pace >= PACE_TOLERANCE * rtf  # the simulator kept the pace too
            errors = [b["error_controlled"] for b in flight.boundaries]
            times = [v["solve_time_s"] for v in flight.solves]
            rows.append({"real_time_factor": rtf, "held": held, "achieved_factor": pace, "late_periods": flight.late,
                         "errors": errors,
                         "solve_time_median_s": float(np.median(times)) if times else None,
                         "solve_time_max_s": float(np.max(times)) if times else None,
                         "period_wall_s": float(flight.T / rtf)})
            loads.append(_load())
            r, last = rows[-1], next((e for e in reversed(errors) if e is not None), float("nan"))
            flew = f"the simulator flew at {pace:.2f}x" if pace is not None else \
                f"the simulator did not finish: exit status {run['sim_rc']}"
            print(f"  {rtf:>5g}x: {'HELD' if held else 'LOST'} ({flew}); period {r['period_wall_s']:.3f} s of the "
                  f"paced wall clock, solves median "
                  f"{r['solve_time_median_s'] or float('nan'):.3f} s, max {r['solve_time_max_s'] or float('nan'):.3f} s; "
                  f"late periods {flight.late or 'none'}; error at the last boundary reached {last:.4f}", flush=True)
    held = [r["real_time_factor"] for r in rows if r["held"]]
    best = max(held) if held else None
    print(f"  highest factor held: {best if best is not None else 'none'} (of {', '.join(f'{f:g}' for f in factors)}); "
          f"load average before / after each run: {' | '.join(loads)}")
    return {"periods": periods, "controller": controller, "runs": rows, "highest_factor_held": best, "loadavg": loads}
