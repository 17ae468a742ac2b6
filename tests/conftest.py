"""Shared fixtures of the headless integration tests: an isolated, loopback-only DDS environment."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

TESTS_DIR = Path(__file__).resolve().parent
sys.path.insert(0, str(TESTS_DIR / "helpers"))


@pytest.fixture(scope="session")
def ros_env() -> dict[str, str]:
    """Environment for child processes: DDS on loopback only, a ROS_DOMAIN_ID of this test run's own.

    The domain is derived from the process id so that concurrent runs on one host do not meet;
    the range 120-219 stays clear of the default domain 0 and of typical lab domains.
    """
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env["ROS_DOMAIN_ID"] = str(120 + os.getpid() % 100)
    env["PYTHONPATH"] = os.pathsep.join([str(TESTS_DIR / "helpers"), env.get("PYTHONPATH", "")])
    env["PYTHONUNBUFFERED"] = "1"
    return env
