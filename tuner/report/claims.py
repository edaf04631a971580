"""The paper's claims, each checked against our numbers.

Each claim is a small function of the report's tables (`Evidence`) returning a
`Claim`: the paper's words with its numbers (the template and the numbers both
from tuner.report.paper_values, or the profiles' [paper_optimum] for its Table 4), the
verdict here, and our numbers. A verdict compares our result with the paper's
side wherever the paper gives one, so a different paper value gives a different
verdict; None means the experiment cannot test the claim.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import pandas as pd

from tuner.report import paper_values as pv
from tuner.report.labels import SHORT, paper_key
from tuner.report.markdown import num


@dataclass(frozen=True)
class Claim:
    text: str  # the paper's claim, with the paper's numbers
    verdict: bool | None  # holds, does not hold, or None: not testable here
    numbers: str  # ours


@dataclass(frozen=True)
class Evidence:
    """The tables the claims are checked on (tuner.report.tables)."""

    scenario_tables: Mapping[str, pd.DataFrame]  # arrivals -> Table 5 or 6
    table8: pd.DataFrame
    table4: pd.DataFrame
    vs_paper: pd.DataFrame
    max_outs: pd.DataFrame
    peaks_m: Mapping[str, float]  # paper scenario -> highest 5-minute minor queue, typical
    paper_params: Mapping[str, Mapping[str, dict]]  # the paper's Table 4: profile1-3 -> controller
    table3: pd.DataFrame | None = None  # None: no estimator experiment
    sweep: pd.DataFrame = field(default_factory=pd.DataFrame)


def _say(key: str, **paper) -> str:
    return pv.CLAIMS[key].format(**paper)


def abstract(ev: Evidence, arrivals: str) -> Claim | None:
    """QL-B improves every measure on average (Table 8, overall) in the paper's direction."""
    if ev.table8.empty:
        return None
    ours = [float(v) for v in ev.table8[f"{arrivals}_overall_pct"]]
    if any(math.isnan(v) for v in ours):
        return None
    paper = {m: pv.TABLE8_AVERAGE[arrivals][m]["overall"] for m in pv.MEASURES}
    ok = all((v > 0) == (p > 0) for v, p in zip(ours, paper.values()))
    return Claim(_say("abstract", arrivals=arrivals, **paper), ok,
                 f"ours {num(ours[0], 1)} %, {num(ours[1], 1)} %, {num(ours[2], 1)} % (Table 8)")


def all_better(ev: Evidence) -> Claim | None:
    if not ev.scenario_tables:
        return None
    total = worse = 0
    for table in ev.scenario_tables.values():
        for measure in pv.MEASURES:
            col = table[f"{SHORT[measure]}_imp_pct"]
            total, worse = total + len(col), worse + int((col <= 0).sum())
    paper = [imp for arrivals, table in ev.scenario_tables.items()
             for key in table["paper_scenario"] if key in pv.TABLES_BY_ARRIVALS[arrivals]
             for _, _, imp in pv.TABLES_BY_ARRIVALS[arrivals][key]]  # fmt: skip
    text = _say("all_better", not_better=sum(i <= 0 for i in paper), pairs=len(paper),
                worse=sum(i < 0 for i in paper))  # fmt: skip
    return Claim(text, worse == 0, f"QL-B is not better in {worse} of {total} scenario-measure "
                 "pairs")  # fmt: skip


def _demand_words(scenario: str) -> str:
    """The paper's demand change in words: "+20 % on both streets", "major +20 %, minor -20 %"."""
    major, minor = (c.replace("%", " %") for c in pv.DEMAND_CHANGES[int(scenario[-1])])
    return f"{major} on both streets" if major == minor else f"major {major}, minor {minor}"


