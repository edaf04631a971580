"""The network-site report's markdown: the header, the held-out results and the
reference, the perturbation's table, the phase sheet, the approach table, the per-light
table with the network picture and the tuned programs, each from what the other modules
computed."""

from __future__ import annotations

import json

import pandas as pd

from tuner.controllers import registry
from tuner.experiment.file import Experiment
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
from tuner.report.network_site.held_out import PROGRAM, site_of
from tuner.report.network_site.reference import Reference
from tuner.site.network_site import NetworkSite
from tuner.stages import statistics


def _lights(site: NetworkSite) -> str:
    """The lights tuner controls, in words."""
    if len(site.lights) == 1:
        light = site.lights[0]
        return f"Traffic light `{light.tls_id}` ({len(light.timing.min_green_s)} green phases)"
    phases = sum(len(light.timing.min_green_s) for light in site.lights)
    return f"{len(site.lights)} traffic lights ({phases} green phases)"


def markdown(
    experiment: Experiment, df: pd.DataFrame, reference: Reference | None, figure: Figure, sumo: str
) -> list[str]:
    """The header, the held-out results (`df`, `held_out.site_table`) with their figure,
    and the reference beside them when there is one."""
    site = site_of(experiment)
    name = experiment.intersection_file.stem
    seeds = list(experiment.robustness.seeds)
    training = list(experiment.studies[0].training_seeds) if experiment.studies else []
    lines = [
        f"# {name}: tuned signal control on held-out seeds",
        "",
        f"{_lights(site)} of `{site.net_file.name}`, {site.begin_s:g}-{site.end_s:g} s "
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
        "unfinished (% of vehicles): mean, worst seed",
        "tuning: dimensions, trials, simulations, wall (min)",
        "training delay (s/veh)",
    ]
    rows = []
    for r in df.to_dict("records"):
        baseline = r["controller"] == registry.BASELINE
        cost = (
            "untuned"
            if r["trials"] is None or pd.isna(r["trials"])
            else f"{int(r['dimensions'])}, {int(r['trials'])}, {int(r['simulations'])}, "
            f"{num(r['wall_s'] / 60, 1)}"
        )
        rows.append(
            [
                r["label"],
                params_cell(r["params"]),
                f"{num(r['delay_s'])} {ci(r['delay_s_ci_low'], r['delay_s_ci_high'])}",
                num(r["stops"]),
                num(r["queue_m"], 1),
                num(r["ratio_to_program"], 3),
                "the baseline"
                if baseline
                else f"{num(r['saved_s'], 2, signed=True)} "
                f"{ci(r['saved_ci_low'], r['saved_ci_high'])}",
                "" if baseline else p_value(r["p_holm"]),
                unfinished_cell(r["unfinished_pct"], r["worst_unfinished_pct"]),
                cost,
                num(r["train_delay_s"]),
            ]
        )
    lines += [table(headers, rows, "llrrrrrrrrr"), *image(figure), ""]
    lines += [
        "p: exact Wilcoxon signed-rank test of the paired differences, Holm-adjusted over "
        "every test of the table's three measures (delay, stops, queue). Unfinished: the "
        "vehicles still on the network or never inserted when the run ends, a share of "
        "all it demanded; a gridlock (teleporting is off) leaves it growing.",
        "",
    ]
    if reference is not None:
        program = df.loc[df["controller"] == PROGRAM, "delay_s"]
        here = f"{num(program.iloc[0])} s/veh here" if len(program) else "not run here"
        same = same_simulator(reference.simulator, sumo)
        differ = (
            "the same simulator, so compare seconds with seconds"
            if same
            else "the simulators differ, so compare ratios to each one's own program, and loosely"
        )
        there = (
            f"The network's own program scores {num(reference.delays_s[reference.program])} "
            f"s/veh there and {here} (SUMO {sumo}): {differ}."
            if reference.program is not None
            else f"It records no figure for the network's own program ({here}, SUMO {sumo}), "
            "so there are no ratios to compare: "
            + (
                "the same simulator."
                if same
                else "the simulators differ, so compare seconds loosely."
            )
        )
        lines += [
            "## The reference",
            "",
            f"{reference.source}, on {reference.simulator}. {there}",
            "",
        ]
        ratios = reference.ratios
        ref_rows = [
            [label, num(delay), num(ratios[label], 3) if ratios else "-"]
            for label, delay in reference.delays_s.items()
        ]
        lines += [table(["controller", "delay (s/veh)", "of the program's delay"], ref_rows), ""]
    return lines


def perturbed_markdown(
    experiment: Experiment, perturbed: pd.DataFrame, order: list[str]
) -> list[str]:
    """The perturbation's table, its controllers in `order` (the main table's)."""
    if perturbed.empty:
        return []
    major, minor = site_of(experiment).groups
    scenarios = perturbed.drop_duplicates("scenario")
    headers = ["controller"] + [
        f"{major} {(r.major_scale - 1) * 100:+.0f} %, {minor} {(r.minor_scale - 1) * 100:+.0f} %"
        for r in scenarios.itertuples()
    ]
    rows, unfinished_rows = [], []
    for controller in order:
        mine = perturbed[perturbed["controller"] == controller]
        cells, unfinished = [], []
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
            unfinished.append(unfinished_cell(r["unfinished_pct"], r["worst_unfinished_pct"]))
        rows.append([registry.label(controller), *cells])
        unfinished_rows.append([registry.label(controller), *unfinished])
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
        "Vehicles unfinished at the end (% of the demand: mean over seeds, worst seed), in "
        "the same cells:",
        "",
        table(headers, unfinished_rows),
        "",
    ]


