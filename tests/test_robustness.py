"""The robustness stage: scenario numbering, resume, pairing, and refused input.

SUMO tests use a 10-minute horizon and 2 seeds, so a whole stage is a few seconds.
"""

import dataclasses
import json
import os
import signal
import sqlite3
import subprocess
import types
from pathlib import Path

import pandas as pd
import pytest

from tests.checks import assert_one_line_error, fingerprint
from tests.processes import killed_at_exit, run_tuner, start_tuner, wait_while_running
from tests.stage_files import (
    assert_exactly_once,
    keys_in_db,
    load_experiment,
    robustness_cli,
    saved_runs,
    write_experiment,
)
from tuner import cli
from tuner.errors import InputError
from tuner.simulation import probes
from tuner.simulation.estimators import QueueSource
from tuner.stages import results, robustness_plan, tuning
from tuner.stages.results import load_results, load_run
from tuner.stages.robustness import is_complete, run_robustness
from tuner.stages.robustness_plan import plan
from tuner.vocabulary import scenarios

BEST = {"typical": {"gmax1": 60, "gmax2": 20}, "ql": {"beta": 2.0, "lb1": 50, "lb2": 12}}


@pytest.fixture
def fake_tuning(monkeypatch):
    """The tuning stage's best trials, fixed (BEST); `.calls` lists the studies asked."""
    calls = []

    def best_params(experiment, study, storage=None):
        calls.append(study.name)
        return dict(BEST[study.controller])

    monkeypatch.setattr(tuning, "best_params", best_params)
    return types.SimpleNamespace(calls=calls)


# --------------------------------------------------------------------------- no SUMO


def test_plan_counts_and_pairs(tmp_path, fake_tuning):
    path = write_experiment(
        tmp_path, profiles=("profile2", "profile3"), seeds=3, arrivals=("random", "platoon")
    )
    experiment = load_experiment(path)
    paper_runs = plan(experiment, "paper")
    # 2 profiles x 5 demand levels x 2 arrival types x 3 seeds x 2 controllers.
    assert len(paper_runs) == 2 * 5 * 2 * 3 * 2
    assert {r.scenario for r in paper_runs} == {f"{p}-{k}" for p in (2, 3) for k in range(5)}
    assert {r.params_source for r in paper_runs} == {"paper"}
    # Profile 2's paper Table 4 optimum is frozen for its runs.
    p2 = next(s for s in experiment.studies if s.name == "profile2-ql")
    assert all(
        r.params == p2.paper_params
        for r in paper_runs
        if r.profile == "profile2" and r.controller == "ql"
    )
    by_scenario = {(r.scenario, r.major_scale, r.minor_scale) for r in paper_runs}
    assert ("3-2", 1.2, 0.8) in by_scenario and ("3-3", 0.8, 1.2) in by_scenario
    # Both controllers on the same seeds in every scenario and arrival type.
    seeds = {}
    for r in paper_runs:
        seeds.setdefault((r.scenario, r.arrivals, r.controller), set()).add(r.seed)
    assert set(map(frozenset, seeds.values())) == {frozenset({10_000, 10_001, 10_002})}

    best_runs = plan(experiment, "best", seeds=2)
    # Tuned: every scenario; plus the paper's parameters at base demand on the same seeds.
    assert len(best_runs) == 2 * 5 * 2 * 2 * 2 + 2 * 1 * 2 * 2 * 2
    paper = [r for r in best_runs if r.params_source == "paper"]
    assert {r.scenario for r in paper} == {"2-0", "3-0"}
    assert {r.seed for r in paper} == {10_000, 10_001}
    assert all(r.params == BEST[r.controller] for r in best_runs if r.params_source == "best")


# --------------------------------------------------------------------------- SUMO


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """One finished stage (--params paper), both arrival types, 2 seeds."""
    root = tmp_path_factory.mktemp("finished")
    experiment = load_experiment(write_experiment(root, arrivals=("random", "platoon")))
    summary = run_robustness(experiment, "paper", jobs=2, progress=False)
    assert summary.ran == summary.planned == 5 * 2 * 2 * 2
    return experiment


