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
