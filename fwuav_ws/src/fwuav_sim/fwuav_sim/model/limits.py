"""Upper bounds of the counts that size memory or work, in one place (docs/refused-input.md).

Each is checked before anything is allocated: by the command-line parsers (``fwuav_sim.verb.count``),
the scenario reader, the node parameters and ``simulate`` itself, so that ``simulation.periods: 1e9``
is refused in one line naming the field instead of failing inside numpy. Standard library only: the
verbs import it before the environment is set up.
"""
from __future__ import annotations

#: Integrator steps per flapping period (the simulator's and a scenario's).
MAX_SUBSTEPS_PER_PERIOD = 100_000
#: Periods of a streamed flight (the simulator node keeps one period in memory at a time).
MAX_PERIODS = 10_000_000
#: Rows (batch x samples) one ``simulate`` call may store: each row holds t, x, R, x_dot, Omega
#: (152 bytes) and, with diagnostics, ~260 bytes more: 5e6 rows are ~2 GB.
MAX_STORED_ROWS = 5_000_000
#: Flights integrated side by side in one batch (bench --batch, --env-batch, a hover screen).
MAX_BATCH = 10_000
#: Runs of a campaign, and periods of each run.
MAX_RUNS = 1_000_000
MAX_RUN_PERIODS = 100_000
#: Seeds of the random streams (numpy SeedSequence takes any, the ROS parameters a 32-bit integer).
MAX_SEED = 2**31 - 1


def stored_rows_problem(batch: int, rows: int) -> str | None:
    """Why ``batch`` trajectories of ``rows`` samples each cannot be stored, or None."""
    if batch * rows > MAX_STORED_ROWS:
        return (f"{batch} x {rows} samples exceed the {MAX_STORED_ROWS:,} a flight may store "
                f"(~{batch * rows * 412 / 2**30:.3g} GiB)")
    return None
