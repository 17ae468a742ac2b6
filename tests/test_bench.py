"""./fwuav bench --json: the figures it prints, in a file whose shape does not depend on --only (one key
per section run). A measurement command: nothing here asserts a speed."""
from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NODE = ["--node-periods", "2", "--node-repeats", "1", "--memory-periods", "0"]


def bench(env, out: Path, *args: str) -> tuple[subprocess.CompletedProcess, dict]:
    run = subprocess.run([str(ROOT / "fwuav"), "bench", *args, "--json", str(out)], capture_output=True, text=True,
                         env=env, timeout=900)
    assert run.returncode == 0, run.stdout + run.stderr
    return run, json.loads(out.read_text(), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))


def test_the_node_section_writes_the_figures_it_prints(tmp_path, ros_env):
    run, doc = bench(ros_env, tmp_path / "node.json", "--only", "node", *NODE)
    assert list(doc) == ["node"]
    node = doc["node"]
    assert node["periods"] == 2 and len(node["wall_per_period_s"]) == 1 and node["every_message_recorded"] == [True]
    printed = re.search(r"^median\s+([0-9.]+)\s+([0-9.]+)x\s+([0-9.]+)x$", run.stdout, re.M)
    assert printed, run.stdout
    assert float(printed.group(1)) == round(node["median_wall_per_period_s"], 4)
    assert float(printed.group(2)) == round(node["median_real_time_factor"], 2)
    assert float(printed.group(3)) == round(node["median_ratio_to_kernel"], 1)
    assert node["median_ratio_to_kernel"] == node["median_wall_per_period_s"] / node["kernel_wall_per_period_s"]
    assert node["median_real_time_factor"] == node["period_s"] / node["median_wall_per_period_s"]


def test_the_shape_is_one_key_per_section_whatever_only_selects(tmp_path, ros_env):
    _, one = bench(ros_env, tmp_path / "one.json", "--only", "model", "--repeats", "1", "--batch", "2")
    _, two = bench(ros_env, tmp_path / "two.json", "--only", "model", "node", "--repeats", "1", "--batch", "2", *NODE)
    assert list(one) == ["model"] and list(two) == ["model", "node"]
    assert set(one["model"]) == set(two["model"]) and one["model"]
