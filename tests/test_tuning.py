"""tuner.stages.tuning: controller studies that prune, enqueue the paper's optimum once,
resume, refuse a changed study, and the helpers that read a tuned study.

Studies here run on a 10-minute horizon (about 0.1 s a simulation) with 6-8
training seeds; the engine's own tests (workers, kills, Ctrl-C) are in
test_search.py.
"""

from __future__ import annotations

import optuna
import pytest

from tests.checks import assert_one_line_error
from tuner.cli import main
from tuner.errors import InputError
from tuner.experiment.file import load_experiment
from tuner.search.trials import simulations_used
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand
from tuner.site.intersection import INTERSECTIONS_DIR
from tuner.stages import tuning

# A 2 x 2 grid around the paper's profile 1 optimum (75, 15): (10, 5) is worse
# than (75, 15) on every early seed, so the Wilcoxon test prunes it after 4.
GRID_SPACE = "{ gmax1 = [10, 75, 65], gmax2 = [5, 15, 10] }"


@pytest.fixture(autouse=True)
def in_tmp_path(tmp_path, monkeypatch):
    """Each test runs in its tmp_path, the root of its experiments' outputs."""
    monkeypatch.chdir(tmp_path)


def trials_of(path, name: str = "profile1-typical") -> list[optuna.trial.FrozenTrial]:
    return tuning.load_study(load_experiment(path), name).get_trials()


def all_complete(trials, target: int) -> bool:
    numbers = [t.number for t in trials]
    states = {t.state for t in trials}
    return numbers == list(range(target)) and states == {optuna.trial.TrialState.COMPLETE}


# ---------------------------------------------------------------- bad input


def check_error(capsys, argv, *needles: str) -> str:
    code = main(argv)
    err = capsys.readouterr().err
    assert_one_line_error(code, err, *needles)
    return err


def test_bad_arguments_are_one_line_exit_2(tmp_path, capsys, write_experiment):
    path = write_experiment()
    check_error(
        capsys,
        ["tune", str(path), "--storage", "sqlite:////nonexistent/dir/x.db"],
        "--storage",
        "/nonexistent/dir",
    )
    check_error(capsys, ["tune", str(path), "--storage", "nosuchdb://x"], "--storage")
    check_error(capsys, ["tune", str(path), "--only", "profile7-ql"], "--only", "profile7-ql")
    check_error(capsys, ["tune", str(path), "--jobs", "0"], "--jobs")
    check_error(capsys, ["tune", str(path), "--trials", "0"], "--trials")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["exp.toml"]  # nothing written


def test_missing_study_helpers_raise_input_error(write_experiment):
    experiment = load_experiment(write_experiment())
    study = experiment.studies[0]
    with pytest.raises(InputError, match="run `tuner tune"):
        tuning.load_study(experiment, study)
    assert not tuning.is_complete(experiment, study)
    assert not experiment.storage_path.exists()
    experiment.storage_path.parent.mkdir()
    optuna.create_study(study_name=study.name, storage=experiment.storage_url)  # empty
    with pytest.raises(InputError, match="no complete trial"):
        tuning.best_params(experiment, study)


# ---------------------------------------------------------------- tuning


