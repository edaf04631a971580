"""The results database: what is written is what is read, a file of another
experiment, settings or tuner is refused without being touched, and the stored
saturation flow. Databases are written here with made-up measures (no SUMO)."""

import json
import re
import sqlite3
from pathlib import Path

import pytest

from tests.checks import assert_one_line_error, fingerprint
from tests.stage_files import load_experiment, robustness_cli, write_experiment
from tuner import cli
from tuner.errors import InputError
from tuner.paths import shown
from tuner.simulation.estimators import QueueSource
from tuner.simulation.measures import Cycle, CycleGreen, StreetMeasures, TimeSeriesBin
from tuner.simulation.network import sumo_version
from tuner.simulation.outcome import Evaluation
from tuner.site.intersection import INTERSECTIONS_DIR
from tuner.stages import results, robustness, robustness_plan
from tuner.stages.planned_run import Run
from tuner.vocabulary import RUN_MEASURES, STREET_ROWS

SATURATION = {
    "veh_h": 1900.0,
    "source": "simulated",
    "sumo": "Eclipse SUMO sumo 1.28.0",
    "seeds": [0, 1],
}


def made_up_details(run: Run) -> Evaluation:
    """A run's measures: they differ by street, controller, scenario and seed."""
    measured = {}
    for k, street in enumerate(STREET_ROWS):
        delay_s = 10.0 * (k + 1) + run.seed % 7 + run.major_scale + (run.controller == "ql")
        measured[street] = StreetMeasures(
            **{
                m: (int(delay_s) if m in ("vehicles", "served", "max_outs") else delay_s)
                for m in RUN_MEASURES
            }
        )
    overall = measured.pop("overall")
    greens = (
        CycleGreen("major", 60.0, 75.0, False, 3.0),
        CycleGreen("minor", 20.0, 20.0, True, 4.0),
    )
    return Evaluation(
        controller=run.controller,
        params=run.params,
        seed=run.seed,
        arrivals=run.arrivals,
        major_scale=run.major_scale,
        minor_scale=run.minor_scale,
        queue_source=QueueSource(run.estimator, run.penetration),
        overall=overall,
        streets=measured,
        cycles=[Cycle(0.0, 90.0, True, greens)],
        time_series=[TimeSeriesBin("major", 0.0, 12.5, 0.5, 20.0, 30)],
    )


def store(experiment, params="paper", saturation=True, config=None) -> Path:
    """The stage's database for every planned run, written as the stage writes it
    (`config`: another identity record than the stage's)."""
    frozen = robustness_plan.frozen_params(experiment, params)
    config = config or robustness_plan.config(experiment)
    path = results.results_path(experiment)
    initialised = results.check_identity(path, experiment.name, config, frozen)
    conn = results.open_for_writing(path, experiment.name, config, frozen, initialised)
    try:
        for run in robustness_plan.plan(experiment, params, None, frozen):
            results.save(conn, run, made_up_details(run), 1.0, 1.0)
        if saturation:
            results.save_saturation_flow(conn, SATURATION)
    finally:
        conn.close()
    return path


@pytest.fixture
def experiment(tmp_path):
    return load_experiment(write_experiment(tmp_path))


def test_what_is_saved_is_what_is_read(experiment):
    store(experiment)
    runs = robustness_plan.plan(experiment, "paper")
    df = results.load_results(experiment)
    assert list(df.columns) == list(results.COLUMNS)
    assert len(df) == 3 * len(runs) == 3 * 20
    run = next(r for r in runs if (r.scenario, r.controller, r.seed) == ("1-2", "ql", 10_001))
    row = df[
        (df.scenario == "1-2")
        & (df.controller == "ql")
        & (df.seed == 10_001)
        & (df.street == "minor")
    ].iloc[0]
    assert row["delay_s"] == made_up_details(run).streets["minor"].delay_s
    assert (row["major_scale"], row["minor_scale"]) == (1.2, 0.8)
    assert json.loads(row["params"]) == run.params
    assert results.load_run(experiment, "profile1", "1-2", "random", "ql", 10_001) == (
        made_up_details(run)
    )
    sweep = results.load_sweep(experiment)
    assert sweep.empty and list(sweep.columns) == list(results.SWEEP_COLUMNS)
    with pytest.raises(InputError, match=r"no robustness run profile1 1-2 random ql seed 9 "):
        results.load_run(experiment, "profile1", "1-2", "random", "ql", 9)
    with pytest.raises(InputError, match=r"seed 10001 \(best params\)"):
        results.load_run(experiment, "profile1", "1-2", "random", "ql", 10_001, "best")


