"""Connected vehicles in simulation and the paper's estimator experiment."""

import numpy as np
import pandas as pd
import pytest

from tuner.simulation.estimators import QueueSource, akcelik_overflow_queue_veh, is_connected
from tuner.simulation.evaluation import evaluate
from tuner.site.demand import Demand
from tuner.stages.estimation import errors, green_for_capacity_s, observe, overflow_errors


def test_cv_draw_is_deterministic_coupled_and_has_rate_p():
    ids = [f"major.0.{k}" for k in range(20_000)]
    at_30 = [is_connected(7, v, 0.3) for v in ids]
    at_50 = [is_connected(7, v, 0.5) for v in ids]
    assert at_30 == [is_connected(7, v, 0.3) for v in ids]
    assert all(b for a, b in zip(at_30, at_50) if a)  # connected at 0.3 -> at 0.5
    assert np.mean(at_30) == pytest.approx(0.3, abs=0.01)
    assert at_30 != [is_connected(8, v, 0.3) for v in ids]  # the seed matters


def test_green_for_capacity_hand_worked():
    # s g / (g + 45) = 1000 with s = 1845: g = 45 * 1000 / 845 = 53.25 -> 53 s
    assert green_for_capacity_s(1845.0) == 53.0


def test_errors_hand_worked():
    frame = pd.DataFrame(
        {
            "rho": 0.5,
            "penetration": 0.5,
            "true_veh": [4.0, 6.0],
            "est1": [5.0, 5.0],
            "est2": [4.0, 6.0],
            "est3": [2.0, 6.0],
            "est_overflow": [3.0, 4.0],
        }
    )
    row = errors(frame).iloc[0]
    assert row["true_mean_veh"] == 5.0
    assert row["est1_rmse_veh"] == pytest.approx(1.0)  # sqrt((1 + 1) / 2)
    assert row["est2_rmse_veh"] == 0.0
    assert row["est3_rmse_veh"] == pytest.approx(np.sqrt(2.0))  # sqrt((4 + 0) / 2)
    assert row["est3_rmse_pct"] == pytest.approx(100 * np.sqrt(2.0) / 5.0)
    # %dEN = 100 (true mean - mean) / true mean: est3 mean 4 -> 20 %, est_overflow 3.5 -> 30 %
    assert (row["est1_den_pct"], row["est2_den_pct"]) == (0.0, 0.0)
    assert row["est3_den_pct"] == pytest.approx(20.0)
    assert row["est_overflow_den_pct"] == pytest.approx(30.0)
    assert row["est_overflow_rmse_veh"] == pytest.approx(np.sqrt(2.5))  # sqrt((1 + 4) / 2)


def test_overflow_summary_keeps_rho_above_0_8_by_p():
    frame = pd.DataFrame(
        [
            {
                "rho": rho,
                "penetration": p,
                "true_veh": 10.0,
                "est1": 9.0,
                "est2": 8.0,
                "est3": 11.0,
                "est_overflow": 10.0,
            }
            for rho in (0.7, 0.8, 0.88, 0.985)
            for p in (0.5, 0.1)
        ]
    )
    summary = overflow_errors(errors(frame))
    assert list(summary[["penetration", "rho"]].itertuples(index=False, name=None)) == [
        (0.1, 0.88),
        (0.1, 0.985),
        (0.5, 0.88),
        (0.5, 0.985),
    ]
    assert list(summary.columns) == [
        "penetration",
        "rho",
        "cycles",
        "true_mean_veh",
        "est1_den_pct",
        "est2_den_pct",
        "est3_den_pct",
        "est_overflow_den_pct",
    ]
    first = summary.iloc[0]
    assert (first["est1_den_pct"], first["est2_den_pct"]) == pytest.approx((10.0, 20.0))
    assert (first["est3_den_pct"], first["est_overflow_den_pct"]) == pytest.approx((-10.0, 0.0))


@pytest.mark.sumo
def test_changing_p_changes_nothing_else(intersection, profile1):
    demand = Demand(profile1, horizon_s=900.0)
    params = {"beta": 2.5, "lb1": 55, "lb2": 10}
    runs = [
        evaluate(intersection, demand, "ql", params, 5, QueueSource("est2", p)) for p in (0.2, 0.9)
    ]

    def demanded(run):
        return [(r.street, r.begin_s, r.vehicles) for r in run.time_series]

    assert demanded(runs[0]) == demanded(runs[1])
    # the control did change: the queues the controller saw differ
    assert [c.green("minor").queue_at_red_end_veh for c in runs[0].cycles] != [
        c.green("minor").queue_at_red_end_veh for c in runs[1].cycles
    ]


