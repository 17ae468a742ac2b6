"""The controller interface without ROS (control/controller.py, control/loop.py, control/poincare.py):
loading by name, refusing what is not a controller or answers wrongly (one line naming it), the
in-process harness against an independent flight, and the example controller (examples/), run
offline: its Jacobians against the map they linearize, its gain, its closed loop."""
from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest

from fwuav_mpc.control.controller import Command, ControllerError, ControlSetup, MpcController, OpenLoop, checked
from fwuav_mpc.control.registry import BUILT_IN, dry_run, load_controller, make_controller
from fwuav_mpc.control.loop import fly
from fwuav_mpc.control import poincare
from fwuav_mpc.control.solver import SolverOptions
from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[4]
EXAMPLE = f"{ROOT / 'examples' / 'poincare_feedback.py'}:PoincareFeedback"


def write(tmp_path: Path, body: str, name: str = "mine.py") -> Path:
    path = tmp_path / name
    path.write_text("import numpy as np\nfrom fwuav_mpc.control.controller import Command, Controller\n\n"
                    + textwrap.dedent(body))
    return path


def test_built_in_and_user_controllers_load_by_name(tmp_path, monkeypatch):
    assert load_controller("mpc") is MpcController and load_controller("open-loop") is OpenLoop
    path = write(tmp_path, """
        class Zero(Controller):
            def compute(self, boundary):
                return self.setup.zero_knots()
        """)
    by_file = load_controller(f"{path}:Zero")
    monkeypatch.syspath_prepend(str(tmp_path))
    by_module = load_controller("mine:Zero")
    assert by_file.__name__ == by_module.__name__ == "Zero"


@pytest.mark.parametrize("body, spec_tail, message", [
    ("", "nosuch.py:C", r"nosuch.py:C: no such file"),
    ("raise RuntimeError('boom')\n", "mine.py:C", r"mine.py:C: cannot import .*mine.py \(RuntimeError: boom\)"),
    ("x = 1\n", "mine.py:C", r"mine.py:C: .*mine.py has no C$"),
    ("C = 3\n", "mine.py:C", r"mine.py:C: C is not a controller"),
    ("class C:\n    pass\n", "mine.py:C", r"mine.py:C: C is not a controller"),
])
def test_what_does_not_load_is_refused_in_one_line(tmp_path, body, spec_tail, message):
    if body:
        write(tmp_path, body)
    with pytest.raises(ControllerError, match=message) as err:
        load_controller(f"{tmp_path}/{spec_tail}")
    assert "\n" not in str(err.value)


def test_a_name_that_is_neither_built_in_nor_a_path_is_refused():
    with pytest.raises(ControllerError, match=r"'pid': expected one of mpc, open-loop, rt-mpc, learned, MODULE:CLASS"):
        load_controller("pid")
    with pytest.raises(ControllerError, match=r"nosuchmodule:C: cannot import nosuchmodule \(ModuleNotFoundError"):
        load_controller("nosuchmodule:C")


@pytest.mark.parametrize("answer, message", [
    ("np.zeros((6, 10))", r"shape \(6, 10\), expected \(6, 11\)"),
    ("np.full((6, 11), np.nan)", r"non-finite Delta"),
    ("np.pad(np.full((6, 9), 0.6), ((0, 0), (1, 1)))", r"\|Delta\| = 0.6 rad exceeds the simulator's bound 0.5 rad"),
    ("np.full((6, 11), 0.01)", r"Delta must be 0 at both boundary knots"),
    ("'none'", r"compute returned str, not an array"),
])
def test_a_wrong_answer_is_refused_before_a_flight(tmp_path, setup, answer, message):
    path = write(tmp_path, f"""
        class Bad(Controller):
            def compute(self, boundary):
                return {answer}
        """)
    with pytest.raises(ControllerError, match=rf"^{path}:Bad: .*{message}"):
        dry_run(f"{path}:Bad", setup)


def test_a_controller_that_raises_or_does_not_build_is_refused_in_one_line(tmp_path, setup):
    path = write(tmp_path, """
        class Raises(Controller):
            def compute(self, boundary):
                raise ZeroDivisionError("no")

        class NeedsMore(Controller):
            def __init__(self, setup, gain):
                super().__init__(setup)
        """)
    with pytest.raises(ControllerError, match=r"Raises: compute raised ZeroDivisionError: no$"):
        dry_run(f"{path}:Raises", setup)
    with pytest.raises(ControllerError, match=r"NeedsMore: NeedsMore\(setup\) failed \(TypeError: "):
        make_controller(f"{path}:NeedsMore", setup)


def test_checked_passes_a_valid_schedule_unchanged(setup):
    knots = setup.knots_from_interior(np.linspace(-0.1, 0.1, 54))
    cmd = checked("x", setup, Command(knots, cost=1.5))
    assert cmd.cost == 1.5 and np.array_equal(cmd.delta, knots)
    assert np.array_equal(knots[:, 1:-1].reshape(-1), np.linspace(-0.1, 0.1, 54))  # the documented order


def test_open_loop_through_the_harness_is_the_uncontrolled_flight(setup):
    """Delta = 0 knots flown period by period equal one uncontrolled simulate() of the scenario."""
    sc = load_scenario("paper_initial")
    flight = fly(OpenLoop(setup), 2, sc)
    tr = simulate(sc.model, sc.kinematics, sc.state0, 2, setup.substeps_per_period)
    for p in range(3):
        X = tr.state_at(p * setup.substeps_per_period).to_vector()[0]
        assert flight.errors[p] == pytest.approx(np.linalg.norm(setup.W_x * (X - setup.X_ref[0])), rel=1e-12)
    assert flight.status is None and len(flight.commands) == 2