def test_a_run_is_saved_once_and_done_lists_it(experiment):
    run = robustness_plan.plan(experiment, "paper")[0]
    frozen = robustness_plan.frozen_params(experiment, "paper")
    path = results.results_path(experiment)
    conn = results.open_for_writing(
        path, experiment.name, robustness_plan.config(experiment), frozen, initialised=False
    )
    try:
        assert results.done(conn) == set()
        results.save(conn, run, made_up_details(run), 2.0, 1.5)
        results.save(conn, run, made_up_details(run), 9.0, 9.0)  # a second save changes nothing
        assert results.done(conn) == {run.key}
        assert conn.execute("SELECT COUNT(*) FROM runs").fetchone() == (3,)
        assert conn.execute("SELECT wall_s, cpu_s FROM run_details").fetchall() == [(2.0, 1.5)]
    finally:
        conn.close()


def test_saved_twin_is_the_same_simulation_under_another_params_source(experiment):
    store(experiment)
    paper = robustness_plan.plan(experiment, "paper")[0]
    conn = results.connect(experiment)
    try:
        tuned_same = Run(**{**paper.__dict__, "params_source": "best"})
        assert results.saved_twin(conn, tuned_same) == made_up_details(paper)
        other = {**paper.params, next(iter(paper.params)): 1}
        assert results.saved_twin(conn, Run(**{**tuned_same.__dict__, "params": other})) is None
    finally:
        conn.close()


def test_reopening_with_the_same_parameters_leaves_the_file_byte_identical(experiment):
    path = store(experiment)
    before = fingerprint(path)[0]
    frozen = robustness_plan.frozen_params(experiment, "paper")
    config = robustness_plan.config(experiment)
    assert results.check_identity(path, experiment.name, config, frozen)
    results.open_for_writing(path, experiment.name, config, frozen, True).close()
    assert fingerprint(path)[0] == before


def test_other_parameters_for_a_stored_source_are_refused_naming_the_file(experiment):
    path = store(experiment)
    frozen = robustness_plan.frozen_params(experiment, "paper")
    frozen["profile1"]["paper"]["ql"] = {**frozen["profile1"]["paper"]["ql"], "lb1": 99}
    refused = rf"^{re.escape(shown(path))}: holds profile1 runs with other paper parameters \(ql "
    with pytest.raises(InputError, match=refused + ".*'lb1': 99"):
        results.check_identity(path, experiment.name, robustness_plan.config(experiment), frozen)


def test_eq2_queue_index_is_in_the_identity_only_when_not_the_default(experiment):
    """Results stored before the field existed keep their identity; the printed Eq. 2
    ("paper") makes other results, refused by a database of the default's."""
    import dataclasses

    config = robustness_plan.config(experiment)
    assert "queue_index" not in config["intersection"]["timing"]
    path = store(experiment)
    site = experiment.intersection
    paper = dataclasses.replace(site, timing=dataclasses.replace(site.timing, queue_index="paper"))
    other = dataclasses.replace(experiment, intersection=paper)
    assert robustness_plan.config(other)["intersection"]["timing"]["queue_index"] == "paper"
    changed = r"made with other settings \(changed: intersection\.timing\.queue_index\)"
    with pytest.raises(InputError, match=changed):
        results.check_identity(
            path,
            experiment.name,
            robustness_plan.config(other),
            robustness_plan.frozen_params(other, "paper"),
        )