@pytest.mark.sumo
def test_grid_study_prunes_and_enqueues_the_paper_trial(tmp_path, capsys, write_experiment):
    path = write_experiment(
        typical_space=GRID_SPACE,
        seeds=8,
        studies='[[study]]\nprofile = "profile1"\ncontroller = "typical"\nsampler = "grid"\n',
        defaults="batch_size = 1",  # each trial pruned against the ones before it
    )
    assert main(["tune", str(path)]) == 0
    out = capsys.readouterr().out
    assert "profile1-typical: 4/4 trials" in out  # 6 asked for, capped at the 2 x 2 grid
    experiment = load_experiment(path)
    study = experiment.studies[0]
    optuna_study = tuning.load_study(experiment, study)
    trials = optuna_study.get_trials()
    assert all_complete(trials, 4)
    assert (tmp_path / "studies" / "exp.db").is_file()  # ROOT/studies/<name>.db
    assert sorted((t.params["gmax1"], t.params["gmax2"]) for t in trials) == [
        (10, 5),
        (10, 15),
        (75, 5),
        (75, 15),
    ]

    paper = [t for t in trials if t.user_attrs.get("paper")]
    assert len(paper) == 1 and paper[0].number == 0
    assert paper[0].params == {"gmax1": 75, "gmax2": 15}

    pruned = [t for t in trials if t.user_attrs["pruned"]]
    assert pruned, "the grid's bad corner (10, 5) should be pruned"
    for t in pruned:
        assert t.user_attrs["simulations"] < len(study.training_seeds)
        assert t.value == pytest.approx(sum(t.user_attrs["delay_s"]) / len(t.user_attrs["delay_s"]))
        assert t.value > paper[0].value
    worst = next(t for t in trials if t.params == {"gmax1": 10, "gmax2": 5})
    assert worst.user_attrs["pruned"]

    for t in trials:
        n = t.user_attrs["simulations"]
        assert len(t.user_attrs["delay_s"]) == len(t.user_attrs["stops"]) == n
        assert len(t.user_attrs["queue_m"]) == n and t.user_attrs["wall_s"] > 0
        assert t.user_attrs["seeds"] == list(study.training_seeds[:n])
        assert sorted(t.intermediate_values) == list(range(n))
    assert simulations_used(optuna_study) == sum(t.user_attrs["simulations"] for t in trials)
    assert simulations_used(optuna_study) < 4 * len(study.training_seeds)

    best = tuning.best_params(experiment, study)
    full = [t for t in trials if not t.user_attrs["pruned"]]
    assert best == min(full, key=lambda t: t.value).params
    assert tuning.is_complete(experiment, study)

    # The stored delay is what a fresh evaluation in this process gives (common seeds).
    demand = Demand(study.profile, "random", 1.0, 1.0, experiment.horizon_s)
    again = evaluate(experiment.intersection, demand, "typical", paper[0].params, 3)
    assert again.overall.delay_s == pytest.approx(paper[0].user_attrs["delay_s"][3])

    # Resuming a finished study adds nothing, and never a second paper trial.
    assert main(["tune", str(path)]) == 0
    assert len(tuning.load_study(experiment, study).get_trials()) == 4


@pytest.mark.sumo
def test_a_trial_at_parameters_already_simulated_recalls_their_seeds(write_experiment):
    # 6 TPE trials on 4 points, a batch each: the sampler comes back to some
    path = write_experiment(
        typical_space="{ gmax1 = [70, 75, 5], gmax2 = [10, 15, 5] }", defaults="batch_size = 1"
    )
    assert main(["tune", str(path)]) == 0
    experiment = load_experiment(path)
    study = experiment.studies[0]
    trials = tuning.load_study(experiment, study).get_trials()
    assert all_complete(trials, 6)
    first = {}  # the first trial at each point, which simulated its seeds
    for t in trials:
        point = tuple(t.params.values())
        seeds = t.user_attrs["seeds"]
        if point not in first:
            first[point] = t
            assert t.user_attrs["simulations"] == len(seeds) and "recalled" not in t.user_attrs
            continue
        ran = first[point].user_attrs
        shared = len(set(seeds) & set(ran["seeds"]))
        assert shared and t.user_attrs["recalled"] == shared
        assert t.user_attrs["simulations"] == len(seeds) - shared
        for name in ("delay_s", "stops", "queue_m"):
            assert t.user_attrs[name][:shared] == ran[name][:shared]
    assert len(first) <= 4 and sum(bool(t.user_attrs.get("recalled")) for t in trials) >= 2
    # what is recalled is what simulating gives (common seeds)
    t = next(t for t in trials if t.user_attrs.get("recalled"))
    demand = Demand(study.profile, "random", 1.0, 1.0, experiment.horizon_s)
    again = evaluate(experiment.intersection, demand, "typical", t.params, t.user_attrs["seeds"][0])
    assert again.overall.delay_s == t.user_attrs["delay_s"][0]


