"""What the Python module's tests share: the repository, the CLI binary beside the
module (build/vmsim; VMSIM_BINARY overrides it), running the CLI and comparing outputs."""

import csv
import math
import os
import re
import subprocess
import tempfile

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VMSIM = os.environ.get("VMSIM_BINARY", os.path.join(REPO, "build", "vmsim"))


def pytest_configure(config):
    """Under TEST_TMPDIR (as the C++ tests), a fresh directory of its own for tmp_path."""
    base = os.environ.get("TEST_TMPDIR")
    if base and not config.option.basetemp:
        os.makedirs(base, exist_ok=True)
        config.option.basetemp = tempfile.mkdtemp(prefix="pytest-", dir=base)


@pytest.fixture(autouse=True)
def in_repo(monkeypatch):
    """Every test runs from the repository root, as the README's commands do."""
    monkeypatch.chdir(REPO)


def cli(*args, check=True):
    """Runs the vmsim CLI; returns the CompletedProcess (text)."""
    p = subprocess.run([VMSIM, *args], cwd=REPO, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"vmsim {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def cli_run(config, out, sets=()):
    args = ["run", config, "--out", str(out), "-q"]
    for s in sets:
        args += ["--set", s]
    return cli(*args)


def read_log(path):
    """log.csv as {column: [float]}, parsed independently of vmsim."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) for r in body] for i, name in enumerate(header)}, header


def summary_without_wall_time(path):
    """summary.json's text with the wall time (which differs between two runs) masked."""
    with open(path) as f:
        return re.sub(r'"wall_time_s": [^,\n]*', '"wall_time_s": X', f.read())


def agree(a, b):
    """Two numbers agree as scripts/check-outputs-agree.sh defines it."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= max(1e-12, 1e-9 * max(abs(a), abs(b)))


def disagreements(log_a, log_b, columns):
    """The (column, row, a, b) where two logs {column: values} differ beyond agree()."""
    out = []
    for c in columns:
        assert len(log_a[c]) == len(log_b[c]), f"{c}: {len(log_a[c])} vs {len(log_b[c])} rows"
        out += [(c, i, x, y) for i, (x, y) in enumerate(zip(log_a[c], log_b[c])) if not agree(x, y)]
    return out
