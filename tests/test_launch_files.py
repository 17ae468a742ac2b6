"""The launch files (share/<package>/launch/*.launch.xml) against the nodes they start. Nothing here can run
them (no ros2 launch on PyPI; docs/ros2.md, "Launch files"), so what can be checked is checked: each is
installed, each node's executable is in the install, its name is the node's own (params files and
namespaced topics depend on it), each parameter it sets is one the executable declares, with a value of
the declared type and range once the arguments' defaults are substituted and the value is read as
launch_ros reads it (YAML), and every argument is declared, described and used."""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from test_params_files import NODES, SRC

LAUNCH_FILES = sorted(SRC.glob("*/launch/*.launch.xml"))
SUBSTITUTION = re.compile(r"\$\((\S+)(?: ([^)]*))?\)")
#: a value for a required argument (no default) of each name, as a user gives it
REQUIRED = {"bag": "my_bag"}


def _by_exec(package: str, executable: str):
    for name, (pkg, _, table, node_name) in NODES.items():
        if (pkg, name) == (package, executable):
            return table, node_name
    raise AssertionError(f"{package}/{executable}: not an executable of the project")


def _resolve(text: str, args: dict[str, str]) -> str:
    def sub(m: re.Match) -> str:
        assert m.group(1) == "var", f"substitution $({m.group(1)} ...) is not checked here: {text}"
        assert m.group(2) in args, f"$(var {m.group(2)}) has no <arg>"
        return args[m.group(2)]
    return SUBSTITUTION.sub(sub, text)


def _args(root: ET.Element) -> dict[str, str]:
    out = {}
    for a in root.iter("arg"):
        assert a.get("description"), f"arg {a.get('name')} has no description"
        out[a.get("name")] = a.get("default", REQUIRED.get(a.get("name")))
        assert out[a.get("name")] is not None, f"arg {a.get('name')}: required, give it a value in REQUIRED"
    return out


def test_every_package_ships_launch_files():
    assert {p.parent.parent.name for p in LAUNCH_FILES} == {"fwuav_sim", "fwuav_mpc"}
    assert {p.name for p in LAUNCH_FILES} >= {"sim.launch.xml", "record.launch.xml", "replay.launch.xml",
                                              "controller.launch.xml", "closed_loop.launch.xml"}


@pytest.mark.parametrize("path", LAUNCH_FILES, ids=lambda p: p.name)
def test_the_launch_file_is_installed_to_share(path):
    from ament_index_python.packages import get_package_share_directory

    installed = Path(get_package_share_directory(path.parent.parent.name)) / "launch" / path.name
    assert installed.read_text() == path.read_text()


@pytest.mark.parametrize("path", LAUNCH_FILES, ids=lambda p: p.name)
def test_every_node_and_parameter_exists_with_a_valid_value(path):
    from ament_index_python.packages import get_package_prefix

    root = ET.parse(path).getroot()
    assert root.tag == "launch"
    args = _args(root)
    used = set(SUBSTITUTION.findall(path.read_text()))
    assert {name for kind, name in used if kind == "var"} == set(args), "an <arg> is declared but not used"
    nodes = list(root.iter("node"))
    assert nodes
    for node in nodes:
        package, executable = node.get("pkg"), node.get("exec")
        assert (Path(get_package_prefix(package)) / "lib" / package / executable).is_file(), (package, executable)
        table, node_name = _by_exec(package, executable)
        assert node.get("name") == node_name
        declared = {p.name: p for p in table}
        for param in node.iter("param"):
            assert param.get("from") is None, "params files in launch files are not checked here"
            name = param.get("name")
            assert name in declared, f"{path.name}: {executable} has no parameter {name}"
            value = yaml.safe_load(_resolve(param.get("value"), args))  # as launch_ros reads a value
            declared[name].check("" if value is None else value)


def test_the_closed_loop_passes_its_arguments_to_every_node_that_shares_them():
    """scenario is the simulator's start and the controller's reference orbit; periods ends both; ahead
    makes the simulator wait for the first command only (free-running, as ./fwuav demo pairs them)."""
    root = ET.parse(SRC / "fwuav_mpc" / "launch" / "closed_loop.launch.xml").getroot()
    params = {n.get("exec"): {p.get("name"): p.get("value") for p in n.iter("param")} for n in root.iter("node")}
    assert params["sim_node"]["scenario"] == params["controller_node"]["reference"] == "$(var scenario)"
    assert params["sim_node"]["periods"] == params["controller_node"]["periods"] == "$(var periods)"
    assert params["sim_node"]["wait_first_command"] == params["controller_node"]["ahead"] == "$(var ahead)"
    assert params["record_node"]["output"] == "$(var bag)"
    assert params["sim_node"]["wait_for_subscribers"] == "2"  # the recorder and the controller
    assert {n.get("namespace") for n in root.iter("node")} == {"$(var namespace)"}
