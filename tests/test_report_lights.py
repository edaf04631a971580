"""The network-site report's per-light section on fake runs: each controller's delay at
each light and its saving against the network's own program, paired by seed, and the
network picture on cologne8's geometry. No simulation runs."""

from __future__ import annotations

import math

import matplotlib.image
import numpy as np
import pandas as pd
import pytest

from tuner.controllers import registry
from tuner.report.network_site import build
from tuner.report.network_site.lights import (
    best_tuned,
    edge_lines,
    light_positions,
    light_table,
)
from tuner.report.network_site.sections import lights_markdown
from tuner.report.plots import network
from tuner.simulation import measures
from tuner.simulation.estimators import TRUE_QUEUES
from tuner.simulation.outcome import ROUTE_FILES, Evaluation
from tuner.simulation.sites import load_site

PROGRAM = registry.NETWORK_PROGRAM


def _run(controller: str, seed: int, delays: dict[str, float | None]) -> Evaluation:
    """A run whose lights have the given delays (None: no vehicle left the light's edges),
    the rest made up from them."""
    lights = {
        light: measures.LightMeasures(
            delay_s,
            0 if delay_s is None else 100 + seed,
            seed,
            2.0 * seed,
            40 + seed,
            None if delay_s is None else 60.0 + seed,
        )
        for light, delay_s in delays.items()
    }
    return Evaluation(
        controller=controller,
        params={},
        seed=seed,
        arrivals=ROUTE_FILES,
        major_scale=1.0,
        minor_scale=1.0,
        queue_source=TRUE_QUEUES,
        overall=measures.StreetMeasures(30.0, 1.0, 3.0, 30.0, 500, None, 0),
        streets={},
        cycles=[],
        time_series=[],
        lights=lights,
    )


DETAILS = {
    PROGRAM: [_run(PROGRAM, 10, {"a": 40.0, "b": 20.0}), _run(PROGRAM, 11, {"a": 50.0, "b": 24.0})],
    "typical": [
        _run("typical", 10, {"a": 30.0, "b": 25.0}),
        _run("typical", 11, {"a": 36.0, "b": None}),
    ],
}


def test_the_light_table_pairs_each_controller_with_the_program_by_seed():
    table = light_table(DETAILS).set_index(["controller", "light"])
    assert list(table.index) == [(PROGRAM, "a"), (PROGRAM, "b"), ("typical", "a"), ("typical", "b")]
    a = table.loc[("typical", "a")]
    assert a["delay_s"] == 33.0 and a["saved_s"] == ((40 - 30) + (50 - 36)) / 2
    assert a["vehicles"] == (110 + 111) / 2 and a["max_outs"] == 10.5
    assert a["queue_m"] == 21.0 and a["cycles"] == 50.5 and a["cycle_s"] == 70.5
    b = table.loc[("typical", "b")]  # seed 11 measured nothing at b: left out
    assert b["delay_s"] == 25.0 and b["saved_s"] == 20.0 - 25.0 and b["cycle_s"] == 70.0
    assert b["vehicles"] == (110 + 0) / 2
    assert (table.loc[PROGRAM, "saved_s"] == 0.0).all()
    assert light_table({"typical": DETAILS["typical"]})["saved_s"].isna().all()  # no program
    old = {PROGRAM: [_run(PROGRAM, 10, {})]}  # runs saved before tuner measured lights
    assert light_table(old).empty


def test_the_light_table_reads_a_column_per_controller_with_its_saving():
    table = light_table(DETAILS)
    lines = lights_markdown(table, "typical", None, PROGRAM)
    text = "\n".join(lines)
    assert "## Per light at the site's own demand" in text
    assert f"| light | vehicles | {registry.label(PROGRAM)} | {registry.label('typical')} |" in text
    assert "| `a` | 110.5 | 45.00 | 33.00 (+12.00) |" in text
    assert "| `b` | 110.5 | 22.00 | 25.00 (-5.00) |" in text
    assert "site_lights.png" not in text  # no picture given
    assert lights_markdown(pd.DataFrame(), None, None, PROGRAM) == []


