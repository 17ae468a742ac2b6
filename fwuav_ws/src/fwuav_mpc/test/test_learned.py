"""The learned controller (control/learned.py) and its fit (studies/train.py), in-process, no Dask.

The numpy inference equals the learning library's prediction; training on a tiny set of the
expert's labels lowers the imitation loss; a policy file reads back to the same bits and is refused
for another plant with the field named; the shipped policy beats the linear Poincaré feedback from
the paper's state and carries its provenance; the controller node's imports hold no learning library.
"""
from __future__ import annotations

import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from fwuav_mpc.control.controller import ControllerError, ControlSetup
from fwuav_mpc.control.learned import (SHIPPED_POLICY, LearnedController, Policy, forward, load_policy, mismatch,
                                       save_policy, unclipped)
from fwuav_mpc.control.loop import fly
from fwuav_mpc.studies.train import (TrainConfig, TrainError, fit, fit_network, imitation_rms, label_flight, policy_of,
                                     target_rms)

TINY = TrainConfig(rounds=1, runs_per_round=2, periods=5, hidden=(16, 16), fit_iterations=300)


@pytest.fixture(scope="module")
def labels():
    """The expert's (rt-mpc) labels of two perturbed flights of round 0: dx (n, 12), u (n, 54)."""
    parts = [label_flight((TINY, 0, r, None)) for r in range(TINY.runs_per_round)]
    return np.concatenate([p["dx"] for p in parts]), np.concatenate([p["u"] for p in parts])


def test_round_zero_labels_are_the_expert_flying(labels):
    dx, u = labels
    assert dx.shape[1] == 12 and u.shape[1] == 54 and len(dx) == len(u) >= 6
    assert np.abs(u).max() <= 0.2 + 1e-15 and np.abs(u).max() > 1e-3  # the expert acted, inside its bound
    flight = label_flight((TINY, 0, 0, None))
    assert np.array_equal(flight["u"], flight["u_pilot"])  # round 0: the pilot is the expert


@pytest.mark.parametrize("targets", ["effect", "knots"])
def test_numpy_inference_equals_the_library_prediction(labels, targets):
    dx, u = labels
    cfg = replace(TINY, targets=targets)
    mlp, (x_mean, x_scale), (y_mean, y_scale, Q) = fit_network(dx, u, cfg, fit_iterations=50)
    policy = policy_of(mlp, (x_mean, x_scale), (y_mean, y_scale, Q), cfg, {})
    probe = np.concatenate([dx, 3.0 * dx[::-1]])  # also outside the data, where tanh saturates
    library = (y_mean + y_scale * mlp.predict((probe - x_mean) / x_scale)) @ Q
    assert np.abs(unclipped(policy, probe) - library).max() <= 1e-12
    assert np.abs(forward(policy, probe)).max() <= 0.2


def test_the_effect_targets_map_back_to_the_knots_in_the_orbit_directions(labels):
    """u -> y -> u is the projection on the 12 directions that move the next boundary (V V^T u)."""
    from fwuav_mpc.studies.train import effect_basis, targets_of

    _, u = labels
    y, Q = targets_of(u, TINY)
    V, w = effect_basis(TINY)
    assert y.shape == (len(u), 12) and np.allclose(y @ Q, u @ V @ V.T, rtol=0, atol=1e-14)
    assert np.all(w >= 20.0) and w[0] > 500.0  # the top direction: W B's largest singular value


@pytest.mark.parametrize("targets", ["effect", "knots"])
def test_training_on_a_tiny_set_lowers_the_imitation_loss(labels, targets):
    """The fit's own loss (target_rms), after 1 iteration and after the budget, against predicting the mean."""
    from fwuav_mpc.studies.train import targets_of

    dx, u = labels
    cfg = replace(TINY, targets=targets, alpha=1e-4)
    one, trained = fit(dx, u, cfg, {}, fit_iterations=1), fit(dx, u, cfg, {})
    y = targets_of(u, cfg)[0]
    spread = float(np.sqrt(np.mean((y - y.mean(0)) ** 2)))  # the loss of predicting the mean
    assert target_rms(trained, dx, u, cfg) < 0.2 * target_rms(one, dx, u, cfg)
    assert target_rms(trained, dx, u, cfg) < 0.1 * spread
    if targets == "knots":
        assert imitation_rms(trained, dx, u) < 0.1 * float(np.sqrt(np.mean((u - u.mean(0)) ** 2)))