# The tests of `finished` on one worker (`pytest -n`, --dist loadgroup): it runs once.
on_the_finished_worker = pytest.mark.xdist_group("finished")


@pytest.mark.sumo
@on_the_finished_worker
def test_one_worker_gives_the_results_of_two(finished, tmp_path):
    """Seed-determined: the stage on one worker stores what two stored, run for run."""
    experiment = load_experiment(write_experiment(tmp_path, arrivals=("random", "platoon")))
    run_robustness(experiment, "paper", jobs=1, progress=False)
    keys = ["profile", "scenario", "arrivals", "controller", "seed", "street"]

    def sorted_results(e):
        return load_results(e).sort_values(keys).reset_index(drop=True)

    pd.testing.assert_frame_equal(sorted_results(experiment), sorted_results(finished))


@pytest.mark.sumo
@on_the_finished_worker
def test_pairing_same_demanded_arrivals(finished):
    df = load_results(finished)
    assert list(df.columns) == list(results.COLUMNS)
    keys = ["scenario", "arrivals", "seed", "street"]
    wide = df.pivot_table(index=keys, columns="controller", values=["vehicles", "delay_s"])
    vehicles_typ, vehicles_ql = wide[("vehicles", "typical")], wide[("vehicles", "ql")]
    # Same seed: the same vehicles demanded under both controllers. The whole population
    # is counted (unfinished and undeparted too), so with random arrivals the counts are
    # equal; with platoon arrivals the major street counts the vehicles that reached the
    # subject approach, so a vehicle entering just before the horizon may be in one run
    # and not the other: the minor street matches exactly, the major within 2 vehicles.
    random_or_minor = (wide.index.get_level_values("arrivals") == "random") | (
        wide.index.get_level_values("street") == "minor"
    )
    assert (vehicles_typ == vehicles_ql)[random_or_minor].all()
    assert ((vehicles_typ - vehicles_ql).abs() <= 2).all()
    # The controllers do differ, and another seed gives another stream.
    assert (wide[("delay_s", "typical")] != wide[("delay_s", "ql")]).any()
    by_seed = df[df.controller == "typical"].pivot_table(
        index=["scenario", "arrivals", "street"], columns="seed", values="vehicles"
    )
    assert (by_seed[10_000] != by_seed[10_001]).any()
    # Finer: the desired (demanded) arrival times, binned by 5 minutes per street in the
    # run details' time series, match bin by bin (platoon major: all but the last bin).
    for scenario, _, _ in scenarios(1):
        for arrivals in ("random", "platoon"):
            for seed in (10_000, 10_001):
                series = {
                    c: [
                        (row.street, row.begin_s, row.vehicles)
                        for row in load_run(
                            finished, "profile1", scenario, arrivals, c, seed
                        ).time_series
                    ]
                    for c in ("typical", "ql")
                }
                assert len(series["typical"]) == 4  # 2 streets x 2 bins of 300 s
                for typ, ql in zip(series["typical"], series["ql"], strict=True):
                    if arrivals == "platoon" and typ[:2] == ("major", 300.0):
                        assert typ[:2] == ql[:2] and abs(typ[2] - ql[2]) <= 2
                    else:
                        assert typ == ql
    details = load_run(finished, "profile1", "1-3", "platoon", "ql", 10_001)
    assert (details.seed, details.major_scale, details.minor_scale) == (10_001, 0.8, 1.2)
    assert details.params == {"beta": 2.5, "lb1": 55, "lb2": 10}
    assert details.cycles


@pytest.mark.sumo
def test_resume_after_kill(tmp_path):
    """SIGKILL of a running stage (no chance to clean up) loses only unfinished runs."""
    path = write_experiment(tmp_path)
    experiment = load_experiment(path)
    db = results.results_path(experiment)
    argv = ["robustness", path, "--params", "paper", "--jobs", "1", "--root", tmp_path]
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    with killed_at_exit(start_tuner(*argv, **quiet)) as process:
        wait_while_running(process, lambda: saved_runs(db) >= 4, "four saved runs")
        os.killpg(process.pid, signal.SIGKILL)
    conn = sqlite3.connect(db)
    assert conn.execute("PRAGMA integrity_check").fetchone() == ("ok",)
    conn.close()
    saved = saved_runs(db)
    assert 4 <= saved < 20
    summary = run_robustness(experiment, "paper", jobs=1, progress=False)
    assert summary.already_done == saved and summary.ran == 20 - saved
    assert_exactly_once(experiment)


