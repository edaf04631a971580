"""tuner.report.network_site, and the stages before it on a SUMO-network site: tuned on
cologne1's own demand, the robustness stage on its held-out seeds (resumed), the report
with RESCO's figures beside."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pandas as pd
import pytest

from tuner.cli import main
from tuner.experiment.file import load_experiment
from tuner.simulation.evaluation import evaluate
from tuner.simulation.network import sumo_binary
from tuner.stages import results


@pytest.mark.sumo
def test_tune_hold_out_and_report_on_cologne1(tmp_path, capsys):
    path = tmp_path / "c1.toml"
    path.write_text(
        'intersection = "cologne1"\ntraining_seeds = { count = 2 }\n'
        '[[study]]\ncontroller = "typical"\ntrials = 1\npruner = "none"\n'
        "space = { gmax1 = [30, 31], gmax2 = [8, 9], gmax3 = [30, 31], "
        "gmax4 = [8, 9] }\n"
        "[robustness]\nseeds = { first = 10000, count = 2 }\n"
        'controllers = ["typical", "fixed"]\nperturbation = 0.2\n'
    )
    root = ["--root", str(tmp_path)]
    assert main(["tune", str(path), *root]) == 0
    assert main(["robustness", str(path), *root, "--seeds", "1", "--jobs", "1"]) == 0
    assert "10 runs (0 already done, 10 run now" in capsys.readouterr().out  # 5 scenarios
    assert main(["robustness", str(path), *root, "--jobs", "2"]) == 0
    out = capsys.readouterr().out
    assert "20 runs (10 already done, 10 run now" in out  # resumed: the first seed kept
    assert "Fixed time" in out and "the baseline" in out
    heads = [line for line in out.splitlines() if line.startswith(("the site's", "north-south"))]
    assert heads == [  # a table per scenario, in the order of the design
        "the site's own demand",
        "north-south +20 %, east-west +20 %",
        "north-south +20 %, east-west -20 %",
        "north-south -20 %, east-west +20 %",
        "north-south -20 %, east-west -20 %",
    ]
    assert out.count("the baseline") == 5
    assert main(["report", str(path), *root]) == 0

    experiment = load_experiment(path, tmp_path)
    runs = results.load_results(experiment)
    assert set(runs["street"]) == {"overall"}
    assert set(runs["scenario"]) == {"own", "own-1", "own-2", "own-3", "own-4"}
    fixed_s = [
        evaluate(experiment.intersection, None, "fixed", {}, seed).overall.delay_s
        for seed in (10000, 10001)
    ]
    table = pd.read_csv(experiment.report_dir / "site_results.csv").set_index("controller")
    assert table.loc["fixed", "delay_s"] == pytest.approx(np.mean(fixed_s), abs=1e-4)
    assert table.loc["fixed", "ratio_to_program"] == 1.0
    typical = table.loc["typical"]
    own = runs[runs["scenario"] == "own"]
    delays = own[own["controller"] == "typical"].sort_values("seed")["delay_s"].to_numpy()
    assert typical["delay_s"] == pytest.approx(delays.mean(), abs=1e-4)
    assert typical["ratio_to_program"] == pytest.approx(delays.mean() / np.mean(fixed_s), abs=1e-4)
    assert table.loc["fixed", "saved_s"] == pytest.approx(np.mean(delays - fixed_s), abs=1e-4)
    assert (typical["trials"], typical["simulations"]) == (1, 2)
    assert sorted(json.loads(typical["params"])) == ["gmax1", "gmax2", "gmax3", "gmax4"]

    text = (experiment.report_dir / "report.md").read_text()
    assert "# cologne1: tuned signal control on held-out seeds" in text
    assert "4 green phases" in text and "held-out seeds 10000-10001" in text
    assert "## The reference" in text and "on SUMO 1.9" in text
    assert "| greedy | 27.80 | 0.491 |" in text  # RESCO's, as a ratio to its program
    assert (experiment.report_dir / "site_delays.png").stat().st_size > 0

    sheet = pd.read_csv(experiment.report_dir / "site_phases.csv")
    fixed = sheet[sheet["controller"] == "fixed"].set_index("phase")
    assert list(fixed.index) == ["phase 0", "phase 2", "phase 4", "phase 6"]
    assert (fixed["cycle_s"] == 90.0).all() and (fixed["served_share"] == 1.0).all()
    assert list(fixed["green_s"]) == [29.0, 6.0, 29.0, 6.0]  # the network's own program
    assert (fixed["max_out_share"] == 0.0).all()  # a pretimed green never maxes out
    typical = sheet[sheet["controller"] == "typical"]
    assert (typical["green_s"] <= 31.0).all() and (typical["green_s"] >= 5.0).all()
    assert "## Per-phase timing at the site's own demand" in text

    by_approach = pd.read_csv(experiment.report_dir / "site_approaches.csv", keep_default_na=False)
    fixed = by_approach[by_approach["controller"] == "fixed"]
    whole = fixed[fixed["movement"] == "all"].set_index("approach")
    assert len(whole) == 4 and set(whole["group"]) == {"north-south", "east-west"}
    assert whole["vehicles"].sum() == 2015 - 4  # four of RESCO's trips never reach the light
    for approach, r in whole.iterrows():
        turns = fixed[(fixed["approach"] == approach) & (fixed["movement"] != "all")]
        assert set(turns["movement"]) <= {"left", "through", "right", "u-turn"}
        assert turns["vehicles"].sum() == pytest.approx(r["vehicles"])
    run = results.load_run(experiment, experiment.demands[0], "own", "site", "fixed", 10000)
    weighted_s = sum(a.delay_s * a.vehicles for a in run.approaches.values())
    assert weighted_s / 2011 == pytest.approx(run.overall.delay_s, rel=0.02)
    assert "## Per approach and movement at the site's own demand" in text
    program = experiment.report_dir / "program-typical.add.xml"  # for sumo-gui
    assert 'type="actuated" programID="tuner-typical"' in program.read_text()
    assert "## The tuned programs for sumo-gui" in text and "`program-typical.add.xml`" in text
    site = experiment.intersection
    sumo = subprocess.run(
        [
            sumo_binary("sumo"),
            "-n",
            str(site.net_file),
            "-r",
            str(site.route_files[0]),
            "-a",
            str(program),
            "--begin",
            "25200",
            "--end",
            "25500",
            "--no-step-log",
            "--no-warnings",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert sumo.returncode == 0, sumo.stderr  # SUMO runs it as written

    perturbed = pd.read_csv(experiment.report_dir / "site_perturbed.csv")
    assert len(perturbed) == 4 * 2  # scenarios x controllers
    cell = perturbed[(perturbed["scenario"] == "own-2") & (perturbed["controller"] == "fixed")]
    own2 = runs[runs["scenario"] == "own-2"].pivot(
        index="seed", columns="controller", values="delay_s"
    )
    assert cell["mean"].iloc[0] == pytest.approx(own2["fixed"].mean(), abs=1e-4)
    assert cell["diff_mean"].iloc[0] == pytest.approx(
        (own2["typical"] - own2["fixed"]).mean(), abs=1e-4
    )
    assert "## Under +-20 % demand per street group" in text
    # the demand left unfinished at the end: every run counts its arrivals
    mine = runs[(runs["scenario"] == "own-2") & (runs["controller"] == "fixed")]
    left_pct = 100 * (1 - mine["served"] / mine["vehicles"])
    assert (mine["served"] < mine["vehicles"]).all()  # some are still driving at the end
    assert cell["unfinished_pct"].iloc[0] == pytest.approx(left_pct.mean(), abs=1e-3)
    assert cell["worst_unfinished_pct"].iloc[0] == pytest.approx(left_pct.max(), abs=1e-3)
    assert "Vehicles unfinished at the end (% of the demand" in text
    base = own[own["controller"] == "fixed"]
    assert table.loc["fixed", "unfinished_pct"] == pytest.approx(
        100 * (1 - base["served"] / base["vehicles"]).mean(), abs=1e-3
    )
    assert "| controller | north-south +20 %, east-west +20 % | north-south +20 %, " in text


def test_the_programs_file_holds_every_lights_tuned_program_and_skips_the_others(tmp_path):
    import xml.etree.ElementTree as ET

    from tuner.report.network_site.programs import write_programs

    experiment = load_experiment("studies/cologne8.toml")
    df = pd.DataFrame(
        {
            "controller": ["typical", "fixed", "max-pressure", "sumo-actuated"],
            "params": [
                json.dumps(p)
                for p in (
                    {"gmax_scale": 1.5},
                    {},
                    {"interval_s": 10, "margin_veh": 0},
                    {
                        "gmax_scale": 1.0,
                        "max_gap_s": 3,
                        "detector_gap_s": 2,
                        "passing_time_s": 2,
                    },
                )
            ],
        }
    )
    written = write_programs(experiment, df, tmp_path)
    assert written == ["program-typical.add.xml", "program-sumo-actuated.add.xml"]
    logic = ET.parse(tmp_path / written[0]).getroot().findall("tlLogic")
    lights = experiment.intersection.lights
    assert [t.get("id") for t in logic] == [light.tls_id for light in lights]
    # the first light's program greens (33, 6, 33, 6) x 1.5, in whole seconds, as maxDur
    assert lights[0].program_green_s == (33.0, 6.0, 33.0, 6.0)
    max_durs = [float(p.get("maxDur")) for p in logic[0].findall("phase") if p.get("maxDur")]
    assert max_durs == [50.0, 9.0, 50.0, 9.0]
