"""Shared fixtures of the headless integration tests: an isolated, loopback-only DDS environment."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

from fwuav_sim.ros.launch import DOMAINS

TESTS_DIR = Path(__file__).resolve().parent
sys.path.insert(0, str(TESTS_DIR / "helpers"))


#: The test runs' ROS_DOMAIN_ID range, movable by the user (docs/install-and-test.md): each run
#: takes FWUAV_TEST_DOMAIN_BASE + (pid % FWUAV_TEST_DOMAIN_COUNT), so concurrent runs on one host
#: do not meet. Default: fwuav_sim.ros.launch.DOMAINS["tests"] (60-101, clear of the default domain 0,
#: of the demo's and the bench's ranges, and below 102; see there).
DOMAIN_BASE_DEFAULT, DOMAIN_COUNT_DEFAULT = DOMAINS["tests"].start, len(DOMAINS["tests"])
DOMAIN_MAX = 232  # the largest ROS 2 allows


def domain_range(environ=os.environ) -> range:
    """The domain IDs test runs may use; pytest.UsageError (one line) for an invalid setting."""
    values = {}
    for name, default in (("FWUAV_TEST_DOMAIN_BASE", DOMAIN_BASE_DEFAULT),
                          ("FWUAV_TEST_DOMAIN_COUNT", DOMAIN_COUNT_DEFAULT)):
        text = environ.get(name, "") or str(default)
        try:
            values[name] = int(text)
        except ValueError:
            raise pytest.UsageError(f"{name}: must be an integer, got {text!r}") from None
    base, count = values["FWUAV_TEST_DOMAIN_BASE"], values["FWUAV_TEST_DOMAIN_COUNT"]
    if not 0 <= base <= DOMAIN_MAX:
        raise pytest.UsageError(f"FWUAV_TEST_DOMAIN_BASE: must be in [0, {DOMAIN_MAX}], got {base}")
    if not 1 <= count <= DOMAIN_MAX + 1 - base:
        raise pytest.UsageError(f"FWUAV_TEST_DOMAIN_COUNT: must be in [1, {DOMAIN_MAX + 1 - base}] "
                                f"(domains {base}..{DOMAIN_MAX}), got {count}")
    return range(base, base + count)


def run_domain_id(pid: int | None = None, environ=os.environ) -> int:
    """This test process's ROS_DOMAIN_ID: range[pid % len(range)]; under pytest-xdist (PYTEST_XDIST_WORKER
    gwK of N) the run's slot of N consecutive domains, chosen from the run's shared id, and the worker's
    place in it, so that two workers of one run never share a domain."""
    r = domain_range(environ)
    worker = environ.get("PYTEST_XDIST_WORKER", "")
    if not worker:
        return r[(os.getpid() if pid is None else pid) % len(r)]
    n, k = int(environ.get("PYTEST_XDIST_WORKER_COUNT", "1")), int(worker.removeprefix("gw"))
    if n > len(r):
        raise pytest.UsageError(f"{n} pytest-xdist workers need as many ROS domains; FWUAV_TEST_DOMAIN_COUNT is {len(r)}")
    slot = int(environ.get("PYTEST_XDIST_TESTRUNUID", "0") or "0", 16) % (len(r) // n)
    return r[slot * n + k]


def pytest_configure(config) -> None:
    domain_range()  # an invalid FWUAV_TEST_DOMAIN_* stops the run at once, in one line


@pytest.fixture(scope="session")
def ros_env() -> dict[str, str]:
    """Environment for child processes: DDS on loopback only, a ROS_DOMAIN_ID of this test run's own
    (replacing the user's, from the range above)."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env["ROS_DOMAIN_ID"] = str(run_domain_id())
    env["PYTHONPATH"] = os.pathsep.join([str(TESTS_DIR / "helpers"), env.get("PYTHONPATH", "")])
    env["PYTHONUNBUFFERED"] = "1"
    return env
