"""sandbox/sweeps/single_push_limits.py: the bisection of one push's size per direction (docs/results.md, H5)."""
import json
import subprocess
import sys

import pytest

from conftest import SCENARIOS, SOURCE_DIR, cli, requires_sandbox

SCRIPT = SOURCE_DIR / "sandbox" / "sweeps" / "single_push_limits.py"
H5 = SCENARIOS / "h5_pushes.yaml"


@pytest.fixture(autouse=True)
def _sandbox():
    requires_sandbox()


def limits(tmp_path, *extra):
    return subprocess.run([sys.executable, str(SCRIPT), "--hierarch", cli(), "--scenario", str(H5), "--out",
                           str(tmp_path), *extra], capture_output=True, text=True)


def test_two_steps_of_the_bisection_under_tsid_forward(tmp_path):
    # tsid's H5 controller survives one forward push of 4.25 N s and not one of
    # 6.125 (its limit is about 5.2: docs/results.md, H5).
    done = limits(tmp_path, "--solvers", "tsid", "--directions", "+x", "--steps", "2", "--jobs", "1")
    assert done.returncode == 0, done.stderr
    report = json.loads((tmp_path / "limits.json").read_text())
    result = report["results"]["tsid"]["+x"]
    assert [t["size"] for t in result["trials"]] == [4.25, 6.125]
    assert [t["survived"] for t in result["trials"]] == [True, False]
    assert (result["largest_survived"], result["smallest_not_survived"]) == (4.25, 6.125)
    assert "| tsid | 4.25 / 6.12 |" in done.stdout
    # Each trial is a run of its own with one push, at t = 1, towards +x.
    metrics = json.loads((tmp_path / "tsid" / "+x" / "1" / "metrics.json").read_text())
    assert metrics["pushes_judged"] == 1 and metrics["pushes_survived"] == 0
    assert metrics["push_smallest_not_survived"] == pytest.approx(6.125, abs=1e-9)


def test_bad_arguments_are_named(tmp_path):
    done = limits(tmp_path, "--directions", "+z")
    assert done.returncode == 2 and "unknown direction(s) +z" in done.stderr
    no_pushes = SCENARIOS / "k1_priority_switching.yaml"
    done = subprocess.run([sys.executable, str(SCRIPT), "--hierarch", cli(), "--scenario", str(no_pushes)],
                          capture_output=True, text=True)
    assert done.returncode == 2 and "has no 'pushes' block" in done.stderr


def test_set_is_passed_to_every_trial(tmp_path):
    done = limits(tmp_path, "--solvers", "tsid", "--directions", "+y", "--steps", "1", "--jobs", "1",
                  "--set", "controller.tasks.2.weight=0.5")
    assert done.returncode == 0, done.stderr
    report = json.loads((tmp_path / "limits.json").read_text())
    assert report["set"] == ["controller.tasks.2.weight=0.5"]
    metrics = json.loads((tmp_path / "tsid" / "+y" / "0" / "metrics.json").read_text())
    assert metrics["pushes_judged"] == 1 and metrics["pushes_survived"] == 1  # 4.25 N s sideways: tsid's limit is 7.4
    # The assignments reach the runs: a bad one is the run's own error, named.
    done = limits(tmp_path / "bad", "--solvers", "tsid", "--directions", "+y", "--steps", "1", "--set", "controller.nokey.x=1")
    assert done.returncode == 2 and "nokey" in done.stderr
