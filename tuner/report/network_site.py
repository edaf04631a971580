"""The report of an experiment on a SUMO-network site (RESCO's cologne1, a four-leg
junction): every controller of the robustness stage on the held-out seeds at the
site's own demand, against the baseline (paired by seed) and against the network's
own program, with what tuning each cost, beside the site's reference figures.

The reference is `reference.toml` beside the site's net file, when there is one
(scenarios/networks/cologne1/reference.toml holds RESCO's recorded delays): delays
recorded elsewhere, perhaps on another simulator, so the report compares ratios to
each one's own program, and says which simulator each comes from.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from tuner.config import read_toml
from tuner.controllers import registry
from tuner.controllers.sumo_programs import actuated_with_max_greens, make_program
from tuner.errors import InputError
from tuner.experiment import SITE_DEMAND, Experiment
from tuner.report import plots
from tuner.report.csvfile import write_csv
from tuner.report.markdown import (
    DASH,
    Figure,
    ci,
    image,
    missing,
    num,
    p_value,
    seed_range,
    table,
)
from tuner.search.trials import best_trial, simulations_used
from tuner.simulation.approaches import approach_names
from tuner.simulation.measures import ApproachMeasures
from tuner.simulation.network import program_additional, site_signal, sumo_version
from tuner.simulation.outcome import Evaluation
from tuner.site.network_site import NetworkSite
from tuner.stages import comparison_tables, results, statistics
from tuner.stages.tuning import load_study
from tuner.vocabulary import SITE_SCENARIO

PROGRAM = registry.NETWORK_PROGRAM  # the network's own program
REFERENCE_FILE = "reference.toml"
MEASURES = ("delay_s", "stops", "queue_m")


@dataclass(frozen=True)
class Reference:
    """Delays recorded elsewhere for the same network: `delays_s` by controller
    label, `program` the label of the network's own program among them."""

    source: str
    simulator: str
    program: str
    delays_s: dict[str, float]

    @property
    def ratios(self) -> dict[str, float]:
        """Each delay over the program's."""
        return {label: d / self.delays_s[self.program] for label, d in self.delays_s.items()}


def _site_of(experiment: Experiment) -> NetworkSite:
    """The experiment's SUMO-network site (this report is only for one)."""
    assert isinstance(experiment.intersection, NetworkSite), "not on a SUMO-network site"
    return experiment.intersection


def read_reference(net_file: Path) -> Reference | None:
    """The reference beside `net_file`, or None."""
    path = net_file.parent / REFERENCE_FILE
    if not path.is_file():
        return None
    table = read_toml(path, "reference")
    table.allow(("source", "simulator", "program", "delay_s"))
    delays = table.table("delay_s")
    delays_s = {label: delays.number(label, gt=0) for label in delays.data}
    program = table.string("program", choices=delays_s)
    return Reference(table.string("source"), table.string("simulator"), program, delays_s)


def site_table(
    experiment: Experiment, runs: pd.DataFrame, storage: str | None = None
) -> pd.DataFrame:
    """One row per controller of the stage, best mean delay first: its parameters,
    n held-out seeds, each measure's mean and 95 % CI, delay saved against the
    baseline (s/veh, its CI, Holm-adjusted Wilcoxon p over the table), the ratio
    of its delay to the network's program's, and its study's tuning cost; `runs`
    are the stage's results (`results.load_results`)."""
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
    df = pd.DataFrame(rows)
    program = df.loc[df["controller"] == PROGRAM, "delay_s"]
    df["ratio_to_program"] = df["delay_s"] / program.iloc[0] if len(program) else float("nan")
    return df.sort_values("delay_s", kind="stable").reset_index(drop=True)


def perturbed_table(runs: pd.DataFrame) -> pd.DataFrame:
    """Under the +-perturbation of the two street groups: per scenario and
    controller, the mean delay, the delay saved against the baseline (s/veh, 95 %
    CI, % of the baseline's) and its Holm-adjusted p over this table, from the
    stage's `runs`. Empty without a perturbation."""
    runs = runs[(runs["street"] == "overall") & (runs["scenario"] != SITE_SCENARIO)]
    if runs.empty:
        return pd.DataFrame()
    league = comparison_tables.league_table(runs, ("delay_s",), baseline=registry.BASELINE)
    league["label"] = [registry.label(c) for c in league["controller"]]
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
        ]
    ]


