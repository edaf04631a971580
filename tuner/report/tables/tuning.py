"""The tuning's tables: the optimum per profile and controller, the paper's and ours
(Table 4), the tuned optimum against the paper's on held-out seeds, the recommended
timing sheet, and which studies are stale or untuned, or what a grid would cost."""

from __future__ import annotations

import json
import math
from collections.abc import Collection, Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

from tuner.controllers import registry
from tuner.experiment.study import Study
from tuner.report import paper_values as pv
from tuner.report.inputs import StudyData, profile_of
from tuner.report.labels import CONTROLLERS, PARAMS
from tuner.site.intersection import Timing
from tuner.stages import statistics
from tuner.vocabulary import is_base


def _base_random(results: pd.DataFrame) -> pd.DataFrame:
    return results[
        results["scenario"].map(is_base)
        & (results["arrivals"] == "random")
        & (results["street"] == "overall")
    ]


def table4(
    studies: Sequence[Study], data_by_name: Mapping[str, StudyData], results: pd.DataFrame
) -> pd.DataFrame:
    """Optimum per profile and controller: the paper's and ours, each with its
    training delay, held-out delay at base demand (random arrivals, mean over
    seeds, 95 % CI) and the simulations the study used. `studies`: the
    experiment's (tuner.experiment.study.Study); `data_by_name`: the tuned ones
    (tuner.report.inputs.StudyData) by study name."""
    base = _base_random(results)
    names = dict.fromkeys(p for study in studies for p in PARAMS[study.controller])
    rows = []
    for study in studies:
        data, profile = data_by_name.get(study.name), profile_of(study).name
        runs = base[(base["profile"] == profile) & (base["controller"] == study.controller)]
        sources = {"paper": study.paper_params, "tuned": data.best if data else None}
        for source, params in sources.items():
            if params is None:
                continue
            held = runs[runs["params_source"] == ("best" if source == "tuned" else "paper")]
            values = held.sort_values("seed")["delay_s"].to_numpy(dtype=float)
            low, high = statistics.mean_ci(values) if len(values) else (math.nan, math.nan)
            training, partial = math.nan, False
            if data is not None:
                if source == "tuned":
                    training = float(data.complete["value"].min())
                else:
                    paper_trials = data.trials[data.trials["paper"]]
                    if len(paper_trials):  # the latest retry, as tuning.paper_trial
                        training = float(paper_trials["value"].iloc[-1])
                        partial = bool(paper_trials["pruned"].iloc[-1])
            tuned = data if source == "tuned" else None  # the study's tuning, on its row
            rows.append(
                {
                    "profile": profile,
                    "controller": study.controller,
                    "source": source,
                    **{p: params.get(p, math.nan) for p in names},
                    "training_delay_s": training,
                    "training_pruned": partial,
                    "heldout_delay_s": float(values.mean()) if len(values) else math.nan,
                    "heldout_ci_low": low,
                    "heldout_ci_high": high,
                    "heldout_seeds": len(values),
                    "trials": len(tuned.trials) if tuned else math.nan,
                    "pruned_trials": int(tuned.trials["pruned"].sum()) if tuned else math.nan,
                    "simulations": tuned.simulations if tuned else math.nan,
                }
            )
    df = pd.DataFrame(rows)
    if df.empty:
        return df
    order = {
        "source": {"paper": 0, "tuned": 1},
        "controller": {c: k for k, c in enumerate(CONTROLLERS)},
    }
    return df.sort_values(
        ["profile", "controller", "source"],
        key=lambda col: col.map(order[col.name]) if col.name in order else col,
    ).reset_index(drop=True)


