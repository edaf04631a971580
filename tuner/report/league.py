"""The league: every controller of the experiment against typical actuated
control, per scenario and arrival type, on the held-out seeds (paired by seed).

Shown when the experiment runs a controller besides the paper's two.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from tuner.controllers import registry
from tuner.report import markdown as md
from tuner.report.labels import CONTROLLER_NAMES, SHORT, scenario_order
from tuner.report.plots import ranking
from tuner.site.demand import ARRIVALS
from tuner.stages import comparison_tables
from tuner.stages.statistics import ALPHA
from tuner.vocabulary import PAPER_MEASURES

FIGURE = "league.png"


def wanted(results: pd.DataFrame) -> bool:
    """True when the results hold a controller besides the paper's two."""
    return bool(set(results["controller"]) - set(registry.PAPER_CONTROLLERS))


def table(results: pd.DataFrame, source: str) -> pd.DataFrame:
    """`comparison_tables.league_table` of the stage's main parameters, street overall,
    rows by profile, scenario, arrivals, measure and rank."""
    df = results[(results["params_source"] == source) & (results["street"] == "overall")]
    df = df.drop(columns=["major_scale", "minor_scale", "params"], errors="ignore")
    league = comparison_tables.league_table(df, PAPER_MEASURES, baseline=registry.BASELINE)
    if league.empty:
        return league
    league["_order"] = league["scenario"].map(scenario_order)
    league["_arrivals"] = league["arrivals"].map({a: k for k, a in enumerate(ARRIVALS)})
    league = league.sort_values(
        ["profile", "_order", "_arrivals", "measure", "rank", "controller"]
    ).drop(columns="_arrivals")
    return league.drop(columns=["_order", "street", "params_source"], errors="ignore").reset_index(
        drop=True
    )


def standings(league: pd.DataFrame) -> pd.DataFrame:
    """Per arrival type and controller, over the scenarios, on delay: the mean
    rank, the scenarios where it is significantly better or worse than typical
    control (Holm-adjusted Wilcoxon p < ALPHA over the whole league, the sign of
    the mean difference saying which), those where its mean is lower (a sign
    count, beside), and the median % improvement."""
    delay = league[league["measure"] == "delay_s"]
    rows = []
    for (arrivals, controller), sub in delay.groupby(["arrivals", "controller"], sort=False):
        significant = sub["p_holm"] < ALPHA
        rows.append(
            {
                "arrivals": arrivals,
                "controller": controller,
                "scenarios": len(sub),
                "mean_rank": float(sub["rank"].mean()),
                "better": int((significant & (sub["diff_mean"] > 0)).sum()),
                "worse": int((significant & (sub["diff_mean"] < 0)).sum()),
                "lower": int((sub["diff_mean"] > 0).sum()),
                "median_improvement_pct": float(sub["improvement_pct"].median()),
            }
        )
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    out["_order"] = out["arrivals"].map({a: k for k, a in enumerate(ARRIVALS)})
    return out.sort_values(["_order", "mean_rank"]).drop(columns="_order").reset_index(drop=True)


def figure(league: pd.DataFrame, out: Path) -> md.Figure:
    points = league[(league["measure"] == "delay_s") & (league["controller"] != registry.BASELINE)]
    ranking.league(
        points[["arrivals", "scenario", "controller", "improvement_pct"]],
        CONTROLLER_NAMES,
        out / FIGURE,
    )
    return md.Figure(
        FIGURE,
        "Each controller's average delay against typical actuated "
        "control, one dot per scenario (held-out seeds, paired), the bar at the "
        "median; right of the dashed line is less delay.",
    )


def section(league: pd.DataFrame, ranking: pd.DataFrame, fig: md.Figure | None) -> str:
    tests = int(league["p_holm"].notna().sum())
    lines = [
        "## The league: every controller against typical actuated control",
        "",
        "Each controller ran with its tuned parameters (Webster's plan computed from the "
        "profile) on the same held-out seeds as typical actuated control, so every "
        "comparison is paired by seed. Improvement = (typical - controller) / typical; "
        f"better or worse means a Holm-adjusted Wilcoxon p < {ALPHA:g}, the whole league "
        f"(every controller, scenario, arrival type and measure: {tests} tests) one "
        'family, so that the chance of even one false "better" or '
        f'"worse" in it stays at or below {ALPHA:g}; lower: the mean is lower, whether '
        "significant or not. All rows: `league.csv`.",
        "",
    ]
    for arrivals, sub in ranking.groupby("arrivals", sort=False):
        lines += [
            f"**{arrivals.capitalize()} arrivals, delay over {sub['scenarios'].max()} scenarios**",
            "",
        ]
        rows = [
            [
                CONTROLLER_NAMES.get(r.controller, r.controller),
                md.num(r.mean_rank, 1),
                f"{r.better} / {r.worse} ({r.lower})",
                md.num(r.median_improvement_pct, 1, True),
                registry.CONTROLLERS[r.controller].rule
                if r.controller in registry.CONTROLLERS
                else "",
            ]
            for r in sub.itertuples()
        ]
        lines += [
            md.table(
                [
                    "Controller",
                    "Mean rank",
                    "Better / worse (lower)",
                    "Median improvement %",
                    "Rule",
                ],
                rows,
                "lrrrl",
            ),
            "",
        ]
    if fig is not None:
        lines += md.image(fig) + [""]
    for (profile, scenario, arrivals), sub in league.groupby(
        ["profile", "scenario", "arrivals"], sort=False
    ):
        lines += [
            f"<details><summary>Scenario {scenario} ({profile}), {arrivals} arrivals</summary>",
            "",
        ]
        wide = sub.set_index(["controller", "measure"])
        delay = sub[sub["measure"] == "delay_s"].sort_values("rank")
        rows = []
        for r in delay.itertuples():
            cells = [str(r.rank), CONTROLLER_NAMES.get(r.controller, r.controller)]
            for measure in PAPER_MEASURES:
                m = wide.loc[(r.controller, measure)]
                cells.append(f"{md.num(m['mean'])} {md.ci(m['ci_low'], m['ci_high'])}")
            cells += [
                f"{md.num(r.diff_mean, 2, True)} {md.ci(r.diff_ci_low, r.diff_ci_high)}",
                md.p_value(r.p_value),
                md.p_value(r.p_holm),
            ]
            rows.append(cells)
        headers = [
            "Rank",
            "Controller",
            *(SHORT[m] for m in PAPER_MEASURES),
            "delay saving vs typical",
            "p",
            "p (Holm)",
        ]
        lines += [md.table(headers, rows, "rlrrrrrr"), "", "</details>", ""]
    return "\n".join(lines)