def test_load_results_without_results(experiment):
    with pytest.raises(InputError, match=r"no robustness results for rob: run `tuner robustness"):
        results.load_results(experiment)
    assert not robustness.is_complete(experiment, "paper")


def test_refused_input_leaves_results_untouched(tmp_path, capsys):
    path = write_experiment(tmp_path)
    db = store(load_experiment(path))
    before = fingerprint(db)

    for argv, fragments in (
        (["--params", "tuned"], ["--params", "best or paper"]),
        (["--params", "paper", "--seeds", "0"], ["--seeds"]),
        (["--params", "paper", "--jobs", "0"], ["--jobs"]),
    ):
        assert_one_line_error(*robustness_cli(capsys, path, *argv), *fragments)
    # Same name, other settings (perturbation, held-out seeds).
    for changed in ({"perturbation": 0.25}, {"first": 20_000}):
        other = write_experiment(tmp_path / "x", **changed)
        other_db = results.results_path(load_experiment(other))
        other_db.parent.mkdir(parents=True, exist_ok=True)
        other_db.write_bytes(db.read_bytes())
        mark = fingerprint(other_db)
        assert_one_line_error(
            *robustness_cli(capsys, other, "--params", "paper"),
            "other settings",
            "perturbation" if "perturbation" in changed else "seeds",
        )
        assert fingerprint(other_db) == mark
    # A results file of another experiment copied into this one's results directory.
    foreign = load_experiment(write_experiment(tmp_path / "y", name="other"))
    foreign_db = results.results_path(foreign)
    foreign_db.parent.mkdir(parents=True)
    foreign_db.write_bytes(db.read_bytes())
    mark = fingerprint(foreign_db)
    refused = robustness_cli(capsys, foreign.path, "--params", "paper")
    assert_one_line_error(*refused, "experiment 'rob'")
    for reader in (results.load_results, results.saturation_flow_veh_h):
        with pytest.raises(InputError, match="holds results of experiment 'rob', not 'other'"):
            reader(foreign)
    assert not robustness.is_complete(foreign, "paper")
    assert fingerprint(foreign_db) == mark
    # Not a database at all.
    junk = write_experiment(tmp_path / "z", name="junk")
    junk_db = results.results_path(load_experiment(junk))
    junk_db.parent.mkdir(parents=True)
    junk_db.write_text("half a file")
    assert_one_line_error(*robustness_cli(capsys, junk, "--params", "paper"), "not a tuner results")
    assert junk_db.read_text() == "half a file"

    assert fingerprint(db) == before
    # And the untouched file is still complete and readable: a rerun has nothing to do.
    assert robustness.is_complete(load_experiment(path), "paper")
    assert cli.main(["robustness", str(path), "--root", str(tmp_path), "--params", "paper"]) == 0
    assert "20 runs (20 already done, 0 run now)" in capsys.readouterr().out
    assert fingerprint(db)[0] == before[0]


def test_the_intersection_s_calibration_record_is_no_part_of_the_identity(tmp_path, capsys):
    """Results stay valid when only the intersection's [calibration] record changes (a
    rerun of `tuner calibrate`), also results whose identity held the record (before
    it was left out); a changed simulated setting is refused, naming the field."""
    site = tmp_path / "site.toml"
    text = (INTERSECTIONS_DIR / "calibrated.toml").read_text()
    site.write_text(text)
    path = write_experiment(tmp_path, intersection=str(site))
    experiment = load_experiment(path)
    with_record = robustness_plan.config(experiment)
    with_record["intersection"]["calibration"] = experiment.intersection.calibration
    for config in (None, with_record):
        site.write_text(text)
        db = store(load_experiment(path), config=config)
        before = fingerprint(db)
        trials = experiment.intersection.calibration["trials"]
        site.write_text(text.replace(f"trials = {trials}\n", f"trials = {trials + 1}\n"))
        assert load_experiment(path).intersection.calibration["trials"] == trials + 1
        assert robustness.is_complete(load_experiment(path), "paper")
        assert (
            cli.main(["robustness", str(path), "--root", str(tmp_path), "--params", "paper"]) == 0
        )
        assert "20 runs (20 already done, 0 run now)" in capsys.readouterr().out
        site.write_text(re.sub(r"(?m)^tau = .*$", "tau = 0.95", text))
        assert_one_line_error(
            *robustness_cli(capsys, path, "--params", "paper"),
            "other settings",
            "(changed: intersection.simulation.vehicle.tau)",
        )
        assert fingerprint(db)[0] == before[0]
        db.unlink()


