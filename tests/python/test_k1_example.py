"""examples/python/k1_priority_switching.py, shortened to 2 s phases: in each phase the task on top
has the smallest error, and no step fails."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR, requires_sandbox

TOP = {"2>1>3": "elbow", "1>2>3": "end_effector", "1>3>2": "end_effector", "3>1>2": "posture"}


def test_the_example_switches_priorities():
    requires_sandbox()
    script = SOURCE_DIR / "examples" / "python" / "k1_priority_switching.py"
    run = subprocess.run([sys.executable, str(script), "--phase", "2"], capture_output=True, text=True,
                         env=dict(os.environ), timeout=600)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    header = lines[0].split()
    assert header == ["phase", "end_effector", "elbow", "posture"]
    rows = {line.split()[0]: dict(zip(header[1:], map(float, line.split()[1:]))) for line in lines[1:5]}
    assert list(rows) == list(TOP)
    for phase, top in TOP.items():
        errors = rows[phase]
        assert errors[top] == min(errors.values()), (phase, errors)
    assert rows["2>1>3"]["elbow"] < 1e-3 and rows["3>1>2"]["posture"] < 1e-3
    # The end effector on top stops at the obstacle plane: 0.22 m from its target behind it.
    assert abs(rows["1>3>2"]["end_effector"] - 0.22) < 0.01
    assert lines[-1] == "failed steps: 0"
