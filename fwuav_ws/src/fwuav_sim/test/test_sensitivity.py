"""Table 2 both ways (docs/model.md §9). The published recipe on the §9 orbit reproduces the paper
(a reproduction check: every non-zero entry rounds to the paper's integer, the hand-set zeros zero). The clean
derivative: structural zeros by symmetry, and it is a derivative (it survives a change of eps and
of the step count). The --json layout."""
from __future__ import annotations

import json

import numpy as np
import pytest

from fwuav_sim.scenario import load_scenario
from fwuav_sim.studies.sensitivity import (ANTISYMMETRIC, CLEAN_EPS, PAPER_TABLE2, ROW_SCALES, SYMMETRIC,
                                           clean_table, published_zeros, table2)


@pytest.fixture(scope="module")
def orbit():
    return load_scenario("hover_abdomen")


@pytest.fixture(scope="module")
def clean(orbit):
    return clean_table(orbit)


@pytest.fixture(scope="module")
def published():
    return table2(load_scenario("hover_table2"), "published")


#: The paper prints Table 2 in integers: a reproduction rounds to them. Largest |computed - paper|
#: over the 15 non-zero entries, measured: 0.47 (f1 at dphi_0s); the margin to 0.5 is 0.03.
PRINTED_HALF_UNIT = 0.5


def test_published_recipe_reproduces_table2(published):
    """Every non-zero entry rounds to the paper's integer (within PRINTED_HALF_UNIT); the 21 zeros
    the recipe sets by hand (docs/model.md §9.1, written out in published_zeros) are the paper's
    zeros, and three of them are large when computed: (f2, dpsi_0k) 22.9, (M1, dtheta_0k) -18.6,
    (M1, dpsi_0k) -5.7 (docs/model.md §9.1; checked to the paper's printing unit)."""
    values, computed = published
    nonzero = PAPER_TABLE2 != 0
    assert np.abs(values - PAPER_TABLE2)[nonzero].max() < PRINTED_HALF_UNIT
    assert np.all(values[published_zeros()] == 0.0)
    assert np.all(published_zeros() == ~nonzero)  # the hand-set zeros are exactly the paper's zeros
    np.testing.assert_allclose(computed[[1, 3, 3], [5, 4, 5]], [22.9, -18.6, -5.7], rtol=0, atol=PRINTED_HALF_UNIT)


def test_published_recipe_needs_its_frames():
    from fwuav_sim.model.params import ParameterError

    with pytest.raises(ParameterError, match="frame"):
        table2(load_scenario("hover_table2"), "published", "body")
    with pytest.raises(ParameterError, match="recipe: must be one of clean, published"):
        table2(load_scenario("hover_table2"), "mine")


@pytest.mark.parametrize("frame", ["inertial", "body"])
def test_clean_structural_zeros_by_symmetry(orbit, frame):
    T = clean_table(orbit, frame=frame)
    rel = np.abs(T) / np.abs(T).max(1, keepdims=True)  # per row (force / moment)
    assert rel[np.ix_([1, 3, 5], SYMMETRIC)].max() < 1e-9  # f2, M1, M3
    assert rel[np.ix_([0, 2, 4], ANTISYMMETRIC)].max() < 1e-9  # f1, f3, M2
    assert rel[np.ix_([0, 2, 4], SYMMETRIC)].max() > 1e-2 and rel[np.ix_([1, 3, 5], ANTISYMMETRIC)].max() > 1e-2


def _rel_by_group(a, b):
    """Largest |a - b| in each row group (forces, moments) relative to b's largest entry there."""
    d = np.abs(a - b)
    return d[:3].max() / np.abs(b[:3]).max(), d[3:].max() / np.abs(b[3:]).max()


def test_clean_is_a_derivative_under_refinement(orbit, clean):
    """Central differences at eps and eps/2, and at 2x the substeps, agree to 5 % of each row group's
    largest entry (measured 3.4 % / 2.0 % and 1.4 % / 1.1 %: the loads are not smooth in time, see
    sensitivity.CLEAN_EPS); a one-sided difference at eps/2 agrees to first order (15 %)."""
    half = clean_table(orbit, CLEAN_EPS / 2)
    assert max(_rel_by_group(half, clean)) < 0.05
    finer = clean_table(orbit, substeps=2 * orbit.substeps_per_period)
    assert max(_rel_by_group(finer, clean)) < 0.05
    one_sided = clean_table(orbit, CLEAN_EPS / 2, one_sided=True)
    assert max(_rel_by_group(one_sided, clean)) < 0.15


def test_clean_frames_differ_only_in_the_force(orbit, clean):
    body = clean_table(orbit, frame="body")
    np.testing.assert_allclose(body[3:], clean[3:], rtol=0, atol=1e-12)
    assert np.abs(body[:3] - clean[:3]).max() > 0.1 * np.abs(clean[:3]).max()


def test_json_has_the_documented_keys(tmp_path, capsys):
    from fwuav_sim.verb import parse
    from fwuav_sim.verb import sensitivity as verb

    out = tmp_path / "t2.json"
    assert verb.main(parse(verb, ["--frame", "body", "--json", str(out)])) == 0
    header = capsys.readouterr().out
    assert "clean derivative" in header and "body frame" in header
    doc = json.loads(out.read_text())
    assert {"recipe", "orbit", "rows", "columns", "values", "paper"} <= set(doc)
    assert doc["recipe"] == "clean" and doc["orbit"] == "hover_abdomen"
    assert np.array(doc["values"]).shape == (6, 6) and np.array(doc["paper"]).shape == (6, 6)
    np.testing.assert_array_equal(doc["paper"], PAPER_TABLE2)
    np.testing.assert_allclose(doc["values"], clean_table(load_scenario("hover_abdomen"), frame="body")
                               * ROW_SCALES[:, None], rtol=1e-12)