def own_demand_runs(experiment: Experiment, controllers: list[str]) -> dict[str, list[Evaluation]]:
    """Each controller's run details (`Evaluation.to_dict`) on the held-out seeds at
    the site's own demand."""
    return {
        controller: [
            results.load_run(
                experiment, experiment.demands[0], SITE_SCENARIO, SITE_DEMAND, controller, seed
            )
            for seed in experiment.robustness.seeds
        ]
        for controller in controllers
    }


def phase_sheet(details: Mapping[str, Sequence[Evaluation]]) -> pd.DataFrame:
    """The timing each controller ran at the site's own demand, per green phase, over
    the held-out seeds' complete cycles: the cycle's mean length, the share of cycles
    that served the phase, its mean green when served, the share of those greens that
    maxed out, and the phase's mean queue (its longest lane's, m); `details` as
    `own_demand_runs` gives them."""
    rows = []
    for controller, runs in details.items():
        cycles = [c for run in runs for c in run.cycles if c.complete]
        for phase in runs[0].phases:
            served = [g for g in (c.green(phase) for c in cycles) if g.green_s > 0]
            rows.append(
                {
                    "controller": controller,
                    "label": registry.label(controller),
                    "phase": phase,
                    "cycles": len(cycles),
                    "cycle_s": _mean([c.length_s for c in cycles]),
                    "served_share": len(served) / len(cycles) if cycles else float("nan"),
                    "green_s": _mean([g.green_s for g in served]),
                    "max_out_share": _mean([g.max_out for g in served]),
                    "queue_m": sum(run.phases[phase].queue_m for run in runs) / len(runs),
                }
            )
    return pd.DataFrame(rows)


def approach_table(
    details: Mapping[str, Sequence[Evaluation]],
    names: Mapping[str, str],
    groups: Mapping[str, tuple[str, ...]],
) -> pd.DataFrame:
    """Per controller, approach (an incoming edge) and movement ("all": the whole
    approach), over the held-out seeds at the site's own demand: the mean over seeds
    of the vehicles per run and of their mean delay and stops, and the approach's
    mean queue (its longest lane's, m); with each approach's street name and street
    group. A seed in which no vehicle made a movement leaves that movement's delay out
    of the mean. `details` as `own_demand_runs` gives them; empty for runs saved
    before tuner measured approaches."""
    if not all(run.approaches for runs in details.values() for run in runs):
        return pd.DataFrame()
    group_of = {edge: group for group, edges in groups.items() for edge in edges}
    rows = []
    for controller, runs in details.items():
        for approach in runs[0].approaches:
            turns = dict.fromkeys(t for run in runs for t in run.movements.get(approach, {}))
            for movement in ["all", *turns]:
                cells = [
                    run.approaches[approach]
                    if movement == "all"
                    else run.movements.get(approach, {}).get(movement)
                    for run in runs
                ]
                seen = [c for c in cells if c and c.vehicles]
                rows.append(
                    {
                        "controller": controller,
                        "label": registry.label(controller),
                        "approach": approach,
                        "name": names.get(approach, ""),
                        "group": group_of.get(approach, ""),
                        "movement": movement or "ends here",
                        "vehicles": sum(c.vehicles for c in cells if c) / len(runs),
                        "delay_s": _mean_of(seen, "delay_s"),
                        "stops": _mean_of(seen, "stops"),
                        "queue_m": _mean_of(cells, "queue_m")
                        if movement == "all"
                        else float("nan"),
                    }
                )
    return pd.DataFrame(rows)


def _mean_of(cells: Sequence[ApproachMeasures | None], measure: str) -> float:
    values = [getattr(c, measure) for c in cells if c and getattr(c, measure) is not None]
    return sum(values) / len(values) if values else float("nan")


def _mean(values: Sequence[float]) -> float:
    return float(np.mean(values)) if values else float("nan")


