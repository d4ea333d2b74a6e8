"""The package installed with the SDK (cmake --install, by the template_plugin_build fixture),
imported from the prefix alone: its extension finds the installed libhierarch.so, whose registry
loads the installed plugins."""
import os
import subprocess
import sys

import pytest

from conftest import CONFIGS

SCRIPT = """
import hierarch, json, numpy
c = hierarch.Controller.from_file(%r)
cmd = c.update(c.initial_state, 0.0)
libraries = sorted({line.split()[-1] for line in open("/proc/self/maps") if "libhierarch.so" in line})
print(json.dumps({"module": hierarch._hierarch.__file__, "status": cmd.status, "libraries": libraries,
                  "search_path": hierarch.Registry.search_path(), "tau_finite": bool(numpy.isfinite(cmd.tau).all())}))
"""


def test_import_from_the_installed_prefix():
    site = os.environ.get("HIERARCH_INSTALLED_PYTHONPATH")
    prefix = os.environ.get("HIERARCH_INSTALL_PREFIX")
    if not site or not prefix:
        pytest.skip("run through ctest (needs the installed prefix)")
    env = {"PATH": os.environ.get("PATH", "/usr/bin"), "PYTHONPATH": site, "PYTHONDONTWRITEBYTECODE": "1"}
    run = subprocess.run([sys.executable, "-c", SCRIPT % str(CONFIGS / "kuka_lwr4.yaml")], capture_output=True,
                         text=True, env=env, cwd="/")
    assert run.returncode == 0, run.stderr
    import json
    result = json.loads(run.stdout)
    prefix = os.path.realpath(prefix)
    assert os.path.realpath(result["module"]).startswith(os.path.join(prefix, "lib", "python"))
    assert result["libraries"], "no libhierarch.so mapped"
    for library in result["libraries"]:  # the installed SDK, not the build tree's
        assert os.path.realpath(library).startswith(os.path.join(prefix, "lib", "libhierarch.so")), library
    plugins = os.path.join(prefix, "lib", "hierarch", "plugins")
    assert os.path.realpath(result["search_path"][0]) == plugins
    assert os.path.isfile(os.path.join(plugins, "hierarch-plugin-solver-ghc.so"))
    assert result["status"] == "optimal" and result["tau_finite"]
