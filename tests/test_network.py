"""SUMO's input files: the scenario cache is keyed by everything that shapes them."""

import dataclasses
import inspect
import os
import subprocess
import sys

import pytest

from tuner.controllers import sumo_programs
from tuner.paths import digest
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


READ_COUNT = """
import collections, inspect
calls = collections.Counter()
getsource = inspect.getsource
def counting(obj):
    calls[obj] += 1
    return getsource(obj)
inspect.getsource = counting
from tuner.simulation.network import build_scenario
from tuner.site.demand import Demand
from tuner.site.intersection import load_intersection
from tuner.site.profile import load_profile
profile = load_profile("profile1")
for arrivals in ("random", "platoon"):
    for scale in (1.0, 1.2):
        build_scenario(load_intersection(), Demand(profile, arrivals, scale, scale, 600.0))
print(len(calls), max(calls.values()))
"""


def test_the_templates_source_is_read_once_per_process(tmp_path):
    env = {**os.environ, "TUNER_CACHE_DIR": str(tmp_path)}
    out = subprocess.run(
        [sys.executable, "-c", READ_COUNT], capture_output=True, text=True, env=env, timeout=120
    )
    assert out.returncode == 0, out.stderr
    functions, most_reads = map(int, out.stdout.split())
    assert functions == 15 and most_reads == 1  # 4 scenarios, each template read once


def test_the_cache_key_is_the_hash_of_the_settings_and_the_templates_source(
    tmp_path, monkeypatch, intersection, profile1
):
    """The key's value as it always was, so existing caches stay valid."""
    monkeypatch.setenv("TUNER_CACHE_DIR", str(tmp_path))
    demand = Demand(profile1, "platoon", 1.2, 0.8, 600.0)
    files = build_scenario(intersection, demand)
    net = network.build_network(intersection)
    templates = [
        inspect.getsource(f)
        for f in (
            network._additional,
            network._tl_logic,
            sumo_programs,
            network._routes,
            Demand.flows,
            network._sumocfg,
            build_scenario,
            network.stop_bar_detector,
            network.subject_signal,
            network.read_signal,
            network.Signal,
            network._stop_bars,
            network._queue_area,
        )
    ]
    settings = (
        intersection.geometry,
        intersection.timing,
        intersection.upstream_signal,
        intersection.simulation,
    )
    key = digest(*settings, demand, net.parent.name, templates)
    assert files.directory.name == f"scenario-{key}"
    sources = [
        inspect.getsource(network._nodes_and_edges),
        inspect.getsource(network.build_network),
    ]
    geometry = dataclasses.asdict(intersection.geometry)
    assert net.parent.name == f"net-{digest(geometry, network.sumo.__version__, sources)}"