def test_the_best_tuned_controller_is_the_least_delay_among_those_with_a_study():
    rows = pd.DataFrame(
        {
            "controller": ["max-pressure", "typical", "ql", PROGRAM],
            "delay_s": [20.0, 25.0, 26.0, 40.0],
            "trials": [None, 30, 30, None],
        }
    )
    assert best_tuned(rows) == "typical"
    assert best_tuned(rows[rows["trials"].isna()]) is None


def _non_blank(path) -> None:
    pixels = matplotlib.image.imread(path)
    assert pixels.shape[0] > 200 and pixels.shape[1] > 200
    assert len(np.unique(pixels.reshape(-1, pixels.shape[-1]), axis=0)) > 20


def test_the_network_picture_is_written_and_not_blank(tmp_path):
    lines = [[(0.0, 0.0), (100.0, 0.0)], [(100.0, 0.0), (100.0, 80.0), (200.0, 80.0)]]
    lights = pd.DataFrame(
        {"light": ["west", "east", "quiet"], "x": [0.0, 100.0, 200.0], "y": [0.0, 0.0, 80.0]}
    ).assign(saved_s=[6.5, -2.0, math.nan])
    path = network.network_map(lines, lights, "saved (s/veh)", tmp_path / "map.png")
    _non_blank(path)


@pytest.fixture(scope="module")
def cologne8():
    return load_site("cologne8")


def test_the_lights_sit_on_the_nets_geometry(cologne8):
    lines = edge_lines(cologne8.net_file)
    at = light_positions(cologne8.net_file, cologne8.tls_ids)
    xs = [x for line in lines for x, _ in line]
    ys = [y for line in lines for _, y in line]
    assert len(lines) > 100 and set(at) == set(cologne8.tls_ids)
    for x, y in at.values():
        assert min(xs) <= x <= max(xs) and min(ys) <= y <= max(ys)


def test_the_section_on_a_site_of_several_lights_writes_its_table_and_picture(cologne8, tmp_path):
    lights = list(cologne8.tls_ids)
    details = {
        PROGRAM: [
            _run(PROGRAM, s, {light: 30.0 + k for k, light in enumerate(lights)}) for s in (1, 2)
        ],
        "typical": [
            _run("typical", s, {light: 25.0 + 2 * k for k, light in enumerate(lights)})
            for s in (1, 2)
        ],
    }
    site_results = pd.DataFrame(
        {"controller": ["typical", PROGRAM], "delay_s": [28.0, 33.0], "trials": [20, None]}
    )
    lines = build._lights(cologne8, "cologne8", site_results, details, tmp_path)
    text = "\n".join(lines)
    table = pd.read_csv(tmp_path / "site_lights.csv", dtype={"light": str})
    assert len(table) == 2 * len(lights)
    typical = table[table["controller"] == "typical"].set_index("light")
    assert typical.loc[lights[0], "saved_s"] == 5.0 and typical.loc[lights[-1], "saved_s"] == -2.0
    assert "![site_lights.png](site_lights.png)" in text
    assert f"coloured by the delay {registry.label('typical')}, the best tuned" in text
    _non_blank(tmp_path / "site_lights.png")


def test_the_table_names_shared_parameters_and_counts_those_per_light():
    from tuner.report.network_site.sections import params_cell

    assert params_cell('{"gmax_scale": 1.25, "interval_s": 4}') == "gmax_scale 1.25, interval_s 4"
    assert params_cell("{}") == "none"
    per_light = '{"A.gmax1": 20, "A.gmax2": 9, "B.gmax1": 31, "cluster_1.2.gmax1": 12}'
    assert params_cell(per_light) == "4 values, per light at 3 lights (site_results.csv)"
