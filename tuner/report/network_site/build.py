"""The network-site report's files: report.md, its CSV tables, its figure and the tuned
programs, in the report directory."""

from __future__ import annotations

from pathlib import Path

from tuner.errors import InputError
from tuner.experiment.file import Experiment
from tuner.report.csvfile import write_csv
from tuner.report.markdown import Figure
from tuner.report.network_site.details import approach_table, own_demand_runs, phase_sheet
from tuner.report.network_site.held_out import perturbed_table, site_of, site_table
from tuner.report.network_site.programs import write_programs
from tuner.report.network_site.reference import read_reference
from tuner.report.network_site.sections import (
    approach_markdown,
    markdown,
    perturbed_markdown,
    programs_markdown,
    sheet_markdown,
)
from tuner.report.plots import ranking
from tuner.simulation.approaches import approach_names
from tuner.simulation.network import sumo_version
from tuner.stages import results


def write(experiment: Experiment, storage: str | None, out: Path) -> None:
    """report.md, site_results.csv and site_delays.png in `out`."""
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
    lines += programs_markdown(write_programs(experiment, df, out))
    (out / "report.md").write_text("\n".join(lines) + "\n")