@pytest.mark.sumo
def test_best_params_and_paper_baseline(tmp_path, fake_tuning):
    experiment = load_experiment(write_experiment(tmp_path, seeds=1, horizon_s=300.0))
    summary = run_robustness(experiment, "best", jobs=2, progress=False)
    # 5 scenarios x 2 controllers tuned, and the paper's at base demand: 2 more.
    assert summary.ran == 12
    assert sorted(fake_tuning.calls) == ["profile1-ql", "profile1-typical"]
    df = load_results(experiment)
    paper = df[df.params_source == "paper"]
    assert set(paper.scenario) == {"1-0"} and set(paper.seed) == {10_000}
    assert json.loads(paper[paper.controller == "typical"].params.iloc[0]) == {
        "gmax1": 75,
        "gmax2": 15,
    }
    assert load_run(experiment, "profile1", "1-0", "random", "ql", 10_000).params == BEST["ql"]
    paper_ql = load_run(experiment, "profile1", "1-0", "random", "ql", 10_000, "paper")
    assert paper_ql.params == {"beta": 2.5, "lb1": 55, "lb2": 10}
    assert is_complete(experiment, "best")
    assert_exactly_once(experiment, "best")


@pytest.mark.sumo
def test_tuned_equal_to_paper_is_simulated_once(tmp_path, monkeypatch):
    """When a study's best trial is the paper's optimum, the base-demand paper run is
    the same simulation: saved as a copy, also when resuming after an interrupt."""
    same = {"typical": {"gmax1": 75, "gmax2": 15}, "ql": BEST["ql"]}  # typical = Table 4
    monkeypatch.setattr(tuning, "best_params", lambda e, s, storage=None: dict(same[s.controller]))
    experiment = load_experiment(write_experiment(tmp_path, seeds=1, horizon_s=300.0))
    saved = []

    def stop_after_tuned_typical_base(run, details):
        saved.append(run.key)
        if (run.scenario, run.controller, run.params_source) == ("1-0", "typical", "best"):
            raise KeyboardInterrupt  # its twin ("paper") is not saved yet

    with pytest.raises(KeyboardInterrupt):
        run_robustness(
            experiment, "best", jobs=1, callback=stop_after_tuned_typical_base, progress=False
        )
    summary = run_robustness(experiment, "best", jobs=2, progress=False)
    # 12 runs; the paper typical run at base copies the saved tuned one: no simulation.
    assert summary.ran == 12 - len(saved) and summary.simulated == summary.ran - 1
    assert_exactly_once(experiment, "best")
    df = load_results(experiment)
    base = df[(df.scenario == "1-0") & (df.controller == "typical")].set_index(
        ["params_source", "street"]
    )[list(results.MEASURES)]
    assert base.loc["best"].equals(base.loc["paper"])
    conn = sqlite3.connect(results.results_path(experiment))
    walls = dict(
        conn.execute(
            "SELECT params_source, wall_s FROM run_details WHERE "
            "scenario = '1-0' AND controller = 'typical'"
        )
    )
    conn.close()
    assert walls["best"] > 0 and walls["paper"] == 0


# --------------------------------------------------------------------------- refused input


