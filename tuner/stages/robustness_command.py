"""`tuner robustness`: the robustness stage's command line, its `--storage` and
`--cluster` options (which `tuner run` shares), and the summaries it prints: each
scenario's delay against the baseline, the penetration sweep's, or on a SUMO-network
site the league of every controller.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from tuner.controllers import registry
from tuner.experiment.file import Experiment
from tuner.experiment.root import add_root_argument
from tuner.paths import shown
from tuner.stages import results
from tuner.stages.robustness import run_robustness
from tuner.stages.robustness_plan import check_params_mode

if TYPE_CHECKING:
    import pandas as pd


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "robustness",
        help="score the frozen optima under perturbed demand, random and platoon arrivals",
        description="The paper's sensitivity analysis (section 4, Tables 5, 6, 8): freeze each "
        "controller's parameters and run every profile at base demand and the four "
        "perturbations of each street's demand by +-robustness.perturbation (the paper's 20 %, "
        "the default), for each arrival type and held-out seed, both controllers on the same "
        "seeds. With robustness.penetration_rates set, also the penetration sweep: QL-B from "
        "connected-vehicle queue estimates at each rate on robustness.sweep_scenarios. Results "
        "go to ROOT/results/<name>/robustness.db; an interrupted stage resumes.",
        epilog="examples:\n  tuner robustness studies/smoke.toml --params paper --jobs 2\n"
        "  tuner robustness studies/paper.toml            # tuned optima, all cores\n"
        "  tuner robustness studies/paper.toml --storage postgresql://tuner@db/tuner "
        "--cluster tcp://head:8786",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("experiment", type=Path, help="experiment file, e.g. studies/paper.toml")
    parser.add_argument(
        "--params",
        default="best",
        help="best: each study's best trial (default); paper: the paper's Table 4 optimum",
    )
    parser.add_argument("--seeds", type=int, help="use only the first N robustness seeds")
    parser.add_argument("--jobs", type=int, help="worker processes (default: all cores)")
    add_storage_argument(parser)
    add_cluster_argument(parser)
    add_root_argument(parser)
    parser.set_defaults(func=_command)


def add_storage_argument(parser: argparse.ArgumentParser) -> None:
    """`--storage URL`: where the studies of `--params best` were tuned."""
    parser.add_argument(
        "--storage",
        metavar="URL",
        help="the Optuna storage URL the studies were tuned in (default: "
        "sqlite:///ROOT/studies/<name>.db), e.g. postgresql://user:password@host/db",
    )


def add_cluster_argument(parser: argparse.ArgumentParser) -> None:
    """`--cluster ADDRESS`: the stage's runs on a Dask cluster instead of local processes."""
    parser.add_argument(
        "--cluster",
        metavar="ADDRESS",
        help="simulate on the workers of this Dask scheduler (e.g. tcp://HOST:8786; workers "
        "started with --nthreads 1) instead of local processes",
    )


def _command(args: argparse.Namespace) -> None:
    from tuner.experiment.file import load_experiment

    check_params_mode(args.params)
    experiment = load_experiment(args.experiment, args.root)
    summary = run_robustness(
        experiment, args.params, args.seeds, args.jobs, storage=args.storage, cluster=args.cluster
    )
    print(
        f"robustness {experiment.name}: {summary.planned} runs"
        + (f" ({summary.sweep_planned} of the penetration sweep)" if summary.sweep_planned else "")
        + f" ({summary.already_done} already "
        f"done, {summary.ran} run now"
        + (f" by {summary.simulated} simulations" if summary.simulated != summary.ran else "")
        + (f" on {summary.jobs} jobs in {summary.wall_s:.1f} s" if summary.ran else "")
        + f") -> {shown(summary.path)}"
    )
    if experiment.intersection.own_demand:
        _print_league(experiment)
    else:
        _print_overview(experiment)


