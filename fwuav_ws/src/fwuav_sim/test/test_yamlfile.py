"""fwuav_sim.yamlfile: YAML that PyYAML accepts but a user did not mean is refused with FILE:LINE:COLUMN;
plain YAML reads as PyYAML reads it."""
from __future__ import annotations

import pytest
import yaml

from fwuav_sim.yamlfile import YamlFileError, load
from fwuav_sim.scenario import SCENARIO_DIR


@pytest.mark.parametrize("text, message", [
    ("a: 1\nb:\n  c: 2\n  c: 3\n", "f.yaml:4:3: key 'c' given twice (first at line 3)"),
    ("x: yes\n", "f.yaml:1:4: 'yes' is a boolean in YAML 1.1; write true or false"),
    ("Off: 1\n", "f.yaml:1:1: 'Off' is a boolean in YAML 1.1"),
    ("n: [1, 2, 010]\n", "f.yaml:1:11: '010' is an octal number in YAML 1.1 (8)"),
    ("t: 1:30\n", "f.yaml:1:4: '1:30' is a base-60 number in YAML 1.1"),
    ("? [a, b]\n: 1\n", "f.yaml:1:3: a key must be a plain name, got a sequence"),
    ("a: [1,\n", "f.yaml:2:1: not valid YAML: expected the node content, but found '<stream end>'"),
    ("a: 1\n---\nb: 2\n", "f.yaml:2:1: not valid YAML: but found another document"),
    ("a:\n\tb: 1\n", "f.yaml:2:1: not valid YAML: found character '\\t' that cannot start any token"),
])
def test_what_nobody_meant_is_refused_where_it_is(text, message):
    with pytest.raises(YamlFileError) as err:
        load(text, "f.yaml")
    assert str(err.value).startswith(message), str(err.value)
    assert "\n" not in str(err.value)


def test_plain_yaml_reads_as_pyyaml_reads_it_and_1e3_is_a_number():
    text = "a: 1\nb: 2.5\nc: true\nd: 'yes'\ne: [0, -3, .inf]\nf: {g: null}\nh: &k 7\ni: *k\nj: 0x10\n"
    assert load(text, "f.yaml") == yaml.safe_load(text)
    assert load("x: 1e3\ny: -2E-5\nz: '1e3'\n", "f.yaml") == {"x": 1000.0, "y": -2e-05, "z": "1e3"}


def test_a_ros_params_file_may_say_yes():
    """rcl reads yes/no/on/off as booleans in a params file itself; only the structure is ours."""
    assert load("n:\n  ros__parameters:\n    lockstep: yes\n", "p.yaml", yaml11_scalars=False) == \
        {"n": {"ros__parameters": {"lockstep": True}}}
    with pytest.raises(YamlFileError, match="key 'a' given twice"):
        load("a: 1\na: 2\n", "p.yaml", yaml11_scalars=False)


@pytest.mark.parametrize("path", sorted(SCENARIO_DIR.glob("*.yaml")), ids=lambda p: p.name)
def test_every_shipped_file_reads_as_before(path):
    text = path.read_text()
    assert load(text, path.name) == yaml.safe_load(text)
