"""sandbox/sweeps/push_stance_errors.py: task errors at delays around each push of a run (docs/results.md, H5)."""
import csv
import subprocess
import sys

import pytest

from conftest import SCENARIOS, SOURCE_DIR, cli, requires_sandbox

SCRIPT = SOURCE_DIR / "sandbox" / "sweeps" / "push_stance_errors.py"


@pytest.fixture(autouse=True)
def _sandbox():
    requires_sandbox()


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("h5")
    subprocess.run([cli(), "sandbox", "run", str(SCENARIOS / "h5_pushes.yaml"), "--duration", "5.5", "--out", str(out),
                    "--no-plots", "--no-replay"], check=True, capture_output=True)
    return out


def log_value(run, column, t):
    """The last row of log.csv at or before t, read here independently of the script."""
    value = None
    with open(run / "log.csv") as f:
        for row in csv.DictReader(f):
            if float(row["time"]) > t + 1e-9:
                break
            value = float(row[column])
    return value


def script(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True)


def test_means_and_lists_are_the_logs_values_at_the_delays(run):
    # Pushes at 1, 3 and 5 s (H5: one every 2 s from 1 s).
    done = script(run, "--delays=-0.002,0.3", "--pushes", "2", "--every", "1", "--columns", "err_posture")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    mean_row = next(l for l in lines if l.startswith("| err_posture |"))
    before = [log_value(run, "err_posture", t - 0.002) for t in (1.0, 3.0)]
    after = [log_value(run, "err_posture", t + 0.3) for t in (1.0, 3.0)]
    assert after[0] > 10 * before[0] > 0  # the push moves the stance
    cells = [float(c) for c in mean_row.strip("|").split("|")[1:]]
    assert cells == pytest.approx([sum(before) / 2, sum(after) / 2], rel=1e-3)
    listed = [l for l in lines if l.startswith("| 1 |") or l.startswith("| 2 |") or l.startswith("| 3 |")]
    assert len(listed) == 3
    assert float(listed[2].strip("|").split("|")[3]) == pytest.approx(log_value(run, "err_posture", 5.3), rel=1e-3)


def test_an_unknown_column_is_named(run):
    done = script(run, "--columns", "err_nothing")
    assert done.returncode != 0 and "no column err_nothing" in done.stderr and "err_posture" in done.stderr


def test_a_directory_without_a_run_is_named(tmp_path):
    done = script(tmp_path)
    assert done.returncode == 2 and "has no events.csv" in done.stderr
