"""vmsim.run against the CLI: the same files byte for byte, the same numbers in the arrays,
the CLI's messages for bad input, never a crash."""

import json
import os
import threading
import time

import numpy as np
import pytest

import vmsim
from conftest import REPO, cli, cli_run, read_log, summary_without_wall_time

SETS = {"controller.gain": 4, "sim.duration": 2}
SET_ARGS = ["controller.gain=4", "sim.duration=2"]


def test_version_is_the_cli_version():
    out = cli("--version").stdout.strip()
    assert out == f"vmsim {vmsim.__version__} (MuJoCo {vmsim.mujoco_version})"


def test_files_are_byte_identical_to_the_cli(tmp_path):
    cli_run("configs/default.yaml", tmp_path / "cli", SET_ARGS)
    r = vmsim.run("configs/default.yaml", set=SETS, out=tmp_path / "py")
    assert r.status == "ok"
    with open(tmp_path / "cli" / "log.csv", "rb") as a, open(tmp_path / "py" / "log.csv", "rb") as b:
        assert a.read() == b.read()
    assert summary_without_wall_time(tmp_path / "cli" / "summary.json") == summary_without_wall_time(
        tmp_path / "py" / "summary.json")
    assert (tmp_path / "py" / "config.effective.yaml").read_text() == (
        tmp_path / "cli" / "config.effective.yaml").read_text()


def test_arrays_hold_the_numbers_of_log_csv(tmp_path):
    cli_run("configs/planar_dls_inside.yaml", tmp_path)
    expected, header = read_log(tmp_path / "log.csv")
    r = vmsim.run("configs/planar_dls_inside.yaml")  # out=None: nothing kept
    assert r.out is None
    assert r.log.columns == header
    for c in header:
        assert r.log[c].dtype == np.float64
        np.testing.assert_array_equal(r.log[c], np.array(expected[c]), err_msg=c)
    with open(tmp_path / "summary.json") as f:
        cli_summary = json.load(f)
    for key in ("status", "rms_position_error_m", "final_position_error_m", "control_ticks", "dofs"):
        assert r.summary[key] == cli_summary[key], key


def test_a_dict_config_runs_as_its_yaml(tmp_path):
    cli_run("configs/planar_dls_inside.yaml", tmp_path)
    config = {
        "model": {"mjcf": "mjcf/planar2.xml", "q0": [0.3, 1.2]},  # relative to the working directory
        "sim": {"mode": "kinematic", "duration": 6},
        "task": {"space": "planar"},
        "target": {"path": "static", "point": [0.8, 1.0, 0]},
        "controller": {"method": "dls", "damping": 0.1, "gain": 2, "speed_limit": 4},
    }
    r = vmsim.run(config)
    expected, header = read_log(tmp_path / "log.csv")
    for c in header:
        np.testing.assert_array_equal(r.log[c], np.array(expected[c]), err_msg=c)


def test_overrides_take_python_values():
    r = vmsim.run("configs/planar_dls_inside.yaml", set={"controller.gain": 3.5, "sim.duration": 1,
                                                          "controller.feedforward": False,
                                                          "model.q0": np.array([0.3, 1.0])})
    assert r.summary["gain"] == [3.5]
    assert r.summary["feedforward"] is False
    assert r.log["q_theta2"][0] == 1.0
    assert r.log["t"][-1] == pytest.approx(1.0)


def cli_error(*args):
    p = cli(*args, check=False)
    assert p.returncode == 2, p.stderr
    prefix = "vmsim run: error: "
    assert p.stderr.startswith(prefix)
    return p.stderr[len(prefix):].strip()


def test_config_error_carries_the_cli_message(tmp_path):
    expected = cli_error("run", "configs/default.yaml", "--set", "controller.gain=-1", "--out", str(tmp_path / "c"))
    with pytest.raises(vmsim.ConfigError) as e:
        vmsim.run("configs/default.yaml", set={"controller.gain": -1}, out=tmp_path / "p")
    assert str(e.value) == expected
    assert "controller.gain" in str(e.value)
    assert not (tmp_path / "p").exists()  # bad input writes nothing, not even the directory
    with pytest.raises(vmsim.ConfigError):
        vmsim.Simulation("configs/default.yaml", set={"controller.gain": -1}, out=tmp_path / "s")
    assert not (tmp_path / "s").exists()


def test_unknown_key_names_file_and_line():
    bad = os.path.join(REPO, "configs", "default.yaml")
    expected = cli_error("run", bad, "--set", "controller.gian=4")
    with pytest.raises(vmsim.ConfigError) as e:
        vmsim.run(bad, set={"controller.gian": 4})
    assert str(e.value) == expected


@pytest.mark.parametrize("config, sets", [
    (42, None),
    ("", None),
    ("configs/no_such_file.yaml", None),
    ({"sim": {"duration": float("nan")}}, None),
    ({"model": {"mjcf": "mjcf/no_such_model.xml"}}, None),
    ({"sim": {"duration": "long"}}, None),
    ("configs/default.yaml", {"sim.duration": object()}),
    ("configs/default.yaml", {"sim.duration": float("inf")}),
    ("configs/default.yaml", {3: 1}),
    ("configs/default.yaml", ["sim.duration=2"]),
    ("configs/default.yaml", {"sim.timestep": 0}),
    ("configs/default.yaml", {"no.such": 1}),
])
def test_bad_input_raises_config_error(config, sets):
    with pytest.raises(vmsim.ConfigError):
        vmsim.run(config, set=sets)


@pytest.mark.parametrize("out", [3, "", b"\0"])
def test_a_bad_out_raises_config_error(out):
    with pytest.raises((vmsim.ConfigError, ValueError)):
        vmsim.run("configs/planar_dls_inside.yaml", out=out)


def test_a_diverging_run_is_a_result(tmp_path):
    p = cli("run", "configs/default.yaml", "--set", "sim.divergence_error=0.01", "--out", str(tmp_path), "-q",
            check=False)
    assert p.returncode == 1
    r = vmsim.run("configs/default.yaml", set={"sim.divergence_error": 0.01})
    assert r.status == "diverged"
    assert r.summary["status"] == "diverged"
    assert r.reason == json.loads((tmp_path / "summary.json").read_text())["reason"]


def test_a_second_run_on_the_same_out_is_refused(tmp_path):
    sim = vmsim.Simulation("configs/planar_dls_inside.yaml", out=tmp_path)
    with pytest.raises(vmsim.ConfigError):
        vmsim.run("configs/planar_dls_inside.yaml", out=tmp_path)
    sim.result()


def test_the_gil_is_released_during_a_run():
    counted = []
    box = {}

    def work():
        box["r"] = vmsim.run("configs/default.yaml", set={"sim.duration": 100})

    t = threading.Thread(target=work)
    start = time.perf_counter()
    t.start()
    n = 0
    while t.is_alive():
        n += 1
    counted.append(n)
    elapsed = time.perf_counter() - start
    assert box["r"].status == "ok"
    # Held GIL: the loop would advance only at the interpreter's switch interval (5 ms), a few
    # hundred times; released, it spins freely (millions of iterations a second).
    assert elapsed > 0.05
    assert n > 20000 * elapsed