@pytest.mark.sumo
def test_resume_tops_up_and_a_changed_study_is_refused(capsys, write_experiment):
    path = write_experiment(trials=3)
    assert main(["tune", str(path)]) == 0
    first = trials_of(path)
    assert len(first) == 3 and first[0].user_attrs["paper"]
    assert main(["tune", str(path), "--trials", "5"]) == 0
    second = trials_of(path)
    assert all_complete(second, 5)
    assert [(t.params, t.value) for t in second[:3]] == [(t.params, t.value) for t in first]
    assert sum(bool(t.user_attrs.get("paper")) for t in second) == 1
    assert len({tuple(t.params.values()) for t in second}) == 5
    capsys.readouterr()

    path.write_text(path.read_text().replace("count = 6", "count = 7"))
    check_error(capsys, ["tune", str(path)], "different settings", "training_seeds")


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("exit_m = 200.0", "exit_m = 250.0"),
        ("{ sigma = 0.3 }", "{ sigma = 0.2 }"),
        ("[timing]", '[evaluation]\narea = "route"\n\n[timing]'),
    ],
)
def test_a_study_resumed_on_another_site_is_refused(tmp_path, capsys, write_experiment, old, new):
    site = tmp_path / "site.toml"
    site.write_text((INTERSECTIONS_DIR / "hcm.toml").read_text())
    path = write_experiment(trials=2)
    path.write_text(path.read_text().replace(str(INTERSECTIONS_DIR / "hcm.toml"), str(site)))
    assert main(["tune", str(path)]) == 0
    capsys.readouterr()
    assert old in site.read_text()
    site.write_text(site.read_text().replace(old, new))
    check_error(capsys, ["tune", str(path)], "different settings", "intersection")


# ---------------------------------------------------------------- a SUMO-network site


@pytest.mark.sumo
def test_a_network_site_study_ties_phases_resumes_and_knows_its_files(tmp_path, capsys):
    import shutil

    from tuner.simulation.sites import load_site

    networks = INTERSECTIONS_DIR.parent / "networks"
    shutil.copytree(networks / "cologne1", tmp_path / "networks" / "cologne1")
    site_file = tmp_path / "intersections" / "cologne1.toml"
    site_file.parent.mkdir()
    site_file.write_text((INTERSECTIONS_DIR / "cologne1.toml").read_text())
    path = tmp_path / "c1.toml"
    path.write_text(
        f'intersection = "{site_file}"\ntraining_seeds = {{ count = 2 }}\n'
        '[[study]]\ncontroller = "typical"\ntrials = 2\npruner = "none"\n'
        'tie = { gmax3 = "gmax1", gmax4 = "gmax2" }\n'  # the opposite phases
        "[robustness]\nseeds = { first = 10000, count = 2 }\n"
    )
    assert main(["tune", str(path), "--jobs", "1"]) == 0
    first = trials_of(path, "cologne1-typical")
    assert all_complete(first, 2)
    site = load_site(site_file)
    for trial in first:
        assert sorted(trial.params) == ["gmax1", "gmax2"]  # searched; gmax3, gmax4 tied
        assert all(5 <= value <= 120 for value in trial.params.values())
        params = trial.params | {"gmax3": trial.params["gmax1"], "gmax4": trial.params["gmax2"]}
        delays_s = [
            evaluate(site, None, "typical", params, seed).overall.delay_s for seed in (0, 1)
        ]
        assert trial.value == pytest.approx(sum(delays_s) / 2, abs=1e-12)  # its own demand
    assert main(["tune", str(path), "--jobs", "1", "--trials", "3"]) == 0
    second = trials_of(path, "cologne1-typical")
    assert all_complete(second, 3)
    assert [(t.params, t.value) for t in second[:2]] == [(t.params, t.value) for t in first]
    best = tuning.best_params(load_experiment(path), "cologne1-typical")
    assert best["gmax3"] == best["gmax1"] and best["gmax4"] == best["gmax2"]
    capsys.readouterr()

    routes = tmp_path / "networks" / "cologne1" / "cologne1.rou.xml"
    text = routes.read_text()
    routes.write_text(
        text.replace(
            text[text.index("\t<trip ") : text.index("\n", text.index("\t<trip ")) + 1], "", 1
        )
    )  # one trip fewer: another demand
    check_error(capsys, ["tune", str(path)], "different settings", "intersection")
