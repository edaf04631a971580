"""The network-site report's held-out results, from the robustness stage's runs: one
row per controller at the site's own demand (each measure with its CI, the delay saved
against the baseline, the ratio to the network's own program, the tuning's cost), the
delays under the +-perturbation of the street groups, and the experiment's site."""

from __future__ import annotations

from typing import Any

import pandas as pd

from tuner.controllers import registry
from tuner.experiment.file import Experiment
from tuner.search.trials import best_trial, simulations_used
from tuner.site.network_site import NetworkSite
from tuner.stages import comparison_tables
from tuner.stages.tuning import load_study
from tuner.vocabulary import SITE_SCENARIO

PROGRAM = registry.NETWORK_PROGRAM  # the network's own program
MEASURES = ("delay_s", "stops", "queue_m")


def site_of(experiment: Experiment) -> NetworkSite:
    """The experiment's SUMO-network site (this report is only for one)."""
    assert isinstance(experiment.intersection, NetworkSite), "not on a SUMO-network site"
    return experiment.intersection


def site_table(
    experiment: Experiment, runs: pd.DataFrame, storage: str | None = None
) -> pd.DataFrame:
    """One row per controller of the stage, best mean delay first: its parameters,
    n held-out seeds, each measure's mean and 95 % CI, delay saved against the
    baseline (s/veh, its CI, Holm-adjusted Wilcoxon p over the table), the ratio
    of its delay to the network's program's, the demand left unfinished
    (`unfinished_table`) and its study's tuning cost; `runs` are the stage's results
    (`results.load_results`)."""
    runs = runs[(runs["street"] == "overall") & (runs["scenario"] == SITE_SCENARIO)]
    league = comparison_tables.league_table(runs, MEASURES, baseline=registry.BASELINE)
    rows = []
    for controller in experiment.robustness.controllers:
        mine = league[league["controller"] == controller].set_index("measure")
        if mine.empty:
            continue
        delay = mine.loc["delay_s"]
        row = {
            "controller": controller,
            "label": registry.label(controller),
            "params": runs.loc[runs["controller"] == controller, "params"].iloc[0],
            "n": int(delay["n"]),
        }
        for measure in MEASURES:
            m = mine.loc[measure]
            row |= {
                measure: m["mean"],
                f"{measure}_ci_low": m["ci_low"],
                f"{measure}_ci_high": m["ci_high"],
            }
        row |= {
            "saved_s": delay["diff_mean"],
            "saved_ci_low": delay["diff_ci_low"],
            "saved_ci_high": delay["diff_ci_high"],
            "p_holm": delay["p_holm"],
        }
        row |= _tuning_cost(experiment, controller, storage)
        rows.append(row)
    df = pd.DataFrame(rows).merge(
        unfinished_table(runs).drop(columns="scenario"), on="controller", how="left"
    )
    program = df.loc[df["controller"] == PROGRAM, "delay_s"]
    df["ratio_to_program"] = df["delay_s"] / program.iloc[0] if len(program) else float("nan")
    return df.sort_values("delay_s", kind="stable").reset_index(drop=True)


def unfinished_table(runs: pd.DataFrame) -> pd.DataFrame:
    """Per scenario and controller, the share of the demand still unfinished at the
    run's end (vehicles on the network or never inserted, % of all; a gridlock leaves
    it growing): `unfinished_pct` its mean over seeds, `worst_unfinished_pct` the worst
    seed's; NaN for runs saved before tuner counted arrivals on a network site."""
    runs = runs[runs["street"] == "overall"]
    share = 100.0 * (1.0 - runs["served"].astype(float) / runs["vehicles"].astype(float))
    grouped = share.groupby([runs["scenario"], runs["controller"]], sort=False)
    return pd.DataFrame(
        {"unfinished_pct": grouped.mean(), "worst_unfinished_pct": grouped.max()}
    ).reset_index()


def perturbed_table(runs: pd.DataFrame) -> pd.DataFrame:
    """Under the +-perturbation of the two street groups: per scenario and
    controller, the mean delay, the delay saved against the baseline (s/veh, 95 %
    CI, % of the baseline's), its Holm-adjusted p over this table and the demand left
    unfinished (`unfinished_table`), from the stage's `runs`. Empty without a
    perturbation."""
    runs = runs[(runs["street"] == "overall") & (runs["scenario"] != SITE_SCENARIO)]
    if runs.empty:
        return pd.DataFrame()
    league = comparison_tables.league_table(runs, ("delay_s",), baseline=registry.BASELINE)
    league["label"] = [registry.label(c) for c in league["controller"]]
    league = league.merge(unfinished_table(runs), on=["scenario", "controller"], how="left")
    return league[
        [
            "scenario",
            "major_scale",
            "minor_scale",
            "controller",
            "label",
            "n",
            "mean",
            "diff_mean",
            "diff_ci_low",
            "diff_ci_high",
            "improvement_pct",
            "p_holm",
            "unfinished_pct",
            "worst_unfinished_pct",
        ]
    ]


def _tuning_cost(experiment: Experiment, controller: str, storage: str | None) -> dict[str, Any]:
    """dimensions (the parameters it searched), trials, simulations and wall_s (first
    start to last end) of its study; NaN for an untuned controller."""
    study = next((s for s in experiment.studies if s.controller == controller), None)
    if study is None:
        return {
            "dimensions": None,
            "trials": None,
            "simulations": None,
            "wall_s": float("nan"),
            "train_delay_s": float("nan"),
        }
    optuna_study = load_study(experiment, study, storage)
    trials = optuna_study.get_trials(deepcopy=False)
    starts = [t.datetime_start for t in trials if t.datetime_start]
    ends = [t.datetime_complete for t in trials if t.datetime_complete]
    best = best_trial(optuna_study)
    return {
        "dimensions": len(study.space),
        "trials": len(trials),
        "simulations": simulations_used(optuna_study),
        "wall_s": (max(ends) - min(starts)).total_seconds() if ends else float("nan"),
        "train_delay_s": best.value if best else float("nan"),
    }