@pytest.mark.sumo
def test_paper_and_tuned_runs_side_by_side(tmp_path, monkeypatch):
    """`tuner robustness X --params paper`, then `--params best` (what `tuner run`
    does): one database holds both; the paper's runs at base demand are not run
    again, and either mode rerun has nothing to do. Other tuned parameters for a
    source already stored are refused, the file untouched."""
    path = write_experiment(tmp_path, seeds=1, horizon_s=300.0)
    experiment = load_experiment(path)
    assert run_robustness(experiment, "paper", jobs=2, progress=False).ran == 10
    tuned = {"typical": dict(BEST["typical"]), "ql": dict(BEST["ql"])}
    monkeypatch.setattr(tuning, "best_params", lambda e, s, storage=None: dict(tuned[s.controller]))
    summary = run_robustness(experiment, "best", jobs=2, progress=False)
    assert (summary.planned, summary.ran) == (12, 10)  # the 2 paper base runs are stored
    expected = {r.key for mode in ("paper", "best") for r in plan(experiment, mode)}
    assert set(keys_in_db(results.results_path(experiment))[1]) == expected
    df = load_results(experiment)
    assert set(df.params_source) == {"best", "paper"}
    assert set(df[df.params_source == "paper"].scenario) == {f"1-{k}" for k in range(5)}
    assert is_complete(experiment, "best") and is_complete(experiment, "paper")
    assert run_robustness(experiment, "paper", jobs=1, progress=False).ran == 0
    db = results.results_path(experiment)
    before = fingerprint(db)
    tuned["ql"]["lb1"] = 70  # tuning went on: another best trial
    assert not is_complete(experiment, "best")
    with pytest.raises(InputError, match="profile1 runs with other best parameters .*'lb1': 50"):
        run_robustness(experiment, "best", jobs=1, progress=False)
    assert fingerprint(db) == before


def test_study_missing_or_without_trials(tmp_path, capsys, monkeypatch):
    """--params best when tuning cannot give a study's best trial: exit 2, one line,
    results untouched (the stage checks every input before it opens the results)."""
    path = write_experiment(tmp_path)
    db = results.results_path(load_experiment(path))
    db.parent.mkdir(parents=True)
    db.write_bytes(b"")  # an existing (empty) results file must stay as it is
    before = fingerprint(db)

    def no_study(experiment, study, storage=None):
        raise InputError(
            f"study {study.name}: not found in {experiment.storage_url}; "
            f"run `tuner tune {experiment.path.name}` first"
        )

    monkeypatch.setattr(tuning, "best_params", no_study)
    assert_one_line_error(*robustness_cli(capsys, path), "study profile1-typical: not found")
    assert fingerprint(db) == before


@pytest.mark.sumo
def test_study_missing_real_tuning(tmp_path, capsys):
    """The same through the real tuning stage: no study database, then a study with
    no complete trial; the results of an earlier --params paper stage stay as they are."""
    import optuna

    path = write_experiment(tmp_path, seeds=1, horizon_s=300.0)
    experiment = load_experiment(path)
    run_robustness(experiment, "paper", jobs=2, progress=False)
    db = results.results_path(experiment)
    before = fingerprint(db)

    assert_one_line_error(*robustness_cli(capsys, path, "--params", "best"), "tuner tune")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    optuna.create_study(study_name="profile1-typical", storage=experiment.storage_url)
    assert_one_line_error(*robustness_cli(capsys, path, "--params", "best"), "no complete trial")
    assert fingerprint(db) == before


# --------------------------------------------------------------------------- penetration sweep

SWEEP = 'penetration_rates = [1.0, 0.3]\nsweep_scenarios = ["1-1", "3-1"]'


