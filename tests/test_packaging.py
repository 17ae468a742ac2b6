"""The colcon workspace is laid out the ament way, so `ros2 run` finds executables on a ROS 2 install."""
from __future__ import annotations

import configparser
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parent.parent / "fwuav_ws" / "src"


@pytest.mark.parametrize("package", ["fwuav_msgs", "fwuav_sim", "fwuav_mpc"])
def test_package_is_in_the_ament_index(package):
    from ament_index_python.packages import get_package_share_directory

    share = Path(get_package_share_directory(package))
    assert (share / "package.xml").exists()
    name = ET.parse(share / "package.xml").getroot().findtext("name")
    assert name == package


@pytest.mark.parametrize("package", ["fwuav_sim", "fwuav_mpc"])
def test_python_executables_install_to_lib_package(package):
    """ament_python: console scripts go to lib/<package>/, where `ros2 run` looks."""
    cfg = configparser.ConfigParser()
    cfg.read(SRC / package / "setup.cfg")
    assert cfg["install"]["install_scripts"] == f"$base/lib/{package}"
    assert cfg["develop"]["script_dir"] == f"$base/lib/{package}"
    root = ET.parse(SRC / package / "package.xml").getroot()
    assert root.find("export/build_type").text == "ament_python"


def test_message_package_generates_python_types():
    from fwuav_msgs import msg

    assert msg.WingKinematicsCommand.N_PARAMS == 6


@pytest.mark.parametrize("executable", ["sim_node", "record_node", "replay_node"])
def test_node_executables_are_where_ros2_run_looks(executable, ros_env):
    """`ros2 run fwuav_sim <executable>` runs <prefix>/lib/fwuav_sim/<executable>."""
    import os
    import subprocess

    from ament_index_python.packages import get_package_prefix

    path = Path(get_package_prefix("fwuav_sim")) / "lib" / "fwuav_sim" / executable
    assert path.exists() and os.access(path, os.X_OK)
    # sim_node refuses periods = -5; record_node and replay_node refuse to run without output / bag
    run = subprocess.run([str(path), "--ros-args", "-p", "periods:=-5"], capture_output=True, text=True, timeout=120,
                         env=ros_env)
    assert run.returncode == 2 and "invalid parameter" in run.stderr, run.stderr  # it started, checked its input


# -- dependencies: package.xml declares what the code imports ---------------------------------------
#: Top-level module -> rosdep key. ROS packages are their own key; the -pip keys are not in rosdistro
#: (no mcap, mcap-ros2-support, rosbags, Dask distributed or pyarrow entry in rosdep/python.yaml, as far
#: as checked) and are defined in
#: fwuav_ws/rosdep.yaml.
ROSDEP_KEYS = {
    "numpy": "python3-numpy", "scipy": "python3-scipy", "yaml": "python3-yaml", "numba": "python3-numba",
    "matplotlib": "python3-matplotlib", "lz4": "python3-lz4", "mcap": "python3-mcap-pip",
    "mcap_ros2": "python3-mcap-ros2-support-pip", "rosbags": "python3-rosbags-pip", "pytest": "python3-pytest",
    "psutil": "python3-psutil", "distributed": "python3-distributed-pip", "pyarrow": "python3-pyarrow-pip",
    "gymnasium": "python3-gymnasium-pip", "sklearn": "python3-sklearn", "threadpoolctl": "python3-threadpoolctl-pip",
    **{m: m for m in ("rclpy", "rcl_interfaces", "builtin_interfaces", "ament_index_python", "std_msgs",
                      "geometry_msgs", "nav_msgs", "sensor_msgs", "visualization_msgs", "rosgraph_msgs", "tf2_msgs", "fwuav_msgs",
                      "fwuav_sim")},
}


def _third_party_imports(folder: Path, own: str) -> set[str]:
    import ast
    import sys

    out = set()
    for path in folder.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
                names = [node.module]
            else:
                continue
            out.update(n.split(".")[0] for n in names)
    return {m for m in out if m not in sys.stdlib_module_names and m not in (own, "__future__")}