def sheet_markdown(sheet: pd.DataFrame) -> list[str]:
    """The phase sheet (`details.phase_sheet`), a row per controller, light and phase
    (the light's column only on a site of several)."""
    several = bool(len(sheet)) and bool(sheet["light"].astype(bool).any())
    rows = []
    for r in sheet.to_dict("records"):
        rows.append(
            [
                r["label"],
                *([r["light"]] if several else []),
                r["phase"],
                num(r["cycle_s"], 1),
                _percent(r["served_share"]),
                num(r["green_s"], 1),
                _percent(r["max_out_share"]),
                num(r["queue_m"], 1),
            ]
        )
    headers = ["controller", *(["light"] if several else []), "phase", "cycle (s)", "served"]
    return [
        "## Per-phase timing at the site's own demand",
        "",
        "Over the held-out seeds' complete cycles: each controller's mean cycle"
        + (" at each light" if several else "")
        + ", how often it served each green phase, the phase's mean green when served and "
        "the share of those greens that reached their max green, and the phase's mean "
        "queue (its longest lane's). `site_phases.csv` holds it.",
        "",
        table([*headers, "green (s)", "maxed out", "queue (m)"], rows),
        "",
    ]


def approach_markdown(by_approach: pd.DataFrame) -> list[str]:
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


def lights_markdown(
    lights: pd.DataFrame, best: str | None, picture: Figure | None, vehicles_of: str
) -> list[str]:
    """The per-light table (`lights.light_table`), a row per light and a column per
    controller (their order in it), with the network picture of what `best` (the best
    tuned controller) saves at each light; vehicles per run are `vehicles_of`'s (a
    controller's)."""
    if lights.empty:
        return []
    controllers = list(dict.fromkeys(lights["controller"]))
    by_light = {
        light: rows.set_index("controller") for light, rows in lights.groupby("light", sort=False)
    }
    rows = []
    for light, mine in by_light.items():
        cells = []
        for controller in controllers:
            r = mine.loc[controller]
            saved = "" if missing(r["saved_s"]) else f" ({num(r['saved_s'], 2, signed=True)})"
            cells.append(num(r["delay_s"]) + ("" if controller == PROGRAM else saved))
        rows.append([f"`{light}`", num(mine.loc[vehicles_of, "vehicles"], 1), *cells])
    labels = [registry.label(c) for c in controllers]
    lines = [
        "## Per light at the site's own demand",
        "",
        "Each controller's delay at each light (s/veh): the time lost on the light's "
        "incoming edges per vehicle that left them (SUMO's edge data, `timeLoss` over "
        "`left`; it leaves out the wait before insertion and the time lost inside the "
        "junction), the mean over the held-out seeds, and in brackets how much less than "
        f"under {registry.label(PROGRAM)} (paired by seed). Vehicles: those that left the "
        f"light's incoming edges per run under {registry.label(vehicles_of)}. "
        "`site_lights.csv` holds each light's max-outs, mean queue and cycles too.",
        "",
        table(["light", "vehicles", *labels], rows, "l" + "r" * (1 + len(labels))),
        "",
    ]
    if picture is not None and best is not None:
        lines[-1:] = [*image(picture), ""]
    return lines


def same_simulator(reference_simulator: str, sumo: str) -> bool:
    """Whether the reference's simulator ("SUMO 1.9") is the SUMO of this run ("1.9.2")
    to the versions it names."""
    named = reference_simulator.split()[-1].split(".")
    return sumo.split(".")[: len(named)] == named


def unfinished_cell(mean_pct: float, worst_pct: float) -> str:
    """The demand left unfinished, mean and worst seed (%); a dash for runs saved
    before arrivals were counted."""
    if pd.isna(mean_pct):
        return DASH
    return f"{num(mean_pct, 1)}, {num(worst_pct, 1)}"


def _percent(share: float) -> str:
    """A share as a whole percentage, a dash where there is none."""
    return DASH if missing(share) else f"{share * 100:.0f} %"


def programs_markdown(files: list[str]) -> list[str]:
    """How to open the tuned programs' `files` in sumo-gui; nothing without any."""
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


def params_cell(params_json: str) -> str:
    """A results row's parameters as the table shows them: each name and value, or for
    parameters per light (`<light id>.<name>`) their count, the values being in
    site_results.csv's `params`."""
    params = json.loads(params_json)
    lights = {name.rpartition(".")[0] for name in params if "." in name}
    if lights:
        return f"{len(params)} values, per light at {len(lights)} lights (site_results.csv)"
    return ", ".join(f"{k} {v:g}" for k, v in params.items()) or "none"