def test_sweep_plan_pairs_with_the_main_stage(tmp_path, fake_tuning):
    path = write_experiment(tmp_path, seeds=3, arrivals=("random", "platoon"), sweep=SWEEP)
    experiment = load_experiment(path)
    assert experiment.robustness.penetration_rates == (0.3, 1.0)  # sorted
    assert experiment.robustness.estimator == "est2"  # the default
    # 3-1 is skipped: profile 3 is not in this experiment.
    assert robustness_plan.sweep_scenarios(experiment) == [("profile1", "1-1", 1.2, 1.2)]
    runs = plan(experiment, "best")
    sweep = [r for r in runs if r.is_sweep]
    main = [r for r in runs if not r.is_sweep]
    assert len(main) == 5 * 2 * 3 * 2 + 2 * 3 * 2  # as without a sweep
    # 1 scenario x 2 arrival types x 3 seeds x 2 rates, QL-B only, after the main stage.
    assert len(sweep) == 1 * 2 * 3 * 2 and runs[-len(sweep) :] == sweep
    assert {(r.controller, r.estimator, r.params_source) for r in sweep} == {("ql", "est2", "best")}
    assert all(r.params == BEST["ql"] for r in sweep)
    assert {r.penetration for r in sweep} == {0.3, 1.0}
    # Every sweep run has its typical baseline in the main stage: same scenario, scales,
    # arrivals, seed and params source, true queues.
    baseline = {
        (r.scenario, r.major_scale, r.minor_scale, r.arrivals, r.seed, r.params_source)
        for r in main
        if r.controller == "typical"
    }
    assert all(
        (r.scenario, r.major_scale, r.minor_scale, r.arrivals, r.seed, r.params_source) in baseline
        for r in sweep
    )
    assert len({r.key for r in runs}) == len(runs)
    # --seeds N applies to the sweep too.
    assert {r.seed for r in plan(experiment, "best", seeds=1) if r.is_sweep} == {10_000}
    # The sweep is part of the identity; no rates, no sweep (and the identity of old files).
    config = robustness_plan.config(experiment)
    assert config["sweep"] == {
        "penetration_rates": [0.3, 1.0],
        "estimator": "est2",
        "scenarios": ["profile1 1-1"],
    }
    plain = load_experiment(
        write_experiment(tmp_path / "plain", seeds=3, arrivals=("random", "platoon"))
    )
    assert robustness_plan.config(plain)["sweep"] is None
    assert not any(r.is_sweep for r in plan(plain, "best"))