def test_the_mpc_through_the_harness_is_the_mpc_of_the_bench(problem):
    """MpcController flown by control.loop.fly gives what studies.bench.closed_loop gives with the
    solver itself: two paths to the same closed loop."""
    from fwuav_mpc.studies.bench import closed_loop

    options = SolverOptions(max_iterations=2, max_jacobians=1, extra_starts=0)
    flight = fly(MpcController(ControlSetup(), options), 2)
    ref = closed_loop(problem, options, 2)
    assert flight.errors == ref["errors"]
    assert flight.commands[1].iterations == ref["solves"][1]["iterations"]


def test_a_flight_that_leaves_the_envelope_stops_and_says_when(setup):
    flight = fly(OpenLoop(setup), 4)
    assert flight.periods_flown == 2 and flight.status.startswith("period 2: diverged")
    assert np.isnan(flight.padded_errors(4)[3:]).all()


# -- the Poincare map and the example --------------------------------------------------------------
@pytest.fixture(scope="module")
def jac():
    return poincare.jacobians(ControlSetup())


def test_the_tangent_coordinates_invert_the_perturbation(setup):
    dx = np.array([[1e-3, -2e-3, 3e-4, 0.05, -0.02, 0.1, 0.01, 0.02, -0.03, 0.4, -0.5, 0.6]])
    assert np.allclose(poincare.tangent_error(setup, poincare.perturbed(setup, dx)), dx, rtol=0, atol=1e-12)


def test_the_jacobians_predict_the_map(setup, jac):
    """A small random step of state and input, at two sizes: the map's change equals A dx + B u to
    within 10 % (the map is not smooth at small scales, docs/model.md §4: measured 3-4 %, not
    shrinking with the step; a wrong sign, a swapped or mis-scaled column is far outside)."""
    A, B = jac
    rng = np.random.default_rng(1)
    dx = rng.normal(size=12) * np.r_[np.full(3, 1e-5), np.full(3, 1e-4), np.full(3, 1e-4), np.full(3, 1e-3)]
    u = rng.normal(size=54) * 2e-3
    y0 = poincare.one_period(setup, np.zeros((1, 12)), np.zeros((1, 54)))[0]
    for s in (1.0, 0.5):
        y = poincare.one_period(setup, s * dx[None], s * u[None])[0]
        linear = s * (A @ dx + B @ u)
        assert np.linalg.norm(y - y0 - linear) < 0.1 * np.linalg.norm(linear), s


def test_the_gain_minimizes_the_one_period_least_squares(jac):
    """u = -K dx is the minimizer: the gradient of ||W (A dx + B u)||^2 + lam ||u||^2 vanishes there."""
    A, B = jac
    K = poincare.least_squares_gain(A, B, 1.0)
    dx = np.linspace(-1, 1, 12)
    u = -K @ dx
    W2 = poincare.TANGENT_WEIGHTS**2
    grad = 2 * B.T @ (W2 * (A @ dx + B @ u)) + 2 * 1.0 * u
    assert np.linalg.norm(grad) < 1e-9 * np.linalg.norm(2 * B.T @ (W2 * (A @ dx)))


def test_the_example_stabilises_the_paper_closed_loop_offline():
    """(a) offline: the example's linear feedback brings the paper's initial state below the published
    MPC's 3T error (0.0231) and keeps decreasing; a second controller on the same setup reuses the
    Jacobians (computed once) and flies the same bits."""
    setup = ControlSetup()
    first_controller = make_controller(EXAMPLE, setup)
    first = fly(first_controller, 6)
    second_controller = make_controller(EXAMPLE, ControlSetup(variant=""))  # the same plant, named otherwise
    again = fly(second_controller, 6)
    assert first.errors == again.errors and list(first_controller.K) == list(second_controller.K) == ["hover_abdomen"]
    assert np.array_equal(first_controller.K["hover_abdomen"], second_controller.K["hover_abdomen"])
    e = first.errors
    assert first.status is None and e[3] < 0.0231 and all(b < a for a, b in zip(e, e[1:])), e


def test_every_built_in_controller_is_documented():
    text = (ROOT / "docs" / "controllers.md").read_text()
    assert all(f"`{name}`" in text for name in BUILT_IN)


def test_a_controller_that_raises_loses_the_flight_or_raises_as_asked():
    """fly(on_error="stop") ends the flight where the controller raised, as a flight it lost (the campaign's
    controller_error rows); on_error="raise" (the default) passes the exception on."""
    from fwuav_mpc.control.controller import Controller
    from fwuav_mpc.control.loop import fly

    class FailsAtPeriod2(Controller):
        def compute(self, boundary):
            if boundary.period == 2:
                raise ValueError("no answer for period 2")
            return self.setup.zero_knots()

    setup = ControlSetup()
    lost = fly(FailsAtPeriod2(setup), 5, on_error="stop")
    assert lost.controller_failed and lost.status == "period 2: the controller raised ValueError: no answer for period 2"
    assert lost.periods_flown == 2 and len(lost.commands) == len(lost.compute_s) == len(lost.boundaries) == 2
    assert [b.period for b in lost.boundaries] == [0, 1]
    assert lost.errors == fly(FailsAtPeriod2(setup), 2).errors  # the periods before were flown as without the fault
    with pytest.raises(ValueError, match="no answer for period 2"):
        fly(FailsAtPeriod2(setup), 5)
    with pytest.raises(ValueError, match="on_error: must be one of raise, stop"):
        fly(FailsAtPeriod2(setup), 1, on_error="ignore")
