"""tuner.report.league: every controller against typical control, per scenario."""

from __future__ import annotations

import pandas as pd
from report_fakes import read

from tuner.report import league
from tuner.report.build import build_report
from tuner.stages import results as results_db


def with_peer(results: pd.DataFrame, controller: str, factor: float) -> pd.DataFrame:
    """`results` plus a peer whose every measure is typical control's times `factor`."""
    peer = results[results["controller"] == "typical"].copy()
    peer["controller"] = controller
    for measure in ("delay_s", "stops", "queue_m"):
        peer[measure] = peer[measure] * factor
    return pd.concat([results, peer], ignore_index=True)


def test_only_an_experiment_with_peers_gets_a_league(fake):
    experiment = fake(profiles=("profile1",))
    results = results_db.load_results(experiment)
    assert not league.wanted(results)
    assert league.wanted(with_peer(results, "sotl", 1.1))
    assert "## The league" not in build_report(experiment).read_text()


def test_a_peer_10_percent_worse_ranks_last_and_is_significantly_worse(fake, monkeypatch):
    experiment = fake(profiles=("profile1",))
    results = with_peer(results_db.load_results(experiment), "sotl", 1.1)
    monkeypatch.setattr(results_db, "load_results", lambda e: results.copy())
    text = build_report(experiment).read_text()
    out = experiment.report_dir
    table = read(out / "league.csv")
    delay = table[(table["measure"] == "delay_s") & (table["controller"] == "sotl")]
    assert len(delay) == 5 * 2  # scenarios x arrival types
    assert (delay["rank"] == 3).all()
    assert delay["improvement_pct"].round(6).eq(-10.0).all()
    # three seeds: Wilcoxon's exact p cannot go below 0.25, so nothing is significant
    standings = read(out / "league_standings.csv").set_index(["arrivals", "controller"])
    assert standings.loc[("random", "sotl"), ["better", "worse"]].tolist() == [0, 0]
    assert "## The league: every controller against typical actuated control" in text
    assert "| SOTL | 3.0 | 0 / 0 (0) | -10.0 |" in text
    assert (out / "league.png").stat().st_size > 0


def test_standings_count_significant_scenarios_on_delay():
    """Better or worse on the Holm-adjusted p, the sign of the mean difference saying
    which; the last scenario's raw p 0.01 is not significant once adjusted (0.2)."""
    rows = []
    for k, (p, p_holm, diff, pct) in enumerate(
        [
            (0.001, 0.01, 1.2, 8.0),
            (0.001, 0.01, -2.0, -9.0),
            (0.30, 0.9, 0.5, 1.0),
            (0.01, 0.2, 0.5, 4.0),
        ]
    ):
        rows.append(
            {
                "profile": "p",
                "scenario": f"1-{k}",
                "arrivals": "random",
                "measure": "delay_s",
                "controller": "sotl",
                "rank": k % 2 + 1,
                "p_value": p,
                "p_holm": p_holm,
                "diff_mean": diff,
                "diff_ci_low": diff - 0.4,
                "diff_ci_high": diff + 0.4,
                "improvement_pct": pct,
            }
        )
    standing = league.standings(pd.DataFrame(rows)).iloc[0]
    assert (standing["better"], standing["worse"], standing["scenarios"]) == (1, 1, 4)
    assert standing["lower"] == 3
    assert standing["median_improvement_pct"] == 2.5 and standing["mean_rank"] == 1.5
