"""vmsim.sweep against `vmsim sweep`: the rows of results.csv, the same files, on the C++
worker threads."""

import csv
import math

import pytest

import vmsim
from conftest import cli

SWEEP = "configs/sweeps/tracking_gain.yaml"


def cli_rows(out):
    cli("sweep", SWEEP, "-j", "2", "--set", "sim.duration=2", "--no-plot", "-q", "--out", str(out))
    with open(out / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_rows_are_the_cli_results(tmp_path):
    expected = cli_rows(tmp_path / "cli")
    rows = vmsim.sweep(SWEEP, jobs=2, set={"sim.duration": 2})
    assert len(rows) == len(expected) == 4
    for mine, theirs in zip(rows, expected):
        assert list(mine) == list(theirs)  # the columns, in results.csv's order
        for key, text in theirs.items():
            value = mine[key]
            if isinstance(value, str):
                assert value == text, key
            elif math.isnan(value):
                assert math.isnan(float(text)), key
            else:
                assert value == float(text), key
    assert [r["index"] for r in rows] == [0, 1, 2, 3]
    assert all(r["status"] == "ok" for r in rows)
    # Without feedforward a lag r w / sqrt(K^2 + w^2) remains on the circle (r = 0.3 m, w = 2 pi / 5);
    # with it the error decays as e^(-K t) from 0.225 m.
    by = {(r["controller.feedforward"], r["controller.gain"]): r for r in rows}
    w = 2 * math.pi / 5
    assert by[("false", 10)]["final_position_error_m"] == pytest.approx(0.3 * w / math.hypot(10, w), rel=2e-3)
    assert by[("true", 10)]["final_position_error_m"] < 1e-3


def test_outputs_are_the_cli_files(tmp_path):
    cli_rows(tmp_path / "cli")
    vmsim.sweep(SWEEP, jobs=2, set={"sim.duration": 2}, out=tmp_path / "py")
    for name in ("results.csv", "sweep.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_one_worker_gives_the_same_rows():
    assert vmsim.sweep(SWEEP, jobs=1, set={"sim.duration": 1}) == vmsim.sweep(SWEEP, jobs=2,
                                                                                set={"sim.duration": 1})


@pytest.mark.parametrize("kwargs", [
    {"jobs": 0},
    {"jobs": 2.5},
    {"jobs": True},
    {"set": {"controller.gain": 1}},  # a swept key
    {"set": {"sim.duration": -1}},
])
def test_bad_input_raises_config_error(kwargs):
    with pytest.raises(vmsim.ConfigError):
        vmsim.sweep(SWEEP, **kwargs)


@pytest.mark.parametrize("path", ["configs/sweeps/no_such_sweep.yaml", 7, "configs/default.yaml"])
def test_a_bad_sweep_file_raises_config_error(path):
    with pytest.raises(vmsim.ConfigError):
        vmsim.sweep(path)