def _print_league(experiment: Experiment) -> None:
    """Every controller's mean delay on the held-out seeds, and how much better than
    the baseline's (paired by seed: the delay saved, its 95 % CI, Holm-adjusted p);
    a table per demand scenario, each headed by its groups' scales."""
    from tuner.stages.comparison_tables import league_table

    table = league_table(results.load_results(experiment), ("delay_s",), baseline=registry.BASELINE)
    table = table[table["street"] == "overall"]
    groups = list(experiment.intersection.groups)
    for _, scenario in table.groupby(["scenario", "arrivals"], sort=True):
        first = scenario.iloc[0]
        if len(groups) == 2 and (first.major_scale, first.minor_scale) != (1.0, 1.0):
            scales = zip(groups, (first.major_scale, first.minor_scale), strict=True)
            print(", ".join(f"{group} {(scale - 1) * 100:+.0f} %" for group, scale in scales))
        elif table["scenario"].nunique() > 1:
            print("the site's own demand")
        _print_scenario(scenario.sort_values("mean"))


def _print_scenario(table: pd.DataFrame) -> None:
    print(
        f"{'controller':18}{'n':>4}{'delay s/veh':>13}{'better %':>14}"
        f"{'95 % CI, s/veh saved':>28}{'p (Holm)':>10}"
    )
    for row in table.itertuples():
        if row.controller == registry.BASELINE:
            print(
                f"{registry.label(row.controller):18}{row.n:4d}{row.mean:13.2f}{'the baseline':>14}"
            )
            continue
        ci = f"[{row.diff_ci_low:.2f}, {row.diff_ci_high:.2f}]"
        print(
            f"{registry.label(row.controller):18}{row.n:4d}{row.mean:13.2f}"
            f"{row.improvement_pct:14.1f}{ci:>28}{row.p_holm:10.3f}"
        )


def _print_overview(experiment: Experiment) -> None:
    from tuner.stages.comparison_tables import penetration_sweep
    from tuner.stages.statistics import paired_comparison

    arms = {"baseline": registry.BASELINE, "challenger": registry.CHALLENGER}
    baseline_s, challenger_s = (f"{name} s" for name in arms.values())
    table = paired_comparison(results.load_results(experiment), "delay_s", **arms)
    table = table[table["street"] == "overall"]
    print(
        f"{'scenario':9}{'arrivals':9}{'params':7}{'n':>4}{baseline_s:>11}{challenger_s:>9}"
        f"{'imp %':>8}{'95 % CI of typ-ql':>22}{'p':>8}"
    )
    for row in table.itertuples():
        ci = f"[{row.ci_low:.2f}, {row.ci_high:.2f}]"
        print(
            f"{row.scenario:9}{row.arrivals:9}{row.params_source:7}{row.n:4d}"
            f"{row.baseline_mean:11.2f}{row.challenger_mean:9.2f}{row.improvement_pct:8.1f}"
            f"{ci:>22}{row.p_value:8.3f}"
        )
    sweep = results.load_sweep(experiment)
    if sweep.empty:
        return
    table = penetration_sweep(results.load_results(experiment), sweep, ("delay_s",), **arms)
    print(
        f"\npenetration sweep: QL-B from {', '.join(sorted(set(sweep['estimator'])))} "
        "estimates against typical, delay, overall"
    )
    print(
        f"{'scenario':9}{'arrivals':9}{'queues':8}{'p':>6}{'n':>4}{baseline_s:>11}"
        f"{challenger_s:>9}{'imp %':>8}{'95 % CI of typ-ql':>22}{'p-value':>9}"
    )
    for row in table.itertuples():
        ci = f"[{row.ci_low:.2f}, {row.ci_high:.2f}]"
        print(
            f"{row.scenario:9}{row.arrivals:9}{row.estimator:8}{row.penetration:6.2f}{row.n:4d}"
            f"{row.baseline_mean:11.2f}{row.challenger_mean:9.2f}{row.improvement_pct:8.1f}"
            f"{ci:>22}{row.p_value:9.3f}"
        )