def _tuning_cost(experiment: Experiment, controller: str, storage: str | None) -> dict[str, Any]:
    """trials, simulations and wall_s (first start to last end) of its study;
    NaN for an untuned controller."""
    study = next((s for s in experiment.studies if s.controller == controller), None)
    if study is None:
        return {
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
        "trials": len(trials),
        "simulations": simulations_used(optuna_study),
        "wall_s": (max(ends) - min(starts)).total_seconds() if ends else float("nan"),
        "train_delay_s": best.value if best else float("nan"),
    }


def write(experiment: Experiment, storage: str | None, out: Path) -> None:
    """report.md, site_results.csv and site_delays.png in `out`."""
    site = _site_of(experiment)
    runs = results.load_results(experiment)
    df = site_table(experiment, runs, storage)
    if df.empty:
        raise InputError(
            f"no robustness results for {experiment.name}: run `tuner robustness "
            f"{experiment.path.name}`"
        )
    reference = read_reference(site.net_file)
    write_csv(df, out / "site_results.csv")
    perturbed = perturbed_table(runs)
    sumo = sumo_version().split()[-1]  # "1.28.0"
    if not perturbed.empty:
        write_csv(perturbed, out / "site_perturbed.csv")
    name = experiment.intersection_file.stem
    figure = Figure(
        "site_delays.png",
        f"{name}: each controller's mean delay on the held-out "
        "seeds with its 95 % CI (left), and its ratio to the network's own program "
        "beside the reference's ratios (right).",
    )
    ratios = dict(zip(df["label"], df["ratio_to_program"], strict=True))
    plots.site_delays(
        df[["label", "delay_s", "delay_s_ci_low", "delay_s_ci_high"]],
        ratios,
        reference.ratios if reference else {},
        (f"SUMO {sumo}", reference.simulator if reference else ""),
        out / figure.file,
    )
    lines = _markdown(experiment, df, reference, figure, sumo)
    lines += _perturbed_markdown(experiment, perturbed, list(df["controller"]))
    details = own_demand_runs(experiment, list(df["controller"]))
    sheet = phase_sheet(details)
    write_csv(sheet, out / "site_phases.csv")
    lines += _sheet_markdown(sheet)
    by_approach = approach_table(details, approach_names(site), site.groups)
    if not by_approach.empty:
        write_csv(by_approach, out / "site_approaches.csv")
        lines += _approach_markdown(by_approach)
    lines += _programs_markdown(write_programs(experiment, df, out))
    (out / "report.md").write_text("\n".join(lines) + "\n")


def _perturbed_markdown(
    experiment: Experiment, perturbed: pd.DataFrame, order: list[str]
) -> list[str]:
    """The perturbation's table, its controllers in `order` (the main table's)."""
    if perturbed.empty:
        return []
    major, minor = _site_of(experiment).groups
    scenarios = perturbed.drop_duplicates("scenario")
    headers = ["controller"] + [
        f"{major} {(r.major_scale - 1) * 100:+.0f} %, {minor} {(r.minor_scale - 1) * 100:+.0f} %"
        for r in scenarios.itertuples()
    ]
    rows = []
    for controller in order:
        mine = perturbed[perturbed["controller"] == controller]
        cells = []
        for scenario in scenarios["scenario"]:
            r = mine[mine["scenario"] == scenario].iloc[0]
            mark = (
                ""
                if r["controller"] == registry.BASELINE
                else (
                    f" ({num(r['improvement_pct'], 1, signed=True)} %"
                    + ("*" if r["p_holm"] < statistics.ALPHA else "")
                    + ")"
                )
            )
            cells.append(num(r["mean"]) + mark)
        rows.append([registry.label(controller), *cells])
    n = int(perturbed["n"].max())
    p = experiment.robustness.perturbation
    percent = p * 100
    return [
        f"## Under +-{percent:.0f} % demand per street group",
        "",
        f"Each street group's vehicles resampled with the run's seed (scaled by {1 + p:g}, a "
        f"group's vehicle gains a copy with probability {p:g}; by {1 - p:g}, it is dropped "
        f"with probability {p:g}: `tuner.simulation.site_demand`), {n} held-out seeds per "
        "cell. Mean delay (s/veh), "
        f"and in brackets how much less than {registry.label(registry.BASELINE)}'s, * where "
        "significant (Holm-adjusted exact Wilcoxon, 5 %).",
        "",
        table(headers, rows),
        "",
    ]