def test_the_fit_is_the_same_bits_twice(labels):
    dx, u = labels
    a, b = fit(dx, u, TINY, {}), fit(dx, u, TINY, {})
    assert all(np.array_equal(x, y) for x, y in zip(a.weights + a.biases, b.weights + b.biases))


def test_a_policy_file_reads_back_bit_for_bit(tmp_path, labels):
    policy = fit(*labels, TINY, {"note": "x"}, fit_iterations=20)
    save_policy(policy, tmp_path / "p.npz")
    back = load_policy(tmp_path / "p.npz")
    for a, b in zip(policy.weights + policy.biases + (policy.x_mean, policy.y_scale, policy.X_d0),
                    back.weights + back.biases + (back.x_mean, back.y_scale, back.X_d0)):
        assert np.array_equal(a, b)
    assert back.meta["note"] == "x" and back.activation == policy.activation


def test_not_a_policy_file_is_refused_naming_it(tmp_path):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not numpy")
    with pytest.raises(ControllerError, match="bad.npz: not a policy file"):
        load_policy(bad)
    with pytest.raises(ControllerError, match="missing.npz: no such file"):
        LearnedController(ControlSetup(), tmp_path / "missing.npz")


@pytest.mark.parametrize("setup, field", [
    (ControlSetup(variant="consistent"), "variant"),
    (ControlSetup(substeps_per_period=200), "substeps_per_period"),
    (ControlSetup(delta_rates="without"), "delta_rates"),
    (ControlSetup(sixth_control="psi_m"), "sixth_control"),
])
def test_a_policy_for_another_plant_is_refused_naming_the_field(setup, field):
    with pytest.raises(ControllerError, match=f"trained for {field} "):
        LearnedController(setup)


def test_a_policy_for_another_orbit_is_refused():
    policy = load_policy(SHIPPED_POLICY)
    other = replace(policy, X_d0=policy.X_d0 + np.r_[1e-6, np.zeros(17)])
    assert mismatch(policy, ControlSetup()) is None
    with pytest.raises(ControllerError, match="orbit"):
        LearnedController(ControlSetup(), other)


def test_policy_validation_names_the_array():
    policy = load_policy(SHIPPED_POLICY)
    with pytest.raises(ValueError, match="x_mean, x_scale"):
        replace(policy, x_scale=-policy.x_scale)
    with pytest.raises(ValueError, match="layer 1"):
        replace(policy, weights=(policy.weights[0], policy.weights[0]) + policy.weights[2:])
    with pytest.raises(TrainError, match="--hidden"):
        TrainConfig(hidden=(0,))


def test_the_shipped_policy_flies_the_papers_state_as_its_training_report_says():
    """From the paper's initial state the shipped policy reproduces the errors its training measured
    (policies/paper.training.json, written by ./fwuav train) and ends below where it started."""
    import json

    report = json.loads(SHIPPED_POLICY.with_suffix(".training.json").read_text())
    flown = fly(LearnedController(ControlSetup()), 6).errors
    assert len(flown) == 7 and flown[6] < flown[0]
    np.testing.assert_allclose(flown, report["paper_initial_errors"], rtol=1e-9, atol=0)
    assert report["samples"] == load_policy(SHIPPED_POLICY).meta["samples"]


def test_the_shipped_policy_says_where_it_comes_from():
    meta = load_policy(SHIPPED_POLICY).meta
    for key in ("reference", "variant", "substeps_per_period", "expert", "expert_settings", "samples", "flights",
                "seed", "commit", "command", "learning_library"):
        assert key in meta, key
    assert meta["command"].startswith("./fwuav train ") and meta["samples"] > 1000
    assert "+changes" not in meta["commit"]  # made from a committed tree


def test_the_controller_node_imports_no_learning_library():
    code = ("import sys; from fwuav_mpc.ros import controller_node; from fwuav_mpc.control.controller import ControlSetup; "
            "from fwuav_mpc.control.registry import make_controller; s = ControlSetup(); "
            "c = make_controller('learned', s); c.compute(s.boundary(0, 0.0, s.orbit.state0)); "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('sklearn', 'torch', 'threadpoolctl', 'joblib')]; "
            "print(bad); sys.exit(1 if bad else 0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_policy_maps_a_batch_row_by_row():
    policy = load_policy(SHIPPED_POLICY)
    rng = np.random.default_rng(3)
    dx = policy.x_mean + policy.x_scale * rng.standard_normal((5, 12))
    rows = np.concatenate([forward(policy, dx[i:i + 1]) for i in range(5)])
    assert np.allclose(forward(policy, dx), rows, rtol=0, atol=1e-15)
    assert isinstance(policy, Policy) and policy.n_u == 54
