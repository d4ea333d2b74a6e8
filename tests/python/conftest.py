"""Shared fixtures of the Python tests (ctest runs them with PYTHONPATH at the build's python/)."""
import os
import pathlib

import numpy as np
import pytest

import hierarch

SOURCE_DIR = pathlib.Path(os.environ.get("HIERARCH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
MODELS = SOURCE_DIR / "sandbox" / "models"
CONFIGS = SOURCE_DIR / "sandbox" / "configs"
SCENARIOS = SOURCE_DIR / "sandbox" / "scenarios"
KUKA_URDF = MODELS / "kuka_lwr4.urdf"
HUMANOID_URDF = MODELS / "humanoid32.urdf"


def cli():
    """The `hierarch` command line of the same build (HIERARCH_CLI), or skip."""
    path = os.environ.get("HIERARCH_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("HIERARCH_CLI not set: run through ctest")
    return path


def requires_sandbox():
    if not hierarch.has_sandbox():
        pytest.skip("this build has no sandbox")


@pytest.fixture
def kuka():
    model = hierarch.Model.from_urdf(str(KUKA_URDF))
    return model, hierarch.Data(model)


@pytest.fixture
def humanoid():
    model = hierarch.Model.from_urdf(str(HUMANOID_URDF), base="floating")
    return model, hierarch.Data(model)


@pytest.fixture
def rng():
    return np.random.default_rng(7)
