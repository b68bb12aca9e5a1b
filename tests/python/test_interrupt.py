"""Ctrl-C in Python stops a run or a sweep cleanly: KeyboardInterrupt, the outputs whole."""

import json
import os
import signal
import subprocess
import sys
import time

from conftest import REPO, read_log

SCRIPT = """
import sys, vmsim
print("started", flush=True)
try:
    {call}
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(7)
print("finished", flush=True)
"""


def interrupted(call, wait_for):
    """Runs `call` in a fresh interpreter, sends SIGINT once `wait_for` exists; returns its stdout."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    p = subprocess.Popen([sys.executable, "-c", SCRIPT.format(call=call)], cwd=REPO, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not os.path.exists(wait_for) and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.05)
    time.sleep(0.3)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 7, (out, err)
    return out


def test_ctrl_c_stops_a_run_with_its_outputs_whole(tmp_path):
    out = tmp_path / "run"
    interrupted(f"vmsim.run('configs/default.yaml', set={{'sim.duration': 2000}}, out={str(out)!r})",
                out / "config.effective.yaml")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "cancelled"
    log, _ = read_log(out / "log.csv")
    assert 0 < len(log["t"]) == summary["control_ticks"] < 200001
    assert log["t"][-1] == summary["sim_time_s"]


def test_ctrl_c_stops_a_sweep_and_keeps_the_finished_runs(tmp_path):
    out = tmp_path / "sweep"
    interrupted(f"vmsim.sweep('configs/sweeps/tracking_gain.yaml', jobs=2, set={{'sim.duration': 3000}}, "
                f"out={str(out)!r})", out / "progress.csv")
    assert (out / "results.csv").exists()
    info = json.loads((out / "sweep.json").read_text())
    assert info["complete"] is False