def largest(ev: Evidence, arrivals: str = "random") -> Claim:
    """The largest delay improvement is in the paper's scenario of its largest."""
    paper_table = pv.TABLES_BY_ARRIVALS[arrivals]
    top_key = max(paper_table, key=lambda k: paper_table[k][0][2])
    text = _say("largest", scenario=top_key, demand=_demand_words(top_key), arrivals=arrivals,
                delay_pct=paper_table[top_key][0][2])  # fmt: skip
    table = ev.scenario_tables.get(arrivals)
    if table is None or len(table) < 2 or not (table["paper_scenario"] == top_key).any():
        return Claim(text, None, f"needs scenario {top_key} and other scenarios with {arrivals} "
                     "arrivals")  # fmt: skip
    if not table["delay_imp_pct"].notna().any():
        return Claim(text, None, "– (no delay improvement is defined: typical control's mean "
                     "delay is 0)")  # fmt: skip
    top = table.loc[table["delay_imp_pct"].idxmax()]
    return Claim(text, bool(top["paper_scenario"] == top_key),
                 f"ours is largest in {top['scenario']} ({num(top['delay_imp_pct'], 1)} %)")


def minor_street(ev: Evidence) -> Claim | None:
    """The delay savings are larger on the minor street, as in Table 8."""
    if ev.table8.empty:
        return None
    delay = ev.table8.iloc[0]
    paper = {f"{a}_{s}": pv.TABLE8_AVERAGE[a]["delay_s"][s] for a in pv.ARRIVAL_TYPES
             for s in ("major", "minor")}  # fmt: skip
    bits, oks = [], []
    for arrivals in pv.ARRIVAL_TYPES:
        major, minor = delay[f"{arrivals}_major_pct"], delay[f"{arrivals}_minor_pct"]
        if math.isnan(major) or math.isnan(minor):
            continue
        oks.append((minor > major) == (paper[f"{arrivals}_minor"] > paper[f"{arrivals}_major"]))
        bits.append(f"{arrivals}: major {num(major, 1)} %, minor {num(minor, 1)} %")
    if not oks:
        return None
    return Claim(_say("minor_street", **paper), all(oks), "; ".join(bits))


def platoon_smaller(ev: Evidence) -> Claim | None:
    if ev.table8.empty:
        return None
    r, p = ev.table8.iloc[0]["random_overall_pct"], ev.table8.iloc[0]["platoon_overall_pct"]
    if math.isnan(r) or math.isnan(p):
        return None
    paper = {a: pv.TABLE8_AVERAGE[a]["delay_s"]["overall"] for a in pv.ARRIVAL_TYPES}
    return Claim(_say("platoon_smaller", **paper), bool((p < r) == (paper["platoon"] <
                                                                      paper["random"])),
                 f"ours: delay {num(r, 1)} % random, {num(p, 1)} % platoon")  # fmt: skip


def optimum(ev: Evidence) -> Claim | None:
    """No tuned optimum beats the paper's Table 4 significantly at base demand."""
    vs = ev.vs_paper
    if vs.empty:
        return None
    better = vs["diff_mean"] < 0
    sig = better & (vs["ci_high"] < 0)
    worse_sig = (vs["diff_mean"] > 0) & (vs["ci_low"] > 0)
    return Claim(_say("optimum"), bool(not sig.any()),
                 f"our tuned optimum has lower held-out delay at base demand in "
                 f"{int(better.sum())} of {len(vs)} studies (CI excludes 0 in {int(sig.sum())}; "
                 f"the paper's is significantly better in {int(worse_sig.sum())})")  # fmt: skip


def beta_same(ev: Evidence) -> Claim | None:
    tuned = ev.table4[ev.table4["source"] == "tuned"] if len(ev.table4) else ev.table4
    betas = tuned.loc[tuned["controller"] == "ql", ["profile", "beta"]] if len(tuned) else tuned
    if len(betas) < 2:
        return None
    paper = sorted({float(p["ql"]["beta"]) for p in ev.paper_params.values() if "ql" in p})
    if not paper:
        return None
    values = betas["beta"].to_numpy(dtype=float)
    spread = (values.max() - values.min()) / values.mean() * 100
    return Claim(_say("beta_same", beta=", ".join(f"{b:g}" for b in paper)),
                 bool(spread < 10 and len(paper) == 1),
                 "ours: " + ", ".join(f"{p} {b:.2f}" for p, b in betas.itertuples(index=False))
                 + f" (spread {spread:.0f} % of the mean)")  # fmt: skip