@pytest.mark.sumo
def test_fixed_time_observations(intersection):
    frame = observe(
        intersection, rho=0.8, seed=2, green_s=53.0, horizon_s=900.0, penetrations=(0.1, 0.5, 1.0)
    )
    assert frame["cycle"].nunique() >= 8
    full = frame[frame["penetration"] == 1.0]
    # every queued vehicle is a CV: the last CV is the back of the queue
    assert (full["l"] == full["m"]).all() and (full["est2"] == full["l"]).all()
    half = frame[frame["penetration"] == 0.5]
    assert (half["m"] <= half["l"]).all() and (half["l"] <= full["l"].to_numpy()).all()
    assert abs(full["est2"].mean() - full["true_veh"].mean()) < 1.0
    # Eq. 6: Est. 1 when a CV is queued; with none, Est. 1 plus (1 - p) E(Q_i), Akcelik's
    # overflow queue after i cycles at X = 1000 veh/h * 98 s = 27.2 veh per cycle.
    seen = frame["l"] > 0
    assert (frame["est_overflow"] == frame["est1"])[seen].all()
    unseen = frame[~seen & (frame["penetration"] == 0.1)]
    assert len(unseen) > 0
    for row in unseen.itertuples():
        extra = 0.9 * akcelik_overflow_queue_veh(0.8, 1000 * 98 / 3600, row.cycle + 1)
        assert extra > 0 and row.est_overflow == pytest.approx(row.est1 + extra)


def test_a_cv_that_stops_in_the_last_step_of_red_joined_then(monkeypatch):
    # SUMO-free: the lane is empty for the first 9 s of a 10 s red; in the last
    # step CV "a" arrives and stops. The controller observes at t = 10 before
    # the step's update has run.
    from types import SimpleNamespace

    from tuner.simulation import sensing

    lane_ids: list[str] = []
    fake = SimpleNamespace(
        lane=SimpleNamespace(getLastStepVehicleIDs=lambda lane: tuple(lane_ids)),
        vehicle=SimpleNamespace(getSpeed=lambda vid: 0.0),
        simulation=SimpleNamespace(getDeltaT=lambda: 1.0),
    )
    monkeypatch.setattr(sensing, "traci", fake)
    queue = sensing.ConnectedQueue(SimpleNamespace(lane="minor_0"), 1, penetration=1.0)
    queue.start_red(0.0)
    for time_s in range(1, 10):
        queue.update(float(time_s))
    lane_ids.append("a")
    observation = queue.observe(10.0)
    assert (observation.last_cv_position_veh, observation.cvs_in_queue) == (1, 1)
    assert observation.last_cv_join_time_s == 10.0  # not 0: it was not queued when red began
    assert observation.red_s == 10.0


def test_the_stage_runs_on_the_given_intersection_and_records_it(tmp_path, monkeypatch):
    # SUMO-free: the simulations are faked; what is checked is which
    # intersection they are given and what the stored settings say.
    from tuner.simulation import probes
    from tuner.site.intersection import load_intersection
    from tuner.stages import estimation

    hcm, default = load_intersection("hcm"), load_intersection()
    given = []

    def saturation_flow(intersection, seeds):
        given.append(intersection)
        return 1845.0

    def one_cycle(intersection, rho, seed, green_s, horizon_s):
        given.append(intersection)
        estimates = {name: 4.0 for name in estimation.ESTIMATES}
        return pd.DataFrame(
            {
                "rho": rho,
                "seed": seed,
                "cycle": [0],
                "penetration": 0.5,
                "true_veh": 4.0,
                **estimates,
            }
        )

    monkeypatch.setattr(probes, "measure_saturation_flow", saturation_flow)
    monkeypatch.setenv("TUNER_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(estimation, "observe", one_cycle)
    estimation.run_estimation(hcm, tmp_path, seeds=1, horizon_s=600.0, jobs=1)
    assert len(given) == 1 + len(estimation.RHOS) and all(i == hcm for i in given)
    assert estimation.is_current(tmp_path, hcm, 1, 600.0)
    assert not estimation.is_current(tmp_path, default, 1, 600.0)  # recomputed for another site
    assert not estimation.is_current(tmp_path, hcm, 2, 600.0)


def test_tuner_estimation_writes_where_the_report_reads(monkeypatch):
    from pathlib import Path

    from tuner import cli
    from tuner.experiment.file import load_experiment
    from tuner.stages import estimation

    path = Path(__file__).parents[1] / "studies" / "quick.toml"
    calls = []
    monkeypatch.setattr(estimation, "run_estimation", lambda *args: calls.append(args))
    assert cli.main(["estimation", str(path)]) == 0
    experiment = load_experiment(path)
    intersection, out_dir, seeds, horizon_s, _ = calls[0]
    assert out_dir == experiment.estimation_dir
    assert intersection == experiment.intersection
    assert (seeds, horizon_s) == (experiment.estimation.seeds, experiment.estimation.horizon_s)


@pytest.mark.sumo
def test_the_experiment_gives_the_same_tables_on_one_worker_or_two(tmp_path, intersection):
    """Seed-determined: which worker finishes first changes no byte of its tables."""
    from tuner.stages import estimation

    written = {}
    for jobs in (1, 2):
        paths = estimation.run_estimation(
            intersection, tmp_path / f"jobs{jobs}", seeds=2, horizon_s=600.0, jobs=jobs
        )
        written[jobs] = {name: path.read_bytes() for name, path in paths.items()}
    assert written[1] and written[1] == written[2]
