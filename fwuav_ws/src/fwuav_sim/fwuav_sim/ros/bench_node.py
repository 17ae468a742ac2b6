"""The simulator node with the recorder running, as separate processes over DDS on loopback:
wall time per flapping period, real-time factor, and the recorder's memory over a long run.
Called from ``./fwuav bench``; a measurement, not a test."""
from __future__ import annotations

import re
import time
from pathlib import Path

import yaml

from fwuav_sim.ros.launch import NodeProcess, loopback_env, own_domain, stop_all
from fwuav_sim.topics import topic

DONE = re.compile(r"done: (\d+) periods, .* in ([0-9.]+) s wall")


def _env() -> dict:
    return loopback_env(own_domain("bench"))  # launch.DOMAINS


def _rss_mib(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        kb = next(int(line.split()[1]) for line in f if line.startswith("VmRSS"))
    return kb / 1024.0


def _recorded_counts(bag: Path) -> dict[str, int]:
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    return {t["topic_metadata"]["name"]: t["message_count"] for t in meta["topics_with_message_count"]}


def run_recorded(periods: int, tmp: Path, name: str = "bag") -> dict:
    """Fly ``periods`` open-loop periods at full speed (lock-step, no controller) while recording.

    Returns the wall time per period [s] logged by the sim node, the messages recorded and the
    expected counts, and the bag's path."""
    env = _env()
    rec = NodeProcess("fwuav_sim.ros.record_node", {"output": str(tmp / name)}, env, tmp / f"{name}-rec.log")
    procs = [rec]
    try:  # Ctrl-C or SIGTERM (to this process only) stops the nodes too
        rec.wait_for("recording to")
        procs.append(NodeProcess("fwuav_sim.ros.sim_node", {"periods": periods, "wait_for_subscribers": 1}, env,
                                 tmp / f"{name}-sim.log"))
        sim = procs[-1]
        rc = sim.popen.wait()
    finally:
        stop_all(procs)
    text = sim.text()
    m = DONE.search(text)
    if rc != 0 or not m:
        raise RuntimeError(f"sim_node failed ({rc}):\n{text}")
    got = _recorded_counts(tmp / name)
    expected = {topic("body_state"): periods * 100 + 1, topic("markers"): periods}
    return {"wall_per_period_s": float(m.group(2)) / int(m.group(1)), "recorded": got, "expected": expected,
            "complete": all(got.get(k) == v for k, v in expected.items()), "bag": tmp / name}


def recorder_memory(source_bag: Path, loops: int, tmp: Path, rate: float = 1.0) -> dict:
    """Replay ``source_bag`` ``loops`` times at ``rate`` into a fresh recorder, sampling the
    recorder's resident memory; returns [(messages recorded so far, MiB)], sent and recorded counts."""
    env = _env()
    rec = NodeProcess("fwuav_sim.ros.record_node", {"output": str(tmp / "long")}, env, tmp / "long-rec.log")
    procs = [rec]
    try:
        rec.wait_for("recording to")
        rep = NodeProcess("fwuav_sim.ros.replay_node", {"bag": str(source_bag), "loop": loops, "rate": rate,
                                                    "wait_for_subscribers": 1}, env, tmp / "long-rep.log")
        procs.append(rep)
        samples = []
        while rep.running():
            time.sleep(1.0)
            meta = tmp / "long" / "metadata.yaml"
            n = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]["message_count"] if meta.exists() else 0
            samples.append((n, _rss_mib(rec.popen.pid)))
        time.sleep(1.0)
    finally:
        stop_all(procs)
    sent = loops * sum(_recorded_counts(source_bag).values())
    return {"rss": samples, "sent": sent, "recorded": sum(_recorded_counts(tmp / "long").values())}


def node_section(args) -> dict:
    """Sim node + recorder as processes: time per period with every topic published and recorded,
    then the recorder's memory over a long recording. Returns the figures (``--json``)."""
    import tempfile

    import numpy as np

    from fwuav_sim.scenario import load_scenario

    from fwuav_sim.benchmark import time_period, load_average, machine
    from fwuav_sim.model.state import make_model

    sc = load_scenario("hover_abdomen")
    T = float(sc.kinematics.T)
    kernel_s, _ = time_period(make_model("paper"), sc.kinematics, sc.state0, 100, 7, "numba")
    n = args.node_periods
    print(f"\nmachine: {machine()}; load average before: {load_average() or 'unknown'}")
    print(f"kernel (this run, one trajectory through simulate()): {kernel_s * 1e3:.3f} ms/period "
          f"({T / kernel_s:.1f}x real time); the node figures below as a multiple of it")
    print(f"\nsim_node (lock-step, no controller: open loop at full speed) + record_node, {n} periods, "
          "100 substeps, every topic published and recorded")
    print(f"{'run':<32}{'s/period':>16}{'real-time factor':>18}{'x kernel':>10}  recorded")
    walls, complete, figures = [], [], {"periods": n, "period_s": T, "substeps_per_period": 100}
    with tempfile.TemporaryDirectory(prefix="fwuav-bench-") as tmp:
        for k in range(args.node_repeats):
            r = run_recorded(n, Path(tmp), f"run{k}")
            walls.append(r["wall_per_period_s"])
            complete.append(bool(r["complete"]))
            status = "all" if r["complete"] else f"INCOMPLETE {r['recorded']} (expected {r['expected']})"
            print(f"{f'run {k + 1}':<32}{walls[-1]:>16.4f}{T / walls[-1]:>17.2f}x{walls[-1] / kernel_s:>9.1f}x  {status}",
                  flush=True)
        med = float(np.median(walls))
        print(f"{'median':<32}{med:>16.4f}{T / med:>17.2f}x{med / kernel_s:>9.1f}x")
        print(f"load average after: {load_average() or 'unknown'}")
        figures.update(wall_per_period_s=walls, median_wall_per_period_s=med, median_real_time_factor=T / med,
                       every_message_recorded=complete, kernel_wall_per_period_s=kernel_s,
                       median_ratio_to_kernel=med / kernel_s, machine=machine())
        if args.memory_periods:
            loops = max(1, args.memory_periods // n)
            print(f"\nrecord_node memory: the {n}-period bag replayed {loops} times at 1x "
                  f"({loops * n} periods of messages), VmRSS sampled every second")
            m = recorder_memory(r["bag"], loops, Path(tmp))
            rss = m["rss"]
            for f in (0.1, 0.25, 0.5, 0.75, 1.0):
                i = min(len(rss) - 1, int(f * (len(rss) - 1)))
                print(f"  {rss[i][0]:>9d} messages recorded: {rss[i][1]:7.1f} MiB")
            print(f"  sent {m['sent']}, recorded {m['recorded']}")
            figures["recorder_memory"] = {"periods": loops * n, "rss_mib": [[k, v] for k, v in rss], "sent": m["sent"],
                                          "recorded": m["recorded"]}
    return figures
