"""The cache of SUMO's input files (tuner.simulation.cache): keyed by everything that
shapes them (the settings, SUMO's version, the source of the modules that write them
and the values of their constants), and reused for the same inputs, in this process
or another."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tuner.simulation import cache as scenario_cache
from tuner.simulation import network, simulator
from tuner.simulation.network import build_scenario
from tuner.simulation.sites import load_site
from tuner.site import network_site
from tuner.site.demand import Demand

pytestmark = pytest.mark.sumo

ROOT = Path(network.__file__).parents[2]  # the checkout: tuner/ and scenarios/


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("TUNER_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_the_cache_key_changes_with_the_sumo_version(cache, monkeypatch, intersection, profile1):
    demand = Demand(profile1, horizon_s=600.0)
    first = build_scenario(intersection, demand).directory
    monkeypatch.setattr(simulator, "version", lambda: "1.9.2")
    older = build_scenario(intersection, demand)
    assert older.directory != first
    # what differs between versions: SUMO 1.9's detectors take `freq`, not `period`
    assert 'freq="86400"' in older.additional.read_text()
    assert 'period="86400"' in (first / older.additional.name).read_text()


@pytest.mark.parametrize(
    ("constant", "value", "file", "expected"),
    [
        ("QUEUE_SPEED_M_S", 15.0 / 3.6, "signals_detectors.add.xml", 'speedThreshold="4.166667"'),
        ("QUEUE_MAX_GAP_M", 25.0, "signals_detectors.add.xml", 'jamThreshold="25"'),
        ("VEHICLE_TYPE", "passenger", "demand.rou.xml", 'type="passenger"'),
    ],
)
def test_a_changed_constant_builds_new_files(
    cache, monkeypatch, intersection, profile1, constant, value, file, expected
):
    demand = Demand(profile1, horizon_s=600.0)
    before = build_scenario(intersection, demand).directory
    monkeypatch.setattr(network, constant, value)
    after = build_scenario(intersection, demand).directory
    assert after != before
    assert expected in (after / file).read_text()
    assert expected not in (before / file).read_text()


def test_a_changed_constant_of_another_module_builds_new_site_files(cache, monkeypatch):
    site = load_site("cologne1")
    before = build_scenario(site, None).additional
    monkeypatch.setattr(network_site, "STOP_BAR_DETECTOR_M", 6.0)
    after = build_scenario(site, None).additional
    assert after.parent != before.parent
    assert 'length="6.0"' in after.read_text()
    assert 'length="6.0"' not in before.read_text()


def test_a_constant_the_key_cannot_read_stops_the_build(cache, monkeypatch, intersection, profile1):
    monkeypatch.setattr(network, "QUEUE_MAX_GAP_M", {20.0})
    message = "tuner.simulation.network.QUEUE_MAX_GAP_M: the cache key cannot read a set"
    with pytest.raises(TypeError, match=re.escape(message)):
        build_scenario(intersection, Demand(profile1, horizon_s=600.0))
    assert not cache.exists()


def test_the_key_reads_every_tuner_module_the_writers_import():
    modules = scenario_cache._sources(network.__name__)
    writers = {
        "tuner.simulation.network",
        "tuner.simulation.cache",
        "tuner.controllers.sumo_programs",  # SUMO's programs (_additional, program_additional)
        "tuner.site.demand",  # Demand.flows (_routes)
        "tuner.site.signal",  # Signal.state (_tl_logic)
        "tuner.simulation.sumo_net",  # read_signal (subject_signal, site_signal)
        "tuner.site.network_site",  # STOP_BAR_DETECTOR_M (build_site_scenario)
    }
    assert writers <= set(modules)
    assert all(name.startswith("tuner.") for name in modules)
    assert not any(name.startswith(("tuner.search", "tuner.report")) for name in modules)


BUILD_FOUR = """
import collections, pathlib
reads = collections.Counter()
read_bytes = pathlib.Path.read_bytes
def counting(path):
    if path.suffix == ".py":
        reads[path] += 1
    return read_bytes(path)
pathlib.Path.read_bytes = counting
from tuner.simulation.network import build_scenario
from tuner.site.demand import Demand
from tuner.site.intersection import load_intersection
from tuner.site.profile import load_profile
profile = load_profile("profile1")
for arrivals in ("random", "platoon"):
    for scale in (1.0, 1.2):
        demand = Demand(profile, arrivals, scale, scale, 600.0)
        print(build_scenario(load_intersection(), demand).directory.name)
print(len(reads), max(reads.values()))
"""


def build_four(cwd, cache):
    """The four scenarios' directories built by a fresh process in `cwd` (the tuner
    there), and how many source files it read, at most how many times each."""
    out = subprocess.run(
        [sys.executable, "-c", BUILD_FOUR],
        capture_output=True,
        text=True,
        cwd=cwd,
        env={**os.environ, "TUNER_CACHE_DIR": str(cache)},
        timeout=120,
    )
    assert out.returncode == 0, out.stderr
    *directories, counts = out.stdout.split("\n")[:-1]
    files, most_reads = map(int, counts.split())
    return directories, files, most_reads


def test_the_same_inputs_have_the_same_key_in_every_process_and_reuse_the_files(
    cache, intersection, profile1
):
    demand = Demand(profile1, "platoon", 1.2, 1.2, 600.0)
    files = build_scenario(intersection, demand)
    written = {path.name: path.stat().st_mtime_ns for path in files.directory.iterdir()}
    again = build_scenario(intersection, demand)
    assert again == files
    assert {path.name: path.stat().st_mtime_ns for path in again.directory.iterdir()} == written

    directories, files_read, most_reads = build_four(ROOT, cache)
    assert files.directory.name == directories[3]  # platoon at 1.2
    assert len(set(directories)) == 4
    assert files_read == len(scenario_cache._sources(network.__name__)) and most_reads == 1


def test_an_edit_to_a_module_the_writers_import_builds_new_files(tmp_path, cache):
    """In a copy of tuner: a comment added to tuner/site/demand.py changes every key."""
    shutil.copytree(ROOT / "tuner", tmp_path / "tuner", ignore=shutil.ignore_patterns("*.pyc"))
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    before, *_ = build_four(tmp_path, cache)
    demand_py = tmp_path / "tuner" / "site" / "demand.py"
    demand_py.write_text(demand_py.read_text() + "# edited\n")
    after, *_ = build_four(tmp_path, cache)
    assert set(after).isdisjoint(before)
