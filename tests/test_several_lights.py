"""A SUMO-network site of several lights: the intersection file names them, each runs
its own controller, and its cycles are measured light by light (RESCO's cologne8)."""

from pathlib import Path

import pytest

from tuner.controllers import registry
from tuner.errors import InputError
from tuner.simulation.evaluation import evaluate
from tuner.simulation.network import site_signals
from tuner.simulation.sites import load_site
from tuner.site.intersection import INTERSECTIONS_DIR

COLOGNE8 = INTERSECTIONS_DIR / "cologne8.toml"
LIGHTS = (
    "247379907",
    "252017285",
    "256201389",
    "26110729",
    "280120513",
    "32319828",
    "62426694",
    "cluster_1098574052_1098574061_247379905",
)


def site_file(tmp_path: Path, old: str = "", new: str = "") -> Path:
    """cologne8's intersection file with `old` replaced by `new`, its paths kept."""
    text = COLOGNE8.read_text().replace("../networks/", f"{INTERSECTIONS_DIR}/../networks/")
    path = tmp_path / "site.toml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.fixture(scope="module")
def cologne8():
    return load_site("cologne8")


def test_all_names_every_light_of_the_net_with_its_programs_min_greens(cologne8):
    assert cologne8.tls_ids == LIGHTS
    phases = [len(light.timing.min_green_s) for light in cologne8.lights]
    assert phases == [len(signal.phases) for signal in site_signals(cologne8)]
    assert all(light.timing.min_green_s == (5.0,) * n for light, n in zip(cologne8.lights, phases))
    first = cologne8.lights[0]
    assert first.program_green_s == (33.0, 6.0, 33.0, 6.0) and first.timing.yellow_s == 3.0


def test_a_list_names_some_lights_and_a_table_gives_one_lights_min_greens(tmp_path):
    path = site_file(tmp_path, 'tls_ids = "all"', 'tls_ids = ["62426694", "247379907"]')
    path.write_text(path.read_text() + '[timing.min_green_s]\n"247379907" = [7, 5, 7, 5]\n')
    site = load_site(path)
    assert site.tls_ids == ("62426694", "247379907")
    assert [light.timing.min_green_s for light in site.lights] == [(5.0,) * 3, (7.0, 5.0, 7.0, 5.0)]


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            'tls_ids = "all"',
            'tls_ids = ["62426694", "nt6"]',
            r"site.toml: network.tls_ids: no traffic light 'nt6' in the net; the net's are "
            r"247379907, 252017285, ",
        ),
        (
            'tls_ids = "all"',
            'tls_ids = ["62426694", "62426694"]',
            r"network.tls_ids: \[\"62426694\", \"62426694\"\] names one twice; give each once",
        ),
        (
            'tls_ids = "all"',
            'tls_ids = "all"\ntls_id = "62426694"',
            r"network.tls_ids: give tls_id \(one light\) or tls_ids",
        ),
        (
            "yellow_s = 3.0",
            "yellow_s = 3.0\nmin_green_s = [5.0, 5.0]",
            r"timing.min_green_s: a list serves one light; this site controls 8; give a table",
        ),
        (
            "yellow_s = 3.0",
            'yellow_s = 3.0\nmin_green_s = { "62426694" = [5.0] }',
            r"timing.min_green_s.62426694: 1 values for the 3 green phases of '62426694'",
        ),
        (
            "yellow_s = 3.0",
            'yellow_s = 3.0\nmin_green_s = { "6242669" = [5.0] }',
            r"timing.min_green_s.6242669: unknown light",
        ),
    ],
)
def test_a_bad_light_is_named_in_one_line(tmp_path, old, new, message):
    with pytest.raises(InputError, match=message):
        load_site(site_file(tmp_path, old, new))


@pytest.mark.sumo
def test_the_networks_programs_run_light_by_light_each_cycle_its_programs(cologne8):
    result = evaluate(cologne8, None, registry.NETWORK_PROGRAM, {}, seed=1)
    assert set(result.light_cycles) == set(LIGHTS) and result.cycles == []
    assert result.overall.max_outs == 0  # a pretimed green never maxes out
    cycle_s = {
        signal.tls_id: sum(step.duration_s for step in signal.program)
        for signal in site_signals(cologne8)
    }
    for light, cycles in result.light_cycles.items():
        complete = [c for c in cycles if c.complete]
        assert len(complete) > 30 and {c.length_s for c in complete} == {cycle_s[light]}
    assert set(result.phases) == {
        f"{s.tls_id} {p.name}" for s in site_signals(cologne8) for p in s.phases
    }


@pytest.mark.sumo
def test_each_light_runs_its_own_controller_from_its_own_values(cologne8):
    scaled = evaluate(cologne8, None, "typical", {"gmax_scale": 1.0}, seed=1)
    greens = {s.tls_id: s for s in site_signals(cologne8)}
    by_light = {
        f"{light.tls_id}.gmax{k}": green_s
        for light in cologne8.lights
        for k, green_s in enumerate(light.program_green_s, 1)
    }
    spelled = evaluate(cologne8, None, "typical", by_light, seed=1)
    assert spelled.overall == scaled.overall and spelled.light_cycles == scaled.light_cycles
    for light in cologne8.lights:
        served = [g for c in scaled.light_cycles[light.tls_id] for g in c.greens if g.green_s]
        assert served, light.tls_id
        for k, phase in enumerate(greens[light.tls_id].phases):
            mine = [g for g in served if g.phase == phase.name]
            assert all(g.max_green_s == light.program_green_s[k] for g in mine)
            assert all(g.green_s >= g.max_green_s - 1e-9 for g in mine if g.max_out)
    first = LIGHTS[0]
    wider = evaluate(cologne8, None, "typical", {**by_light, f"{first}.gmax1": 60.0}, seed=1)
    phase_0 = greens[first].phases[0].name
    tops = {g.max_green_s for c in wider.light_cycles[first] for g in c.greens if g.green_s}
    assert 60.0 in tops and {c.green(phase_0).max_green_s for c in wider.light_cycles[first]} <= {
        60.0,
        None,
    }


@pytest.mark.sumo
def test_one_light_of_a_net_is_controlled_and_the_others_keep_their_programs(tmp_path):
    site = load_site(site_file(tmp_path, 'tls_ids = "all"', 'tls_id = "62426694"'))
    assert registry.get("typical").parameters_for(site)[0].name == "gmax1"
    gmax_s = {"gmax1": 40.0, "gmax2": 10.0, "gmax3": 30.0}
    result = evaluate(site, None, "typical", gmax_s, seed=1)
    assert result.light_cycles == {} and len(result.cycles) > 20
    (signal,) = site_signals(site)
    for cycle in result.cycles:
        for k, phase in enumerate(signal.phases, 1):
            assert cycle.green(phase.name).max_green_s in (gmax_s[f"gmax{k}"], None)