@pytest.mark.sumo
def test_sweep_runs_pair_and_resume(tmp_path, capsys):
    """The sweep inside the stage: interrupted in the middle of it, resumed without
    recomputing; stored with its queue source; load_results unchanged."""
    path = write_experiment(tmp_path, horizon_s=600.0, sweep=SWEEP)
    experiment = load_experiment(path)
    runs = plan(experiment, "paper")
    total, n_sweep = len(runs), sum(r.is_sweep for r in runs)
    assert (total, n_sweep) == (20 + 4, 4)  # main: 5 x 2 seeds x 2; sweep: 2 seeds x 2 rates
    first = []

    def interrupt_in_the_sweep(run, details):
        first.append(run.key)
        if len(first) == 22:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_robustness(experiment, "paper", jobs=2, callback=interrupt_in_the_sweep, progress=False)
    assert not is_complete(experiment, "paper")
    _, details = keys_in_db(results.results_path(experiment))
    assert sorted(details) == sorted(first)
    summary = run_robustness(experiment, "paper", jobs=2, progress=False)
    assert (summary.planned, summary.already_done, summary.ran) == (total, 22, total - 22)
    assert summary.sweep_planned == n_sweep
    assert_exactly_once(experiment)
    assert is_complete(experiment, "paper")
    assert run_robustness(experiment, "paper", jobs=1, progress=False).ran == 0

    # Main-stage table as without a sweep; the sweep apart, with its queue source.
    df = load_results(experiment)
    assert list(df.columns) == list(results.COLUMNS) and len(df) == 20 * 3
    sweep = results.load_sweep(experiment)
    assert load_results(experiment, sweep=True).equals(sweep)
    assert list(sweep.columns) == list(results.SWEEP_COLUMNS) and len(sweep) == 4 * 3
    assert set(sweep["estimator"]) == {"est2"} and set(sweep["penetration"]) == {0.3, 1.0}
    assert set(sweep["scenario"]) == {"1-1"} and set(sweep["controller"]) == {"ql"}
    # Paired: the same vehicles demanded as the typical baseline on each seed (the CV draw
    # has a stream of its own), and at p = 0.3 the controller does see other queues.
    typical = df[(df.scenario == "1-1") & (df.controller == "typical")]
    ql_true = df[(df.scenario == "1-1") & (df.controller == "ql")]
    index = ["seed", "street"]
    for p in (0.3, 1.0):
        at_p = sweep[sweep.penetration == p].set_index(index)
        assert at_p["vehicles"].equals(typical.set_index(index)["vehicles"])
    low = sweep[sweep.penetration == 0.3].set_index(index)["delay_s"]
    assert not low.equals(ql_true.set_index(index)["delay_s"])
    details = load_run(
        experiment, "profile1", "1-1", "random", "ql", 10_001, estimator="est2", penetration=0.3
    )
    assert details.queue_source == QueueSource("est2", 0.3)
    true_run = load_run(experiment, "profile1", "1-1", "random", "ql", 10_001)
    assert true_run.queue_source == QueueSource("true", 1.0)
    with pytest.raises(InputError, match="from est2 at p = 0.5"):
        load_run(
            experiment, "profile1", "1-1", "random", "ql", 10_001, estimator="est2", penetration=0.5
        )

    # The command prints the sweep's overview too (nothing left to run).
    capsys.readouterr()
    assert cli.main(["robustness", str(path), "--params", "paper", "--root", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "24 runs (4 of the penetration sweep) (24 already done, 0 run now)" in out
    sweep_part = out.split("penetration sweep: QL-B from est2")[1]
    assert [line.split()[2:4] for line in sweep_part.splitlines() if line.startswith("1-1")] == [
        ["est2", "0.30"],
        ["est2", "1.00"],
        ["true", "1.00"],
    ]

    # A changed sweep is refused like any other setting, the file untouched.
    db = results.results_path(experiment)
    before = fingerprint(db)
    for changed in (
        'penetration_rates = [0.5, 1.0]\nsweep_scenarios = ["1-1"]',
        'penetration_rates = [1.0, 0.3]\nestimator = "est3"',
    ):
        write_experiment(tmp_path, horizon_s=600.0, sweep=changed)
        assert_one_line_error(
            *robustness_cli(capsys, path, "--params", "paper"), "other settings", "changed: sweep"
        )
        assert not is_complete(load_experiment(path), "paper")
    assert fingerprint(db) == before


@pytest.mark.parametrize(
    "lines, field",
    [
        ("penetration_rates = [0.0, 1.0]", "robustness.penetration_rates[0]: must be in (0, 1]"),
        ("penetration_rates = [0.5, 1.5]", "robustness.penetration_rates[1]: must be in (0, 1]"),
        ('penetration_rates = ["half"]', "robustness.penetration_rates"),
        ('penetration_rates = [0.5]\nestimator = "est9"', "robustness.estimator: unknown"),
        ('penetration_rates = [0.5]\nsweep_scenarios = ["one"]', "robustness.sweep_scenarios"),
        ("sweep_scenario = ['1-1']", "robustness.sweep_scenario: unknown field"),
    ],
)
def test_bad_sweep_settings_one_line_exit_2(tmp_path, lines, field):
    path = write_experiment(tmp_path, sweep=lines)
    result = run_tuner("robustness", path, "--params", "paper", "--root", tmp_path)
    assert_one_line_error(result.returncode, result.stderr, "tuner: error: rob.toml: ", field)
    assert not (tmp_path / "results").exists()


# --------------------------------------------------------------------------- saturation flow


@pytest.mark.sumo
def test_the_stage_measures_the_saturation_flow_once(tmp_path, monkeypatch):
    """An intersection without a calibration: measured in SUMO when the database is
    made, not on a rerun; a database from before it was stored gets it on the next
    run, with nothing else run and the identity unchanged."""
    real = probes.measure_saturation_flow
    calls = []

    def counted(site, seeds):
        calls.append(site)
        return real(site, seeds=seeds)

    monkeypatch.setattr(probes, "measure_saturation_flow", counted)
    monkeypatch.setenv("TUNER_CACHE_DIR", str(tmp_path / "cache"))
    experiment = load_experiment(
        write_experiment(tmp_path, seeds=1, horizon_s=300.0, intersection="hcm")
    )
    assert not experiment.intersection.calibration
    run_robustness(experiment, "paper", jobs=2, progress=False)
    assert calls == [experiment.intersection]
    flow = results.saturation_flow_veh_h(experiment)
    assert 1000 < flow < 3000
    assert run_robustness(experiment, "paper", jobs=1, progress=False).ran == 0
    assert len(calls) == 1 and is_complete(experiment, "paper")

    db = results.results_path(experiment)
    identity = results.read_meta(db)["identity"]
    with sqlite3.connect(db) as conn:
        conn.execute("DELETE FROM meta WHERE key = 'saturation_flow'")
    conn.close()
    assert results.saturation_flow_veh_h(experiment) is None
    assert not is_complete(experiment, "paper")  # so `tuner run` runs the stage
    assert run_robustness(experiment, "paper", jobs=1, progress=False).ran == 0
    # stored again from tuner.simulation.saturation's cache, not simulated again
    assert len(calls) == 1 and results.saturation_flow_veh_h(experiment) == flow
    assert results.read_meta(db)["identity"] == identity and is_complete(experiment, "paper")


# --------------------------------------------------------------------------- peer controllers


def write_peers(tmp_path, controllers='["typical", "ql", "sotl", "webster"]') -> Path:
    path = write_experiment(tmp_path, seeds=2, sweep=f"controllers = {controllers}")
    path.write_text(
        path.read_text().replace(
            "[robustness]", '[[study]]\nprofile = "profile1"\ncontroller = "sotl"\n\n[robustness]'
        )
    )
    return path


def test_every_listed_controller_runs_on_the_same_seeds(tmp_path, monkeypatch):
    """Typical, QL-B, SOTL (tuned) and Webster (computed, no parameters) each run
    every scenario and seed; the paper's parameters only where the paper has them."""
    best = {**BEST, "sotl": {"theta": 60.0, "omega": 40, "mu": 3}}
    monkeypatch.setattr(tuning, "best_params", lambda e, s, storage=None: dict(best[s.controller]))
    experiment = load_experiment(write_peers(tmp_path))
    assert experiment.robustness.controllers == ("typical", "ql", "sotl", "webster")
    runs = plan(experiment, "best")
    best_runs = [r for r in runs if r.params_source == "best"]
    assert len(best_runs) == 5 * 2 * 4  # scenarios x seeds x controllers
    by = {(r.scenario, r.seed): set() for r in best_runs}
    for r in best_runs:
        by[(r.scenario, r.seed)].add(r.controller)
    assert all(c == {"typical", "ql", "sotl", "webster"} for c in by.values())
    assert {r.controller: r.params for r in best_runs if r.scenario == "1-1"}["webster"] == {}
    paper_runs = [r for r in runs if r.params_source == "paper"]
    assert {r.controller for r in paper_runs} == {"typical", "ql", "webster"}
    assert {r.scenario for r in paper_runs} == {"1-0"}


def test_the_stage_needs_the_baseline(tmp_path, fake_tuning):
    path = write_peers(tmp_path, controllers='["ql", "sotl"]')
    with pytest.raises(InputError, match="robustness.controllers: the baseline typical is "):
        plan(load_experiment(path), "best")


def test_the_evaluation_area_enters_the_identity_away_from_its_default(tmp_path):
    from tuner.site.intersection import INTERSECTION_FILE

    default = load_experiment(write_experiment(tmp_path / "default"))
    config = robustness_plan.config(default)
    # as recorded before the setting existed, so older results stay valid
    before = {
        k: v
        for k, v in dataclasses.asdict(default.intersection).items()
        if k not in ("evaluation", "calibration")
    }
    del before["timing"]["queue_index"]  # a later default, left out like the area
    assert config["intersection"] == before
    site = tmp_path / "route.toml"
    site.write_text(INTERSECTION_FILE.read_text() + '\n[evaluation]\narea = "route"\n')
    route = load_experiment(write_experiment(tmp_path / "route", intersection=str(site)))
    assert results.identity(robustness_plan.config(route)) != results.identity(config)
    assert robustness_plan.config(route) == config | {
        "intersection": before | {"evaluation": {"area": "route"}}
    }