def tuned_vs_paper(results: pd.DataFrame) -> pd.DataFrame:
    """Held-out delay of the tuned optimum against the paper's Table 4 (or a
    profile's own reference parameters) at base demand, random arrivals, paired
    by seed: per profile and controller, the reference's mean delay, the mean
    difference tuned - paper with its 95 % CI, Wilcoxon p and p_holm (Holm over
    the table's rows), and TOST against +-margin_s, pv.EQUIVALENCE_MARGIN_PCT of the
    reference's mean: eq_ci_low, eq_ci_high (the 90 % interval) and tost_p."""
    base = _base_random(results)
    rows = []
    groups = sorted(
        base.groupby(["profile", "controller"], sort=False),
        key=lambda item: (item[0][0], CONTROLLERS.index(item[0][1])),
    )
    for (profile, controller), sub in groups:
        wide = sub.pivot_table(index="seed", columns="params_source", values="delay_s")
        if not {"best", "paper"} <= set(wide.columns):
            continue
        both = wide[["best", "paper"]].dropna().sort_index()
        diff = (both["best"] - both["paper"]).to_numpy()
        low, high = statistics.mean_ci(diff)
        margin_s = pv.EQUIVALENCE_MARGIN_PCT / 100 * float(both["paper"].mean())
        sd = float(diff.std(ddof=1)) if len(diff) > 1 else math.nan
        eq = statistics.equivalence(float(diff.mean()), sd, len(diff), margin_s)
        rows.append(
            {
                "profile": profile,
                "controller": controller,
                "n": len(diff),
                "reference_mean": float(both["paper"].mean()),
                "diff_mean": float(diff.mean()),
                "ci_low": low,
                "ci_high": high,
                "p_value": statistics.wilcoxon_p(diff),
                "margin_s": margin_s,
                "eq_ci_low": eq.ci_low,
                "eq_ci_high": eq.ci_high,
                "tost_p": eq.p_value,
            }
        )
    columns = [
        "profile",
        "controller",
        "n",
        "reference_mean",
        "diff_mean",
        "ci_low",
        "ci_high",
        "p_value",
        "p_holm",
        "margin_s",
        "eq_ci_low",
        "eq_ci_high",
        "tost_p",
    ]
    table = pd.DataFrame(rows, columns=columns)
    table["p_holm"] = statistics.holm(table["p_value"])
    return table


def timing_sheet(
    studies: Sequence[Study], data_by_name: Mapping[str, StudyData], timing: Timing
) -> pd.DataFrame:
    """The recommended signal timing: per profile and controller, each tuned
    parameter with its unit and meaning (the registry's `ParameterSpec`), then the
    intersection's timing constants (tuner.site.intersection.Timing) that both
    controllers share. Values are text, as an engineer would key them in (whole
    numbers for whole parameters, e.g. seconds; others, like beta, to 0.01)."""
    rows = []
    for study in studies:
        data = data_by_name.get(study.name)
        if data is None:
            continue
        profile = profile_of(study).name
        for spec in registry.get(study.controller).parameters:
            value = float(data.best[spec.name])
            rows.append(
                {
                    "profile": profile,
                    "controller": study.controller,
                    "parameter": spec.name,
                    "value": f"{value:.0f}" if spec.integer else f"{value:.2f}",
                    "unit": spec.unit,
                    "meaning": spec.meaning,
                }
            )
        if study.controller == registry.CHALLENGER:  # QL-B's Eq. 1 reads UB too
            rows.append(
                {
                    "profile": profile,
                    "controller": registry.CHALLENGER,
                    "parameter": "ub",
                    "value": f"{timing.max_green_upper_bound_s:g}",
                    "unit": "s",
                    "meaning": "upper bound of the max green",
                }
            )
    shared = [
        ("gmin1", timing.min_green_s[0], "min green, major street"),
        ("gmin2", timing.min_green_s[1], "min green, minor street"),
        ("yellow", timing.yellow_s, "yellow"),
        ("all_red", timing.all_red_s, "all-red"),
        ("gap", timing.gap_s, "unit extension (gap-out)"),
    ]
    rows += [
        {
            "profile": "",
            "controller": "both",
            "parameter": name,
            "value": f"{value:g}",
            "unit": "s",
            "meaning": meaning,
        }
        for name, value, meaning in shared
    ]
    return pd.DataFrame(
        rows, columns=["profile", "controller", "parameter", "value", "unit", "meaning"]
    )


def grid_simulations(study: Study) -> int | None:
    """What a full grid over the study's stepped space on its training seeds would
    cost in simulations (None when a parameter has no step)."""
    if any(p.step is None for p in study.space):
        return None
    return int(np.prod([len(p.grid()) for p in study.space])) * len(study.training_seeds)


def stale_studies(
    data: Iterable[StudyData], results: pd.DataFrame, profiles: Collection[str]
) -> list[str]:
    """Tuned studies (`data`: tuner.report.inputs.StudyData) of these profiles whose
    robustness runs used parameters other than their current best (tuned further
    afterwards)."""
    stale: set[str] = set()
    for d in data:
        profile = profile_of(d.study).name
        if profile not in profiles:
            continue
        used = results[
            (results["profile"] == profile)
            & (results["controller"] == d.study.controller)
            & (results["params_source"] == "best")
        ]["params"].unique()
        for text in used:
            params = json.loads(text)
            if any(
                abs(float(params.get(k, math.nan)) - float(v)) > 1e-9 for k, v in d.best.items()
            ):
                stale.add(d.study.name)
    return sorted(stale)


def untuned_studies(
    studies: Iterable[Study], data: Iterable[StudyData], profiles: Collection[str]
) -> list[str]:
    """The experiment's studies of these profiles with no tuned data."""
    tuned = {d.study.name for d in data}
    return [s.name for s in studies if s.name not in tuned and profile_of(s).name in profiles]