def _depends(package: str, tag: str) -> set[str]:
    root = ET.parse(SRC / package / "package.xml").getroot()
    return {e.text for e in root.findall(tag)}


@pytest.mark.parametrize("package", ["fwuav_sim", "fwuav_mpc"])
def test_package_xml_declares_every_import_by_its_rosdep_key(package):
    code = _third_party_imports(SRC / package / package, package)
    tests = _third_party_imports(SRC / package / "test", package) - code
    unknown = sorted((code | tests) - set(ROSDEP_KEYS))
    assert not unknown, f"no rosdep key known for {unknown}: add it to ROSDEP_KEYS and package.xml"
    exec_deps = _depends(package, "exec_depend") | _depends(package, "depend")
    missing = sorted(ROSDEP_KEYS[m] for m in code if ROSDEP_KEYS[m] not in exec_deps)
    assert not missing, f"{package}/package.xml lacks <exec_depend> {missing}"
    test_deps = exec_deps | _depends(package, "test_depend")
    missing = sorted(ROSDEP_KEYS[m] for m in tests if ROSDEP_KEYS[m] not in test_deps)
    assert not missing, f"{package}/package.xml lacks <test_depend> {missing}"


def test_the_pip_only_keys_are_defined_and_pinned():
    """Every -pip key a package.xml uses is defined in fwuav_ws/rosdep.yaml (pip on Ubuntu and
    Debian), and its pip package is pinned in requirements.txt."""
    import yaml

    defined = yaml.safe_load((SRC.parent / "rosdep.yaml").read_text())
    pins = {line.split("==")[0].strip().lower() for line in
            (SRC.parent.parent / "requirements.txt").read_text().splitlines() if "==" in line}
    used = set().union(*(_depends(p, t) for p in ("fwuav_sim", "fwuav_mpc") for t in ("exec_depend", "test_depend")))
    pip_keys = sorted(k for k in used if k.endswith("-pip"))
    assert pip_keys == sorted(defined), (pip_keys, sorted(defined))
    for key in pip_keys:
        for os_name in ("ubuntu", "debian"):
            (pkg,) = defined[key][os_name]["pip"]["packages"]
            assert pkg.lower() in pins, f"{key}: {pkg} is not pinned in requirements.txt"


def test_the_docs_list_every_key_message_and_executable():
    """docs/ros2.md's recipe skips every -pip key of rosdep.yaml and names every key the package.xml
    files use, every interface of fwuav_msgs and every executable; rosdep.yaml's own recipe skips every
    key it defines (the lists went stale once: 3 of 7 keys, 5 of 7 messages)."""
    import re
    import yaml

    root = SRC.parent.parent
    ros2 = (root / "docs" / "ros2.md").read_text()
    defined = sorted(yaml.safe_load((SRC.parent / "rosdep.yaml").read_text()))
    skipped = re.search(r'--skip-keys "([^"]+)"', ros2).group(1).split()
    assert sorted(skipped) == defined
    rosdep_comment = " ".join(line.lstrip("# ") for line in (SRC.parent / "rosdep.yaml").read_text().splitlines()
                              if line.startswith("#"))
    assert all(key in rosdep_comment for key in defined), rosdep_comment
    used = set().union(*(_depends(p, t) for p in ("fwuav_sim", "fwuav_mpc") for t in ("exec_depend", "test_depend")))
    python_keys = sorted(k for k in used if k.startswith("python3-"))
    assert [k for k in python_keys if f"`{k}`" not in ros2] == []
    messages = sorted(p.stem for p in (SRC / "fwuav_msgs" / "msg").glob("*.msg"))
    assert [m for m in messages if f"`{m}`" not in ros2] == []
    scripts = []
    for package in ("fwuav_sim", "fwuav_mpc"):
        setup = (SRC / package / "setup.py").read_text()
        scripts += re.findall(r'"(\w+_node)\s*=', setup)
    assert scripts and [s for s in scripts if s not in ros2] == [], scripts
