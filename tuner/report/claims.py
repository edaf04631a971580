"""The paper's claims, each checked against our numbers.

Each claim is a small function of the report's tables (`Evidence`) returning a
`Claim`: the paper's words with its numbers (the template and the numbers both
from tuner.report.paper_values, or the profiles' [paper_optimum] for its Table 4), the
verdict here, and our numbers. A verdict compares our result with the paper's
side wherever the paper gives one, so a different paper value gives a different
verdict; None means the experiment cannot test the claim, or its seeds cannot.

Claims over tests say only what the tests show: a difference counts where its
Holm-adjusted Wilcoxon p < ALPHA (tuner.stages.statistics); a claim of no
difference holds where an equivalence test (TOST, margin
pv.EQUIVALENCE_MARGIN_PCT) shows it, fails where the difference is shown beyond
the margin, and is not testable with these seeds otherwise (an interval wider
than the margin's band, or across its edge). A claim over several cases needs
every case shown, each at ALPHA (an intersection-union test, no adjustment
needed), and fails when one case is shown beyond the margin.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import pandas as pd

from tuner.controllers import registry
from tuner.report import paper_values as pv
from tuner.report.labels import SHORT, paper_key
from tuner.report.markdown import num
from tuner.stages.statistics import ALPHA, Equivalence

VERDICTS: dict[bool | None, str] = {True: "**holds**", False: "**does not hold**"}


@dataclass(frozen=True)
class Claim:
    text: str  # the paper's claim, with the paper's numbers
    verdict: bool | None  # holds, does not hold, or None: not testable
    numbers: str  # ours
    untestable: str = "here"  # when None: "here" (nothing here tests it), "with 4 seeds"

    @property
    def verdict_text(self) -> str:
        return VERDICTS.get(self.verdict, f"**not testable {self.untestable}**")


@dataclass(frozen=True)
class Evidence:
    """The tables the claims are checked on (tuner.report.tables)."""

    scenario_tables: Mapping[str, pd.DataFrame]  # arrivals -> Table 5 or 6
    table8: pd.DataFrame
    table4: pd.DataFrame
    vs_paper: pd.DataFrame
    max_outs: pd.DataFrame
    peaks_m: Mapping[str, float]  # paper scenario -> highest 5-minute minor queue, typical
    # the paper's Table 4: profile1-3 -> controller -> parameters
    paper_params: Mapping[str, Mapping[str, Mapping[str, float]]]
    table3: pd.DataFrame | None = None  # None: no estimator experiment
    sweep: pd.DataFrame = field(default_factory=pd.DataFrame)


def _say(key: str, **paper: object) -> str:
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
    return Claim(
        _say("abstract", arrivals=arrivals, **paper),
        ok,
        f"ours {num(ours[0], 1)} %, {num(ours[1], 1)} %, {num(ours[2], 1)} % (Table 8)",
    )


def _seeds(n: int) -> str:
    return f"with {n} seed{'s' if n != 1 else ''}"


def all_better(ev: Evidence) -> Claim | None:
    """Holds when QL-B is significantly better (Holm) in every scenario-measure pair,
    fails when it is significantly worse in one; the sign count is shown beside."""
    if not ev.scenario_tables:
        return None
    total = better = worse = lower = 0
    for table in ev.scenario_tables.values():
        for measure in pv.MEASURES:
            imp = table[f"{SHORT[measure]}_imp_pct"]
            significant = table[f"{SHORT[measure]}_p_holm"] < ALPHA
            total += len(imp)
            better += int((significant & (imp > 0)).sum())
            worse += int((significant & (imp < 0)).sum())
            lower += int((imp > 0).sum())
    paper = [
        imp
        for arrivals, table in ev.scenario_tables.items()
        for key in table["paper_scenario"]
        if key in pv.TABLES_BY_ARRIVALS[arrivals]
        for _, _, imp in pv.TABLES_BY_ARRIVALS[arrivals][key]
    ]
    text = _say(
        "all_better",
        not_better=sum(i <= 0 for i in paper),
        pairs=len(paper),
        worse=sum(i < 0 for i in paper),
    )
    verdict = True if better == total else False if worse else None
    n = min(int(t["n"].min()) for t in ev.scenario_tables.values())
    return Claim(
        text,
        verdict,
        f"QL-B is significantly better (Holm-adjusted p < {ALPHA:g}) in "
        f"{better} of {total} scenario-measure pairs and significantly worse in "
        f"{worse}; its mean is lower in {lower} of {total}",
        _seeds(n),
    )


def _demand_words(scenario: str) -> str:
    """The paper's demand change in words: "+20 % on both streets", "major +20 %, minor -20 %"."""
    major, minor = (c.replace("%", " %") for c in pv.DEMAND_CHANGES[int(scenario[-1])])
    return f"{major} on both streets" if major == minor else f"major {major}, minor {minor}"


