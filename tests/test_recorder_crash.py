"""kill -9 of a recorder mid-run: at most the last chunk is lost and every reader reads the rest.

A second recorder runs alongside and is closed cleanly; its bag is the reference for what was
published. The victim's metadata counts the messages of its completed chunks: read just before the
kill, that count is what must survive it."""
from __future__ import annotations

import time
from pathlib import Path

import pytest
import yaml

from processes import Proc

from fwuav_sim.bag import BagReader, mcap_file

CHUNK_S = 0.2


def durable_count(bag: Path) -> int:
    meta = bag / "metadata.yaml"
    if not meta.exists():
        return 0
    return yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]["message_count"]


@pytest.fixture(scope="module")
def crashed(tmp_path_factory, ros_env):
    tmp = tmp_path_factory.mktemp("crash")
    victim, witness = tmp / "victim", tmp / "witness"
    rec_a = Proc.node("victim", "fwuav_sim.ros.record_node", {"output": str(victim), "time_source": "wall",
                                                           "chunk_seconds": CHUNK_S}, ros_env, tmp)
    rec_b = Proc.node("witness", "fwuav_sim.ros.record_node", {"output": str(witness), "time_source": "wall"}, ros_env, tmp)
    rec_a.wait_for("recording to")
    rec_b.wait_for("recording to")
    # 0.2x real time (~1,200 messages/s): chunks of ~240 messages
    sim = Proc.node("sim", "fwuav_sim.ros.sim_node", {"periods": 0, "lockstep": False, "real_time_factor": 0.2,
                                                  "wait_for_subscribers": 2}, ros_env, tmp)
    try:
        end = time.monotonic() + 60
        while durable_count(victim) < 3000 and time.monotonic() < end:
            time.sleep(0.02)
        assert durable_count(victim) >= 3000, rec_a.output() + sim.output()
        time.sleep(0.13)  # somewhere inside a chunk (where the kill lands; the checks hold anywhere)
        durable = durable_count(victim)  # chunks written before the kill: these must all survive it
        rec_a.kill()
    finally:
        sim.interrupt()
        rec_b.interrupt()
        rec_a.kill()
    return {"victim": victim, "witness": witness, "durable": durable}


def _ours(bag: Path) -> list:
    return [(m.topic, m.log_time_ns, m.data) for m in BagReader(bag).messages()]


def test_every_reader_reads_the_killed_bag(crashed):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    from rosbags.highlevel import AnyReader

    ours = _ours(crashed["victim"])
    assert len(ours) >= durable_count(crashed["victim"]) > 0
    with open(mcap_file(crashed["victim"]), "rb") as f:
        n_mcap = sum(1 for *_, msg in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages()
                     if msg is not None)
    with AnyReader([crashed["victim"]]) as reader:
        n_rosbags = sum(1 for c, _, raw in reader.messages() if reader.deserialize(raw, c.msgtype) is not None)
    assert n_mcap == n_rosbags == len(ours)


def test_at_most_the_last_chunk_is_lost(crashed):
    victim = _ours(crashed["victim"])
    witness = _ours(crashed["witness"])
    body_v = [d for t, _, d in victim if t == "/fwuav/body_state"]
    body_w = [d for t, _, d in witness if t == "/fwuav/body_state"]
    assert body_w[:len(body_v)] == body_v  # the victim kept a prefix of the stream, unchanged
    # every message of the chunks completed before the kill is read back: only the open chunk is lost
    assert len(victim) >= crashed["durable"] >= 3000
    assert len(witness) > len(victim)  # the stream went on after the kill


def test_sigterm_closes_the_bag_with_its_summary(tmp_path, ros_env):
    import signal

    from mcap.reader import make_reader

    bag = tmp_path / "term"
    rec = Proc.node("term_recorder", "fwuav_sim.ros.record_node", {"output": str(bag)}, ros_env, tmp_path)
    rec.wait_for("recording to")
    sim = Proc.node("term_sim", "fwuav_sim.ros.sim_node", {"periods": 1, "wait_for_subscribers": 1}, ros_env, tmp_path)
    assert sim.wait() == 0
    rec.popen.send_signal(signal.SIGTERM)
    assert rec.wait() == 0
    with open(mcap_file(bag), "rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None and summary.statistics.channel_message_counts
    body = next(c.id for c in summary.channels.values() if c.topic == "/fwuav/body_state")
    assert summary.statistics.channel_message_counts[body] == 101