def test_results_of_an_older_schema_are_refused(tmp_path, capsys):
    """A results file written before the queue source joined the key (schema 1) is
    refused, read-only, with a one-line error, by the stage and by the readers."""
    path = write_experiment(tmp_path)
    experiment = load_experiment(path)
    db = results.results_path(experiment)
    db.parent.mkdir(parents=True)
    conn = sqlite3.connect(db)
    with conn:
        conn.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)")
        conn.executemany(
            "INSERT INTO meta VALUES (?, ?)",
            [("name", "rob"), ("identity", "0" * 16), ("schema", "1")],
        )
    conn.close()
    before = fingerprint(db)
    assert_one_line_error(*robustness_cli(capsys, path, "--params", "paper"), "results schema 1")
    for reader in (results.load_results, results.saturation_flow_veh_h):
        with pytest.raises(InputError, match="results schema 1"):
            reader(experiment)
    assert not robustness.is_complete(experiment, "paper")
    assert fingerprint(db) == before


def test_saturation_flow_is_read_from_meta_outside_the_identity(experiment):
    assert results.saturation_flow_veh_h(experiment) is None  # no database yet
    path = store(experiment, saturation=False)
    assert results.saturation_flow_veh_h(experiment) is None  # a database from before
    identity = results.read_meta(path)["identity"]
    conn = sqlite3.connect(path)
    results.save_saturation_flow(conn, SATURATION)
    conn.close()
    assert results.saturation_flow_veh_h(experiment) == 1900.0
    meta = results.read_meta(path)
    assert json.loads(meta["saturation_flow"]) == SATURATION
    assert meta["identity"] == identity == results.identity(robustness_plan.config(experiment))


def test_the_sumo_the_runs_ran_on_is_recorded_and_a_resume_on_another_refused(experiment):
    assert results.simulated_on(experiment) is None  # no database yet
    path = store(experiment)
    assert results.simulated_on(experiment) == sumo_version()  # "Eclipse SUMO sumo 1.28.0"
    conn = sqlite3.connect(path)
    with conn:  # as if made on another SUMO: an older wheel
        conn.execute("UPDATE meta SET value = 'Eclipse SUMO sumo 1.27.0' WHERE key = 'simulator'")
    conn.close()
    before = fingerprint(path)
    frozen = robustness_plan.frozen_params(experiment, "paper")
    refused = (
        rf"^{re.escape(shown(path))}: its runs were simulated on Eclipse SUMO sumo 1\.27\.0, "
        rf"this is {re.escape(sumo_version())}; run on that SUMO \(TUNER_SUMO_HOME\)"
    )
    with pytest.raises(InputError, match=refused):
        results.check_identity(path, experiment.name, robustness_plan.config(experiment), frozen)
    assert fingerprint(path) == before
    assert results.simulated_on(experiment) == "Eclipse SUMO sumo 1.27.0"  # the report's


def test_a_database_made_before_the_simulator_was_recorded_gains_it_on_resume(experiment):
    path = store(experiment)
    conn = sqlite3.connect(path)
    with conn:
        conn.execute("DELETE FROM meta WHERE key = 'simulator'")
    conn.close()
    assert results.simulated_on(experiment) is None
    store(experiment)  # resumed: every run done, the record added
    assert results.simulated_on(experiment) == sumo_version()
