"""SUMO's input files: the scenario cache is keyed by everything that shapes them."""

import pytest

from tuner.simulation import network
from tuner.simulation.network import build_scenario
from tuner.site.demand import Demand

pytestmark = pytest.mark.sumo


def test_the_cache_key_changes_with_the_sumo_version_and_the_templates(
    tmp_path, monkeypatch, intersection, profile1
):
    monkeypatch.setenv("TUNER_CACHE_DIR", str(tmp_path))
    demand = Demand(profile1, horizon_s=600.0)
    first = build_scenario(intersection, demand).directory
    assert build_scenario(intersection, demand).directory == first  # reused

    monkeypatch.setattr(network.sumo, "__version__", "0.0.1")
    upgraded = build_scenario(intersection, demand).directory
    assert upgraded != first

    original_routes = network._routes

    def edited_routes(intersection, demand):
        return original_routes(intersection, demand).replace("<routes", "<!-- edited -->\n<routes")

    monkeypatch.setattr(network, "_routes", edited_routes)
    edited = build_scenario(intersection, demand)
    assert edited.directory not in (first, upgraded)
    assert "<!-- edited -->" in (edited.directory / "demand.rou.xml").read_text()
