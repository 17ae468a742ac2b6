"""Fixtures shared by the MPC tests: the reference hover orbit (Table 1 with abdomen) and the
default MPC problem on it (both frozen, so one per session)."""
from __future__ import annotations

import pytest

from fwuav_mpc.control.problem import problem_from
from fwuav_sim.scenario import load_scenario


@pytest.fixture(scope="session")
def orbit():
    return load_scenario("hover_abdomen")


@pytest.fixture(scope="session")
def problem(orbit):
    return problem_from(orbit)


@pytest.fixture(scope="session")
def setup():
    """The controllers' setup of the paper's closed loop (the simulator's defaults)."""
    from fwuav_mpc.control.controller import ControlSetup

    return ControlSetup()
