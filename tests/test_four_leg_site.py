"""A four-leg junction as a SUMO-network site: `load_site` builds its net and flows,
pairs its min greens with the net's phases, and `tuner evaluate` runs it end to end
under its fixed-time plan and typical actuated control; bad files fail in one line."""

import json
import math

import pytest
import sumolib

from tests.test_four_leg import EXAMPLE
from tests.test_four_leg_net import csv_totals
from tuner.cli import main
from tuner.config import read_toml
from tuner.errors import InputError
from tuner.simulation.four_leg_net import build_four_leg, min_greens_s
from tuner.simulation.measures import Cycle
from tuner.simulation.network import site_signals
from tuner.simulation.sites import load_site
from tuner.site.four_leg import load_four_leg
from tuner.site.intersection import (
    FOUR_LEG,
    NETWORK,
    TEMPLATE,
    intersection_names,
    load_intersection,
    site_kind,
)
from tuner.site.network_site import NetworkSite
from tuner.site.signal import GreenPhase, Signal

COUNTS = (EXAMPLE.parent / "../counts/main-and-5th.csv").resolve()
PLAN = {
    "Main lefts": (5.0, 12.0),
    "Main through": (10.0, 36.0),
    "5th lefts": (5.0, 8.0),
    "5th through": (8.0, 24.0),
}  # name: (min green, fixed-plan green) in the example
TYPICAL = {"gmax1": 15, "gmax2": 40, "gmax3": 10, "gmax4": 25}


def write(tmp_path, old="", new="", counts=None):
    """The example with `old` replaced by `new`, its counts by absolute path (or `counts`)."""
    counts_path = COUNTS
    if counts is not None:
        counts_path = tmp_path / "counts.csv"
        counts_path.write_text(counts)
    text = EXAMPLE.read_text().replace('"../counts/main-and-5th.csv"', f'"{counts_path}"')
    path = tmp_path / "junction.toml"
    path.write_text(text.replace(old, new, 1))
    return path


def evaluate_json(tmp_path, capsys, *args) -> dict:
    out = tmp_path / "run.json"
    code = main(
        ["evaluate", "--intersection", "main-and-5th", "--seed", "1", "--json", str(out), *args]
    )
    assert code == 0, capsys.readouterr().err
    return json.loads(out.read_text())


def one_line_error(capsys, path) -> str:
    assert (
        main(["evaluate", "--intersection", str(path), "--controller", "fixed", "--seed", "1"]) == 2
    )
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    return err


def test_the_kind_of_each_shipped_file():
    kinds = {
        name: site_kind(read_toml(EXAMPLE.parent / f"{name}.toml", "intersection"))
        for name in ("calibrated", "cologne1", "main-and-5th")
    }
    assert kinds == {"calibrated": TEMPLATE, "cologne1": NETWORK, "main-and-5th": FOUR_LEG}


def test_the_papers_loader_refuses_a_four_leg_junction_in_one_line():
    with pytest.raises(InputError, match="a four-leg junction; only `tuner evaluate`"):
        load_intersection("main-and-5th")


def test_a_phase_naming_a_movement_the_approach_lacks_fails_in_one_line(tmp_path, capsys):
    path = write(tmp_path, 'protected = ["east.l", "west.l"]', 'protected = ["east.l", "west.u"]')
    assert one_line_error(capsys, path) == (
        "tuner: error: --intersection: junction.toml: phase[0].protected[1]: no lane of west "
        "allows u-turn (west.u); serve one of west.l, west.s, west.r\n"
    )


def test_counts_for_a_movement_the_site_lacks_fail_in_one_line(tmp_path, capsys):
    counts = COUNTS.read_text().replace("07:15,east,34,197,27,0", "07:15,east,34,197,27,2")
    assert counts != COUNTS.read_text()
    path = write(tmp_path, counts=counts)
    assert one_line_error(capsys, path) == (
        "tuner: error: --intersection: junction.toml: counts.file: counts.csv:9: u_turn: 2 "
        "vehicles, but no lane of east allows u_turn; give 0 or add the movement to the site\n"
    )


def test_an_unknown_vehicle_setting_fails_in_one_line(tmp_path):
    path = write(tmp_path, "[groups]", "[simulation.vehicle]\ntaux = 1.2\n\n[groups]")
    with pytest.raises(
        InputError,
        match=r"^junction.toml: simulation.vehicle.taux: unknown vType "
        r"attribute 'taux'; did you mean tau\?$",
    ):
        load_four_leg(path)


def test_without_a_simulation_table_sumo_s_defaults_apply():
    simulation = load_four_leg(EXAMPLE).simulation
    assert (simulation.step_length_s, simulation.car_following_model, simulation.vehicle) == (
        1.0,
        "Krauss",
        {},
    )