def largest(ev: Evidence, arrivals: str = "random") -> Claim:
    """The largest delay improvement is in the paper's scenario of its largest."""
    paper_table = pv.TABLES_BY_ARRIVALS[arrivals]
    top_key = max(paper_table, key=lambda k: paper_table[k][0][2])
    text = _say(
        "largest",
        scenario=top_key,
        demand=_demand_words(top_key),
        arrivals=arrivals,
        delay_pct=paper_table[top_key][0][2],
    )
    table = ev.scenario_tables.get(arrivals)
    if table is None or len(table) < 2 or not (table["paper_scenario"] == top_key).any():
        return Claim(
            text, None, f"needs scenario {top_key} and other scenarios with {arrivals} arrivals"
        )
    if not table["delay_imp_pct"].notna().any():
        return Claim(
            text, None, "– (no delay improvement is defined: typical control's mean delay is 0)"
        )
    top = table.loc[table["delay_imp_pct"].idxmax()]
    return Claim(
        text,
        bool(top["paper_scenario"] == top_key),
        f"ours is largest in {top['scenario']} ({num(top['delay_imp_pct'], 1)} %)",
    )


def minor_street(ev: Evidence) -> Claim | None:
    """The delay savings are larger on the minor street, as in Table 8."""
    if ev.table8.empty:
        return None
    delay = ev.table8.iloc[0]
    paper = {
        f"{a}_{s}": pv.TABLE8_AVERAGE[a]["delay_s"][s]
        for a in pv.ARRIVAL_TYPES
        for s in ("major", "minor")
    }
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
    return Claim(
        _say("platoon_smaller", **paper),
        bool((p < r) == (paper["platoon"] < paper["random"])),
        f"ours: delay {num(r, 1)} % random, {num(p, 1)} % platoon",
    )


def _case(eq: Equivalence, lower_only: bool = False) -> bool | None:
    """One case of a claim of no difference: shown within the margin (True), shown
    beyond it (False), or neither with these seeds (None: the interval is wider than
    the margin's band, or reaches across its edge). `lower_only`: only that the
    difference is not below -margin (the lower of TOST's two tests)."""
    if eq.not_below if lower_only else eq.equivalent:
        return True
    return False if (eq.below if lower_only else eq.different) else None


def _all_shown(cases: list[bool | None]) -> bool | None:
    if all(c is True for c in cases):
        return True
    return False if any(c is False for c in cases) else None


def _tally(cases: list[bool | None], eqs: list[Equivalence], of: str, unit: str) -> str:
    wide = sum(c is None and not e.testable for c, e in zip(cases, eqs))
    text = (
        f"shown within the margin in {sum(c is True for c in cases)} of {len(cases)} {of}, "
        f"beyond it in {sum(c is False for c in cases)}, neither in "
        f"{sum(c is None for c in cases)} ({wide} with intervals wider than the margin's "
        "band)"
    )
    widths = [e.ci_high - e.ci_low for e in eqs if not math.isnan(e.ci_low)]
    if not widths:
        return text + "; no intervals: fewer than 2 seeds"
    margins = [e.margin for e in eqs]
    return (
        text + f"; 90 % intervals {min(widths):.2f}-{max(widths):.2f} {unit} wide, margins "
        f"+-{min(margins):.2f}-{max(margins):.2f} {unit}"
    )


def _vs_paper_cases(vs: pd.DataFrame) -> tuple[list[bool | None], list[Equivalence]]:
    """Tuned minus paper, each study: the paper's no worse than the tuned optimum by
    more than the margin (`_case` with lower_only)."""
    eqs = [Equivalence(r.margin_s, r.eq_ci_low, r.eq_ci_high, r.tost_p) for r in vs.itertuples()]
    return [_case(e, lower_only=True) for e in eqs], eqs


def optimum(ev: Evidence) -> Claim | None:
    """No tuned optimum beats the paper's Table 4 by more than the margin at base
    demand: shown study by study by the lower one-sided test of TOST (the tuned
    optimum doing worse does not contradict the paper's)."""
    vs = ev.vs_paper
    if vs.empty:
        return None
    cases, eqs = _vs_paper_cases(vs)
    better = int((vs["diff_mean"] < 0).sum())
    return Claim(
        _say("optimum", margin_pct=pv.EQUIVALENCE_MARGIN_PCT),
        _all_shown(cases),
        _tally(cases, eqs, "studies", "s/veh") + f"; the tuned optimum's mean is lower "
        f"in {better} of {len(vs)}",
        _seeds(int(vs["n"].min())),
    )


