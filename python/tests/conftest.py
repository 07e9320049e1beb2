"""Where the tests find gnplab: ctest sets GNPLAB_EXE and GNPLAB_SOURCE_DIR, and PYTHONPATH to the
build's python/ folder."""
import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("GNPLAB_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
GNPLAB = os.environ.get("GNPLAB_EXE", str(SOURCE / "build" / "gnplab"))
SCENARIOS = sorted((SOURCE / "scenarios").glob("*.yaml"))
DATA = pathlib.Path(__file__).resolve().parent / "data"


@pytest.fixture
def short_evolution():
    return DATA / "short_evolution.yaml"
