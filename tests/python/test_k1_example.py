"""examples/python/k1_priority_switching.py, shortened to 2 s phases: each switch moves the errors the
way the hierarchy says (docs/python.md gives the full 8 s run beside `hierarch sandbox run`), and no
step fails."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR, requires_sandbox

PHASES = ["2>1>3", "1>2>3", "1>3>2", "3>1>2"]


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
    assert list(rows) == PHASES
    # Elbow on top: it converges (0.0066 m after 2 s; 7.8e-7 after the scenario's 8 s).
    assert rows["2>1>3"]["elbow"] < 0.01 and rows["2>1>3"]["elbow"] == min(rows["2>1>3"].values())
    # End effector on top: it stops at the obstacle plane, 0.22 m from its target behind it.
    for phase in ("1>2>3", "1>3>2"):
        assert abs(rows[phase]["end_effector"] - 0.22) < 0.005, (phase, rows[phase])
    # The elbow demoted below the posture loses (0.0218 -> 0.0623 m); the posture put on top gains.
    assert rows["1>3>2"]["elbow"] > 2 * rows["1>2>3"]["elbow"]
    assert rows["3>1>2"]["posture"] < 0.2 * rows["1>3>2"]["posture"]
    assert lines[-1] == "failed steps: 0"