def _tuned(ev: Evidence) -> pd.DataFrame:
    return ev.table4[ev.table4["source"] == "tuned"] if len(ev.table4) else ev.table4


def _winners(tuned: pd.DataFrame) -> str:
    """ "the winners of 12-trial studies", or "the tuned winners" without trial counts."""
    trials = sorted({int(t) for t in tuned["trials"].dropna()}) if "trials" in tuned else []
    if not trials:
        return "the tuned winners"
    return f"the winners of {'/'.join(str(t) for t in trials)}-trial studies"


def beta_same(ev: Evidence) -> Claim | None:
    """Judged on held-out ties, not on the tuned winners' betas (which 12-trial
    studies do not identify): the paper's parameters, one beta for every profile,
    shown no worse than each profile's tuned QL-B. Where they are not, their LBs
    differ too, so that is not testable here."""
    challenger = registry.CHALLENGER
    paper = sorted(
        {float(p[challenger]["beta"]) for p in ev.paper_params.values() if challenger in p}
    )
    vs = ev.vs_paper
    vs = vs[vs["controller"] == challenger] if len(vs) else vs
    if not paper or vs.empty:
        return None
    text = _say(
        "beta_same", beta=", ".join(f"{b:g}" for b in paper), margin_pct=pv.EQUIVALENCE_MARGIN_PCT
    )
    tuned = _tuned(ev)
    betas = tuned[tuned["controller"] == challenger]
    winners = (
        f"; beta of {_winners(betas)}: "
        + ", ".join(f"{r.profile} {r.beta:.2f}" for r in betas.itertuples())
        if len(betas)
        else ""
    )
    if len(paper) > 1:
        return Claim(text, None, "the paper's own Table 4 gives several betas" + winners)
    cases, eqs = _vs_paper_cases(vs)
    numbers = _tally(cases, eqs, "profiles", "s/veh") + winners
    verdict = _all_shown(cases)
    if verdict is False:
        return Claim(
            text,
            None,
            numbers + "; where the tuned parameters do better, the "
            "paper's LB1 and LB2 differ from them too, so beta need not be why: needs "
            "held-out runs of each profile's tuned LBs with beta "
            f"{paper[0]:g}",
        )
    return Claim(text, verdict, numbers, _seeds(int(vs["n"].min())))


def _gap_s(typical: Mapping[str, float], ql: Mapping[str, float]) -> float:
    return max(abs(typical["gmax1"] - ql["lb1"]), abs(typical["gmax2"] - ql["lb2"]))


def gmax_close_lb(ev: Evidence) -> Claim | None:
    """Not the tuned winners' values (12-trial studies do not identify them) but
    whether typical control with QL-B's LBs as max greens ties with its tuned max
    greens on held-out seeds: the stage makes no such runs, so not testable here."""
    baseline, challenger = registry.PAPER_CONTROLLERS
    paper = [
        _gap_s(p[baseline], p[challenger])
        for p in ev.paper_params.values()
        if baseline in p and challenger in p
    ]
    tuned = _tuned(ev)
    pairs = []
    for profile in ev.paper_params:
        typ = tuned[(tuned["profile"] == profile) & (tuned["controller"] == baseline)]
        ql = tuned[(tuned["profile"] == profile) & (tuned["controller"] == challenger)]
        if len(typ) and len(ql):
            pairs.append((profile, typ.iloc[0], ql.iloc[0]))
    if not pairs or not paper:
        return None
    values = "; ".join(
        f"{p}: gmax1 {t['gmax1']:.0f} / LB1 {q['lb1']:.0f}, gmax2 "
        f"{t['gmax2']:.0f} / LB2 {q['lb2']:.0f}"
        for p, t, q in pairs
    )
    winners = _winners(tuned[tuned["profile"].isin([p for p, _, _ in pairs])])
    return Claim(
        _say("gmax_close_lb", gap_s=max(paper)),
        None,
        "needs held-out runs of typical control with QL-B's LB1, LB2 as max greens, "
        f"which the stage does not make; {winners}, which the data do not identify: "
        f"{values}",
    )


