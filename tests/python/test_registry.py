"""The plugin registry from Python: the same search path and plugins as the C++ side."""
import pathlib

import pytest

import hierarch


def test_plugins_load_from_the_search_path_beside_libhierarch():
    registry = hierarch.registry()
    assert registry.solver_types() == ["ghc", "ghc-quasistatic", "hqp", "tsid", "weighted"]
    assert {"cartesian", "posture", "com", "momentum", "wrench", "force"} <= set(registry.task_types())
    assert {"active-set", "ipopt", "nlopt"} <= set(registry.qp_backend_types())
    assert registry.provider_of("qp", "active-set") == "built-in"
    assert registry.provider_of("solver", "ghc") == "hierarch-plugin-solver-ghc.so"
    # <directory of libhierarch.so>/hierarch/plugins: the build tree's lib/ here.
    library = next(line.split()[-1] for line in open("/proc/self/maps") if "libhierarch.so" in line)
    beside_library = pathlib.Path(library).parent / "hierarch" / "plugins"
    assert str(beside_library) in hierarch.Registry.search_path()
    assert (beside_library / "hierarch-plugin-solver-ghc.so").is_file()
    assert registry.load_errors == []


def test_a_bad_library_is_a_registry_error_naming_it():
    with pytest.raises(hierarch.RegistryError, match="/nowhere/hierarch-plugin-x.so"):
        hierarch.registry().load_library("/nowhere/hierarch-plugin-x.so")