def _markdown(
    experiment: Experiment, df: pd.DataFrame, reference: Reference | None, figure: Figure, sumo: str
) -> list[str]:
    site = _site_of(experiment)
    name = experiment.intersection_file.stem
    seeds = list(experiment.robustness.seeds)
    training = list(experiment.studies[0].training_seeds) if experiment.studies else []
    lines = [
        f"# {name}: tuned signal control on held-out seeds",
        "",
        f"Traffic light `{site.tls_id}` of `{site.net_file.name}`, "
        f"{len(site.timing.min_green_s)} green phases, {site.begin_s:g}-{site.end_s:g} s "
        f"at the site's own demand, SUMO {sumo}. Each tuned controller is its "
        f"study's best trial on training {seed_range(training)}; every controller runs on "
        f"held-out {seed_range(seeds)}, paired by seed. Delay is tripinfo timeLoss + "
        "departDelay over every vehicle, unfinished and never-inserted ones included "
        "(RESCO's definition).",
        "",
        "## Held-out results",
        "",
    ]
    headers = [
        "controller",
        "parameters",
        "delay (s/veh) [95 % CI]",
        "stops/veh",
        "queue (m)",
        "of the program's delay",
        f"saved against {registry.label(registry.BASELINE)} (s/veh) [95 % CI]",
        "p (Holm)",
        "tuning: trials, simulations, wall (min)",
        "training delay (s/veh)",
    ]
    rows = []
    for r in df.to_dict("records"):
        baseline = r["controller"] == registry.BASELINE
        cost = (
            "untuned"
            if r["trials"] is None or pd.isna(r["trials"])
            else f"{int(r['trials'])}, {int(r['simulations'])}, {num(r['wall_s'] / 60, 1)}"
        )
        rows.append(
            [
                r["label"],
                _params(r["params"]),
                f"{num(r['delay_s'])} {ci(r['delay_s_ci_low'], r['delay_s_ci_high'])}",
                num(r["stops"]),
                num(r["queue_m"], 1),
                num(r["ratio_to_program"], 3),
                "the baseline"
                if baseline
                else f"{num(r['saved_s'], 2, signed=True)} "
                f"{ci(r['saved_ci_low'], r['saved_ci_high'])}",
                "" if baseline else p_value(r["p_holm"]),
                cost,
                num(r["train_delay_s"]),
            ]
        )
    lines += [table(headers, rows, "llrrrrrrrr"), *image(figure), ""]
    lines += [
        "p: exact Wilcoxon signed-rank test of the paired differences, Holm-adjusted over "
        "every test of the table's three measures (delay, stops, queue).",
        "",
    ]
    if reference is not None:
        program = df.loc[df["controller"] == PROGRAM, "delay_s"]
        here = f"{num(program.iloc[0])} s/veh here" if len(program) else "not run here"
        lines += [
            "## The reference",
            "",
            f"{reference.source}, on {reference.simulator}. The network's own program "
            f"scores {num(reference.delays_s[reference.program])} s/veh there and {here} "
            f"(SUMO {sumo}): the simulators differ, so compare ratios to each "
            "one's own program, and loosely.",
            "",
        ]
        ref_rows = [
            [label, num(delay), num(reference.ratios[label], 3)]
            for label, delay in reference.delays_s.items()
        ]
        lines += [table(["controller", "delay (s/veh)", "of the program's delay"], ref_rows), ""]
    return lines