def _gap_s(typical: Mapping, ql: Mapping) -> float:
    return max(abs(typical["gmax1"] - ql["lb1"]), abs(typical["gmax2"] - ql["lb2"]))


def gmax_close_lb(ev: Evidence) -> Claim | None:
    """Our gmax-LB gaps are no larger than the paper's largest."""
    paper = [_gap_s(p["typical"], p["ql"]) for p in ev.paper_params.values()
             if "typical" in p and "ql" in p]  # fmt: skip
    tuned = ev.table4[ev.table4["source"] == "tuned"] if len(ev.table4) else ev.table4
    pairs = []
    for profile in ev.paper_params:
        typ = tuned[(tuned["profile"] == profile) & (tuned["controller"] == "typical")]
        ql = tuned[(tuned["profile"] == profile) & (tuned["controller"] == "ql")]
        if len(typ) and len(ql):
            pairs.append((profile, typ.iloc[0], ql.iloc[0]))
    if not pairs or not paper:
        return None
    text = "; ".join(f"{p}: gmax1 {t['gmax1']:.0f} / LB1 {q['lb1']:.0f}, gmax2 "
                     f"{t['gmax2']:.0f} / LB2 {q['lb2']:.0f}" for p, t, q in pairs)  # fmt: skip
    ok = max(_gap_s(t, q) for _, t, q in pairs) <= max(paper)
    return Claim(_say("gmax_close_lb", gap_s=max(paper)), bool(ok), text)


def max_outs_minor(ev: Evidence, key: str = "1-1") -> Claim | None:
    """Typical control maxes out mostly on the minor street, as the paper counts."""
    mo = ev.max_outs
    if mo.empty:
        return None
    quoted = {f"{a}_{s}": pv.TEXT_MAX_OUTS[(key, a)][s] for a in pv.ARRIVAL_TYPES
              for s in ("major", "minor")}  # fmt: skip
    bits, oks = [], []
    for arrivals in pv.ARRIVAL_TYPES:
        keys = [paper_key(p, s) for p, s in zip(mo["profile"], mo["scenario"])]
        sub = mo[(mo["arrivals"] == arrivals).to_numpy() & (pd.Series(keys) == key).to_numpy()]
        by_street = {r.street: r.typical for r in sub.itertuples(index=False)}
        if {"major", "minor"} <= set(by_street):
            paper_minor = quoted[f"{arrivals}_minor"] > quoted[f"{arrivals}_major"]
            oks.append((by_street["minor"] > by_street["major"]) == paper_minor)
            bits.append(f"{arrivals}: major {by_street['major']:.1f}, minor "
                        f"{by_street['minor']:.1f}")  # fmt: skip
    if not oks:
        return None
    return Claim(_say("max_outs_minor", scenario=key, **quoted), all(oks),
                 "mean max-outs per run under typical control, " + "; ".join(bits))


def queue_growth(ev: Evidence, large: str = "1-1", small: str = "3-1") -> Claim | None:
    """Figs. 7-8: the minor queue under typical control is far larger in 1-1."""
    if not ev.peaks_m:
        return None
    paper = pv.TEXT_TYPICAL_MINOR_QUEUE_M
    text = _say("queue_growth", large=large, small=small, large_m=paper[large],
                small_m=paper[small])  # fmt: skip
    if not {large, small} <= set(ev.peaks_m):
        return Claim(text, None, "needs platoon results for both scenarios")
    big, little = ev.peaks_m[large], ev.peaks_m[small]
    return Claim(text, bool((big >= 2 * little) == (paper[large] >= 2 * paper[small])),
                 f"highest 5-minute mean queue, platoon arrivals: {big:.0f} m in {large}, "
                 f"{little:.0f} m in {small}")  # fmt: skip