def max_outs_minor(ev: Evidence, key: str = "1-1") -> Claim | None:
    """Typical control maxes out mostly on the minor street, as the paper counts."""
    mo = ev.max_outs
    if mo.empty:
        return None
    quoted = {
        f"{a}_{s}": pv.TEXT_MAX_OUTS[(key, a)][s]
        for a in pv.ARRIVAL_TYPES
        for s in ("major", "minor")
    }
    bits, oks = [], []
    for arrivals in pv.ARRIVAL_TYPES:
        keys = [paper_key(p, s) for p, s in zip(mo["profile"], mo["scenario"])]
        sub = mo[(mo["arrivals"] == arrivals).to_numpy() & (pd.Series(keys) == key).to_numpy()]
        by_street = {r["street"]: r[registry.BASELINE] for r in sub.to_dict("records")}
        if {"major", "minor"} <= set(by_street):
            paper_minor = quoted[f"{arrivals}_minor"] > quoted[f"{arrivals}_major"]
            oks.append((by_street["minor"] > by_street["major"]) == paper_minor)
            bits.append(
                f"{arrivals}: major {by_street['major']:.1f}, minor {by_street['minor']:.1f}"
            )
    if not oks:
        return None
    return Claim(
        _say("max_outs_minor", scenario=key, **quoted),
        all(oks),
        "mean max-outs per run under typical control, " + "; ".join(bits),
    )


def queue_growth(ev: Evidence, large: str = "1-1", small: str = "3-1") -> Claim | None:
    """Figs. 7-8: the minor queue under typical control is far larger in 1-1."""
    if not ev.peaks_m:
        return None
    paper = pv.TEXT_TYPICAL_MINOR_QUEUE_M
    text = _say(
        "queue_growth", large=large, small=small, large_m=paper[large], small_m=paper[small]
    )
    if not {large, small} <= set(ev.peaks_m):
        return Claim(text, None, "needs platoon results for both scenarios")
    big, little = ev.peaks_m[large], ev.peaks_m[small]
    return Claim(
        text,
        bool((big >= 2 * little) == (paper[large] >= 2 * paper[small])),
        f"highest 5-minute mean queue, platoon arrivals: {big:.0f} m in {large}, "
        f"{little:.0f} m in {small}",
    )


def _paper_best_estimator(rho: float) -> str:
    """The estimator of lowest RMSE in the paper's Table 3 at this rho (over all its
    rows for a rho it does not have)."""
    row = pv.table3_row(rho)
    rows = [row] if row else pv.table3_rows()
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
        Claim(
            best_text,
            all(b == p for b, p in zip(best, papers)),
            "lowest RMSE: " + ", ".join(f"rho {r:g} {b}" for r, b in zip(ours["rho"], best)),
        ),
        Claim(
            _say("est2_rmse", low=min(paper_pct), high=max(paper_pct)),
            bool(pct.round().max() <= max(paper_pct)),
            f"ours {pct.min():.0f} % to {pct.max():.0f} % (rho {ours['rho'].min():g} ... "
            f"{ours['rho'].max():g})",
        ),
    ]


def cv_ignorable(ev: Evidence) -> Claim:
    """From the paper's rate on, QL-B's delay from CV estimates is shown within the
    margin of its delay from true queues (TOST), in every case of the sweep."""
    p_min = pv.CV_IGNORABLE_PENETRATION
    text = _say("cv_ignorable", p_pct=p_min * 100, margin_pct=pv.EQUIVALENCE_MARGIN_PCT)
    table = ev.sweep
    if table.empty:
        return Claim(text, None, "needs the penetration sweep (robustness.penetration_rates)")
    high = table[(table["estimator"] != "true") & (table["penetration"] >= p_min)]
    high = high.dropna(subset=["delay_loss", "delay_loss_eq_ci_low"])
    if high.empty:
        return Claim(text, None, f"needs sweep rates p >= {p_min:g} and at least 2 seeds")
    eqs = [
        Equivalence(
            r.delay_loss_margin,
            r.delay_loss_eq_ci_low,
            r.delay_loss_eq_ci_high,
            r.delay_loss_tost_p,
        )
        for r in high.itertuples()
    ]
    cases = [_case(e) for e in eqs]
    top = high.loc[high["delay_loss"].idxmax()]
    return Claim(
        text,
        _all_shown(cases),
        "delay, QL-B from estimates minus from true queues: "
        + _tally(cases, eqs, "scenario x arrivals x p cases", "s/veh")
        + f"; largest mean loss {num(top['delay_loss'], 2, True)} s/veh "
        f"({top['scenario']} {top['arrivals']}, {top['estimator']} at p = "
        f"{top['penetration']:g})",
        _seeds(int(high["n"].min())),
    )


def check(ev: Evidence, estimation: bool) -> list[Claim]:
    """Every claim the experiment can speak to, in the paper's order; the
    estimator claims only when the experiment runs the estimator experiment."""
    found = [abstract(ev, a) for a in pv.ARRIVAL_TYPES]
    found += [
        all_better(ev),
        largest(ev),
        minor_street(ev),
        platoon_smaller(ev),
        optimum(ev),
        beta_same(ev),
        gmax_close_lb(ev),
        max_outs_minor(ev),
        queue_growth(ev),
    ]
    if estimation:
        found += estimators(ev)
    found.append(cv_ignorable(ev))
    return [c for c in found if c is not None]