def write_programs(experiment: Experiment, df: pd.DataFrame, out: Path) -> list[str]:
    """For sumo-gui: an additional file per frozen controller that SUMO can run itself,
    `program-<controller>.add.xml`, the light's tlLogic with a programID of its own (the
    last program loaded is the one SUMO runs). SUMO's own programs as they ran;
    typical actuated control as SUMO's `actuated` type with its max greens as maxDur
    and its gap as max-gap (the differences: sumo_programs' docstring). Their names."""
    site = _site_of(experiment)
    signal = site_signal(site)
    written = []
    for r in df.to_dict("records"):
        controller, params = r["controller"], json.loads(r["params"])
        program_id = f"tuner-{controller}"
        sumo_program = registry.get(controller).sumo_program
        if sumo_program is not None:
            program = make_program(sumo_program, params, site.timing, program_id)
        elif controller == registry.BASELINE:
            program = actuated_with_max_greens(params, site.timing, program_id)
        else:
            continue
        name = f"program-{controller}.add.xml"
        (out / name).write_text(program_additional(program, signal))
        written.append(name)
    return written


def _sheet_markdown(sheet: pd.DataFrame) -> list[str]:
    rows = []
    for r in sheet.to_dict("records"):
        rows.append(
            [
                r["label"],
                r["phase"],
                num(r["cycle_s"], 1),
                _percent(r["served_share"]),
                num(r["green_s"], 1),
                _percent(r["max_out_share"]),
                num(r["queue_m"], 1),
            ]
        )
    return [
        "## Per-phase timing at the site's own demand",
        "",
        "Over the held-out seeds' complete cycles: each controller's mean cycle, how often "
        "it served each green phase, the phase's mean green when served and the share of "
        "those greens that reached their max green, and the phase's mean queue (its "
        "longest lane's). `site_phases.csv` holds it.",
        "",
        table(
            ["controller", "phase", "cycle (s)", "served", "green (s)", "maxed out", "queue (m)"],
            rows,
        ),
        "",
    ]


def _approach_markdown(by_approach: pd.DataFrame) -> list[str]:
    """Delay per approach and movement, a column per controller (the main table's order)."""
    controllers = list(dict.fromkeys(by_approach["controller"]))
    first = by_approach[by_approach["controller"] == controllers[0]]
    rows = []
    for r in first.to_dict("records"):
        mine = by_approach[
            (by_approach["approach"] == r["approach"]) & (by_approach["movement"] == r["movement"])
        ]
        delays = mine.set_index("controller")["delay_s"]
        whole = r["movement"] == "all"
        where = (
            (
                f"`{r['approach']}`"
                + (f" ({r['name']})" if r["name"] else "")
                + (f", {r['group']}" if r["group"] else "")
            )
            if whole
            else ""
        )
        rows.append(
            [
                where,
                r["movement"],
                num(r["vehicles"], 1),
                *(num(delays.get(c, float("nan"))) for c in controllers),
            ]
        )
    labels = [registry.label(c) for c in controllers]
    return [
        "## Per approach and movement at the site's own demand",
        "",
        "Mean delay (s/veh) of the vehicles that came in on each approach (an incoming "
        "edge of the light, with its street name and street group), in all and per "
        "movement, over the held-out seeds; vehicles per run beside. A vehicle's approach "
        "and movement are read from its route (`tuner.simulation.approaches`). "
        "`site_approaches.csv` holds the stops and each approach's queue too.",
        "",
        table(["approach", "movement", "vehicles", *labels], rows, "ll" + "r" * (1 + len(labels))),
        "",
    ]


def _percent(share: float) -> str:
    """A share as a whole percentage, a dash where there is none."""
    return DASH if missing(share) else f"{share * 100:.0f} %"


def _programs_markdown(files: list[str]) -> list[str]:
    if not files:
        return []
    return [
        "## The tuned programs for sumo-gui",
        "",
        "Each file holds the light's program as SUMO runs it itself; open the network "
        "with it (`sumo-gui -n NET -r ROUTES -a FILE`). "
        + ", ".join(f"`{name}`" for name in files)
        + ". Typical actuated control is "
        "written as SUMO's `actuated` type, its max greens as maxDur and its gap as "
        "max-gap, and behaves differently from tuner's: SUMO counts the max green from "
        "the start of the green, not from the conflicting call, does not rest in green, "
        "and places its own loops upstream of the stop line "
        "(`tuner/controllers/sumo_programs.py`).",
        "",
    ]


def _params(params_json: str) -> str:
    params = json.loads(params_json)
    return ", ".join(f"{k} {v:g}" for k, v in params.items()) or "none"
