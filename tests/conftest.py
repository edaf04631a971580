"""Shared fixtures: the paper's intersection and a private scenario cache."""

import pytest

from tuner.scenario import load_intersection, load_profile


@pytest.fixture(autouse=True, scope="session")
def _scenario_cache(tmp_path_factory):
    """Build SUMO files into a cache private to this test session."""
    mp = pytest.MonkeyPatch()
    mp.setenv("TUNER_CACHE_DIR", str(tmp_path_factory.mktemp("cache")))
    yield
    mp.undo()


@pytest.fixture(scope="session")
def intersection():
    return load_intersection()


@pytest.fixture(scope="session")
def profile1():
    return load_profile("profile1")
