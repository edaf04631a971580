"""The network-site report's files: report.md, its CSV tables, its figures (on a site of
several lights the network picture too) and the tuned programs, in the report
directory."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import pandas as pd

from tuner.controllers import registry
from tuner.errors import InputError
from tuner.experiment.file import Experiment
from tuner.report.csvfile import write_csv
from tuner.report.markdown import Figure
from tuner.report.network_site.details import approach_table, own_demand_runs, phase_sheet
from tuner.report.network_site.held_out import PROGRAM, perturbed_table, site_of, site_table
from tuner.report.network_site.lights import (
    best_tuned,
    edge_lines,
    light_positions,
    light_table,
)
from tuner.report.network_site.programs import write_programs
from tuner.report.network_site.reference import read_reference
from tuner.report.network_site.sections import (
    approach_markdown,
    lights_markdown,
    markdown,
    perturbed_markdown,
    programs_markdown,
    sheet_markdown,
)
from tuner.report.plots import network, ranking
from tuner.simulation.approaches import approach_names
from tuner.simulation.network import sumo_version
from tuner.simulation.outcome import Evaluation
from tuner.site.network_site import NetworkSite
from tuner.stages import results


def write(experiment: Experiment, storage: str | None, out: Path) -> None:
    """report.md, site_results.csv and site_delays.png in `out`, with the other tables'
    CSV files; on a site of several lights site_lights.csv and site_lights.png."""
    site = site_of(experiment)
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
    sumo = (results.simulated_on(experiment) or sumo_version()).split()[-1]  # "1.28.0"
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
    ranking.site_delays(
        df[["label", "delay_s", "delay_s_ci_low", "delay_s_ci_high"]],
        ratios,
        reference.ratios if reference else {},
        (f"SUMO {sumo}", reference.simulator if reference else ""),
        out / figure.file,
    )
    lines = markdown(experiment, df, reference, figure, sumo)
    lines += perturbed_markdown(experiment, perturbed, list(df["controller"]))
    details = own_demand_runs(experiment, list(df["controller"]))
    sheet = phase_sheet(details)
    write_csv(sheet, out / "site_phases.csv")
    lines += sheet_markdown(sheet)
    by_approach = approach_table(details, approach_names(site), site.groups)
    if not by_approach.empty:
        write_csv(by_approach, out / "site_approaches.csv")
        lines += approach_markdown(by_approach)
    if len(site.lights) > 1:
        lines += _lights(site, name, df, details, out)
    lines += programs_markdown(write_programs(experiment, df, out))
    (out / "report.md").write_text("\n".join(lines) + "\n")


def _lights(
    site: NetworkSite,
    name: str,
    df: pd.DataFrame,
    details: Mapping[str, Sequence[Evaluation]],
    out: Path,
) -> list[str]:
    """The per-light section: site_lights.csv, and the network picture site_lights.png
    of what the best tuned controller saves at each light against the network's own
    program (where one was tuned and the program ran)."""
    lights = light_table(details)
    if lights.empty:
        return []
    write_csv(lights, out / "site_lights.csv")
    best = best_tuned(df)
    picture = None
    if best is not None and lights["saved_s"].notna().any():
        mine = lights[lights["controller"] == best]
        at = light_positions(site.net_file, list(mine["light"]))
        points = mine.assign(
            x=[at[light][0] for light in mine["light"]], y=[at[light][1] for light in mine["light"]]
        )
        picture = Figure(
            "site_lights.png",
            f"{name}: the net's edges (grey) and each light tuner controls, coloured by the "
            f"delay {registry.label(best)}, the best tuned controller on the held-out seeds, "
            f"saves there against {registry.label(PROGRAM)} (s/veh of time lost on the "
            "light's incoming edges, the mean over the seeds; green: less delay, red: more, "
            "hollow: no vehicle measured).",
        )
        network.network_map(
            edge_lines(site.net_file),
            points[["light", "x", "y", "saved_s"]],
            f"delay saved against {registry.label(PROGRAM)} (s/veh)",
            out / picture.file,
        )
    controllers = list(dict.fromkeys(lights["controller"]))
    vehicles_of = PROGRAM if PROGRAM in controllers else controllers[0]
    return lights_markdown(lights, best, picture, vehicles_of)
