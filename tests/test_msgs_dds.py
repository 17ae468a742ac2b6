"""Every fwuav_msgs type crosses real DDS between two processes unchanged, field by field."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from msg_samples import samples, to_plain

HELPERS = Path(__file__).resolve().parent / "helpers"


def _interface_names() -> set[str]:
    from ament_index_python.packages import get_package_share_directory

    share = Path(get_package_share_directory("fwuav_msgs"))
    return {p.stem for p in (share / "msg").glob("*.msg")}


def test_samples_cover_every_interface() -> None:
    assert set(samples()) == _interface_names()


@pytest.fixture(scope="module")
def received(ros_env: dict) -> dict:
    env = ros_env
    pub = subprocess.Popen([sys.executable, str(HELPERS / "msg_publisher.py"), "400"], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        sub = subprocess.run([sys.executable, str(HELPERS / "msg_subscriber.py"), "300"], env=env,
                             capture_output=True, text=True, timeout=420)
    finally:
        pub.terminate()
        pub.wait(timeout=20)
    assert sub.returncode == 0, f"subscriber did not receive every type:\n{sub.stdout}\n{sub.stderr}"
    return json.loads(sub.stdout.strip().splitlines()[-1])


def _leaves(tree, prefix=""):
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from _leaves(value, f"{prefix}.{key}" if prefix else key)
    elif isinstance(tree, list):
        for i, value in enumerate(tree):
            yield from _leaves(value, f"{prefix}[{i}]")
    else:
        yield prefix, tree


@pytest.mark.parametrize("type_name", sorted(samples()))
def test_message_received_field_by_field(received: dict, type_name: str) -> None:
    sent = dict(_leaves(to_plain(samples()[type_name])))
    got = dict(_leaves(received[type_name]))
    assert got.keys() == sent.keys()
    for field, value in sent.items():
        assert got[field] == value, f"{type_name}.{field}: sent {value!r}, received {got[field]!r}"
