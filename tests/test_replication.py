"""tuner.stages.replication: adaptive seeds for the robustness stage, decided on
hand-worked intervals, and a stage that adds seeds only where undecided."""

from __future__ import annotations

import pandas as pd
import pytest

from tests.stage_files import load_experiment, robustness_cli, write_experiment
from tuner import cli
from tuner.errors import InputError
from tuner.stages import replication, results
from tuner.stages.robustness import is_complete


def test_a_difference_shown_or_within_the_margin_is_decided():
    # mean 1.0, sd 0.158, n 5: half-width 2.776 x 0.158 / 2.236 = 0.196 < 1.0: shown
    assert replication.is_decided([1.0, 1.2, 0.8, 1.1, 0.9], baseline_mean_s=20.0)
    # mean 0, sd 0.447: half-width 0.555; 2 % of 20 s is 0.4 (not settled), of 30 s 0.6
    spread = [0.5, -0.5, 0.4, -0.4, 0.0]
    assert not replication.is_decided(spread, baseline_mean_s=20.0)
    assert replication.is_decided(spread, baseline_mean_s=30.0)
    assert not replication.is_decided([3.0], baseline_mean_s=20.0)  # one seed: no interval


def test_seeds_come_in_batches_of_five():
    assert replication.steps(range(12)) == [(0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11)]


def test_a_cell_stays_open_until_every_controller_is_decided():
    rows = pd.DataFrame(
        [
            {
                "profile": "p",
                "scenario": s,
                "arrivals": "random",
                "params_source": "paper",
                "controller": c,
                "seed": seed,
                "delay_s": 20.0 + bump,
            }
            for s, gap in (("1-0", 2.0), ("1-1", 0.0))  # 1-0: QL-B 2 s better on every seed
            for seed, wobble in zip(range(5), (0.5, -0.5, 0.4, -0.4, 0.0))
            for c, bump in (("typical", 0.0), ("ql", -gap + wobble))
        ]
    )
    cells = {
        ("p", "1-0", "random", "paper"),
        ("p", "1-1", "random", "paper"),
        ("p", "1-2", "random", "paper"),
    }
    open_cells = replication.undecided(rows, cells, set(range(5)), "typical")
    # 1-1: within +-0.555 of 0, wider than 2 % of 20 s; 1-2: no runs yet
    assert open_cells == {("p", "1-1", "random", "paper"), ("p", "1-2", "random", "paper")}


@pytest.mark.sumo
def test_the_stage_adds_seeds_only_where_undecided_and_resumes_to_the_same(tmp_path, capsys):
    path = write_experiment(
        tmp_path,
        horizon_s=600.0,
        robustness="\n".join(
            [
                'seeds = { first = 10000, max = 15, until = "decided" }',
                "perturbation = 0.2",
                'arrivals = ["random"]',
            ]
        ),
    )
    code, err = robustness_cli(capsys, path, "--params", "paper", "--jobs", "2")
    assert code == 0, err
    experiment = load_experiment(path)
    overall = results.load_results(experiment)
    overall = overall[overall["street"] == "overall"]
    counts = overall.groupby("scenario")["seed"].nunique()
    assert set(counts) <= {5, 10, 15} and len(counts) == 5, counts
    assert counts.max() > 5, "every cell decided on the first batch: the test needs an open one"
    cells = {("profile1", scenario, "random", "paper") for scenario in counts.index}
    seeds = experiment.robustness.seeds
    for n in (5, 10):  # what was open after each batch got the next one
        still = replication.undecided(overall, cells, set(seeds[:n]), "typical")
        assert {cell[1] for cell in still} == set(counts[counts > n].index)
        cells = still
    assert is_complete(experiment, "paper")
    assert cli.main(["robustness", str(path), "--root", str(tmp_path), "--params", "paper"]) == 0
    total = len(overall)
    assert f"{total} runs ({total} already done, 0 run now" in capsys.readouterr().out
    with pytest.raises(InputError, match="--seeds: robustness.seeds.until"):
        from tuner.stages.robustness import run_robustness

        run_robustness(experiment, "paper", seeds=3, progress=False)