def _paper_best_estimator(rho: float) -> str:
    """The estimator of lowest RMSE in the paper's Table 3 at this rho (over all its
    rows for a rho it does not have)."""
    row = pv.table3_row(rho)
    rows = [row] if row else [pv.table3_row(r) for r in pv.TABLE3_ESTIMATORS]
    return min(pv.ESTIMATORS, key=lambda e: sum(r[f"{e}_rmse_veh"] for r in rows))


def estimators(ev: Evidence) -> list[Claim]:
    """Table 3: the best estimator at each rho, and Est. 2's relative RMSE."""
    best_text = _say("est2_best", p_pct=pv.TABLE3_PENETRATION * 100)
    ours = ev.table3.dropna(subset=["true_mean_veh"]) if ev.table3 is not None else None
    if ours is None or ours.empty:
        return [Claim(best_text, None, "run `tuner estimation` first")]
    best = [min(pv.ESTIMATORS, key=lambda e: r[f"{e}_rmse_veh"]) for _, r in ours.iterrows()]
    papers = [_paper_best_estimator(rho) for rho in ours["rho"]]
    paper_pct = [r[3][pv.ESTIMATORS.index("est2")] for r in pv.TABLE3_ESTIMATORS.values()]
    pct = ours["est2_rmse_pct"]
    return [
        Claim(best_text, all(b == p for b, p in zip(best, papers)),
              "lowest RMSE: " + ", ".join(f"rho {r:g} {b}" for r, b in zip(ours["rho"], best))),
        Claim(_say("est2_rmse", low=min(paper_pct), high=max(paper_pct)),
              bool(pct.round().max() <= max(paper_pct)),
              f"ours {pct.min():.0f} % to {pct.max():.0f} % (rho {ours['rho'].min():g} ... "
              f"{ours['rho'].max():g})"),
    ]  # fmt: skip


def cv_ignorable(ev: Evidence) -> Claim:
    """From the paper's rate on, QL-B from CV estimates is not significantly worse."""
    p_min = pv.CV_IGNORABLE_PENETRATION
    text = _say("cv_ignorable", p_pct=p_min * 100)
    table = ev.sweep
    if table.empty:
        return Claim(text, None, "needs the penetration sweep (robustness.penetration_rates)")
    high = table[(table["estimator"] != "true") & (table["penetration"] >= p_min)]
    high = high.dropna(subset=["delay_loss", "delay_loss_ci_low"])
    if high.empty:
        return Claim(text, None, f"needs sweep rates p >= {p_min:g} and at least 2 seeds")
    worse = high[high["delay_loss_ci_low"] > 0]
    top = high.loc[high["delay_loss"].idxmax()]
    return Claim(text, worse.empty,
                 f"delay: significantly worse (95 % CI above 0) in {len(worse)} of {len(high)} "
                 f"scenario x arrivals x p cases; largest loss {num(top['delay_loss'], 2, True)} "
                 f"s/veh ({top['scenario']} {top['arrivals']}, {top['estimator']} at p = "
                 f"{top['penetration']:g})")  # fmt: skip


def check(ev: Evidence, estimation: bool) -> list[Claim]:
    """Every claim the experiment can speak to, in the paper's order; the
    estimator claims only when the experiment runs the estimator experiment."""
    found = [abstract(ev, a) for a in pv.ARRIVAL_TYPES]
    found += [all_better(ev), largest(ev), minor_street(ev), platoon_smaller(ev), optimum(ev),
              beta_same(ev), gmax_close_lb(ev), max_outs_minor(ev), queue_growth(ev)]
    if estimation:
        found += estimators(ev)
    found.append(cv_ignorable(ev))
    return [c for c in found if c is not None]