def test_min_greens_pair_with_the_nets_phases_only_by_the_plans_names():
    site = load_four_leg(EXAMPLE)
    phases = [GreenPhase(name, (k,), (), (f"lane{k}",), 1.0) for k, name in enumerate(PLAN)]
    assert min_greens_s(site, Signal("C", 4, tuple(phases))) == (5.0, 10.0, 5.0, 8.0)
    swapped = Signal("C", 4, (phases[1], phases[0], *phases[2:]))
    with pytest.raises(
        InputError,
        match="shows the green phases Main through, Main lefts, 5th "
        "lefts, 5th through, not the .*plan Main lefts, Main.* "
        "cannot be paired; delete .+ to rebuild it$",
    ):
        min_greens_s(site, swapped)


@pytest.mark.sumo
def test_every_listed_intersection_loads():
    assert "main-and-5th" in intersection_names()
    for name in intersection_names():
        load_site(name)


@pytest.mark.sumo
def test_the_junction_is_a_network_site_of_its_net_flows_and_plan():
    site = load_site("main-and-5th")
    files = build_four_leg(load_four_leg(EXAMPLE))
    assert isinstance(site, NetworkSite)
    assert (site.net_file, site.tls_ids, site.route_files) == (files.net, ("C",), (files.routes,))
    assert (site.begin_s, site.end_s, site.step_length_s) == (0.0, 3600.0, 1.0)
    assert (
        site.lights[0].timing.yellow_s,
        site.lights[0].timing.all_red_s,
        site.lights[0].timing.gap_s,
        site.lights[0].timing.max_green_upper_bound_s,
    ) == (3.5, 1.5, 3.0, 60.0)
    (signal,) = site_signals(site)
    assert [(p.name, p.min_green_s) for p in signal.phases] == [
        (name, min_s) for name, (min_s, _) in PLAN.items()
    ]
    net = sumolib.net.readNet(str(site.net_file))
    assert site.groups == {
        "main": ("east_approach", "west_approach"),
        "fifth": ("north_approach", "south_approach"),
    }
    assert all(net.hasEdge(edge) for edges in site.groups.values() for edge in edges)


@pytest.mark.sumo
def test_the_simulation_table_sets_the_step_and_the_vehicles(tmp_path):
    path = write(
        tmp_path,
        "[groups]",
        "[simulation]\nstep_length_s = 0.5\ncar_following_model = "
        '"IDM"\nvehicle = { tau = 1.2, minGap = 2.0 }\n\n[groups]',
    )
    site = load_site(path)
    assert site.step_length_s == 0.5
    (vtype,) = sumolib.xml.parse(str(site.route_files[0]), "vType")
    assert (vtype.carFollowModel, float(vtype.tau), float(vtype.minGap)) == ("IDM", 1.2, 2.0)
    flows = list(sumolib.xml.parse(str(site.route_files[0]), "flow"))
    assert flows and {f.type for f in flows} == {vtype.id}
    assert site.route_files != load_site("main-and-5th").route_files


@pytest.mark.sumo
def test_evaluate_runs_the_junctions_fixed_time_plan(tmp_path, capsys):
    result = evaluate_json(tmp_path, capsys, "--controller", "fixed")
    overall = result["overall"]
    expected = sum(csv_totals(COUNTS).values())  # 2,786 counted; Poisson arrivals
    assert abs(overall["vehicles"] - expected) < 4 * math.sqrt(expected)
    assert overall["max_outs"] == 0 and overall["delay_s"] > 0
    complete = [c for c in map(Cycle.from_dict, result["cycles"]) if c.complete]
    assert len(complete) >= 35 and {c.length_s for c in complete} == {100.0}
    for name, (_, green_s) in PLAN.items():
        assert {c.green(name).green_s for c in complete} == {green_s}


@pytest.mark.sumo
def test_evaluate_runs_typical_control_with_one_max_green_per_phase(tmp_path, capsys):
    result = evaluate_json(
        tmp_path,
        capsys,
        "--controller",
        "typical",
        "--params",
        ",".join(f"{k}={v}" for k, v in TYPICAL.items()),
    )
    cycles = [c for c in map(Cycle.from_dict, result["cycles"]) if c.complete]
    for (name, (min_s, _)), gmax_s in zip(PLAN.items(), TYPICAL.values()):
        served = [c for c in cycles if c.green(name).green_s > 0]
        assert served, name
        assert {c.green(name).max_green_s for c in served} == {gmax_s}
        assert min(c.green(name).green_s for c in served) >= min_s
    assert result["overall"]["max_outs"] > 0
    assert len({c.length_s for c in cycles}) > 1  # actuated: cycles vary
