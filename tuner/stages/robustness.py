"""The robustness stage (paper section 4, Tables 5, 6 and 8): frozen optima under
+-20 % demand, random and platoon arrivals, on held-out seeds.

For each profile, each controller's parameters are frozen (the best trial of its
study, or the paper's Table 4 optimum) and every scenario is run: base demand
("P-0") and the four perturbations numbered as the paper does (P-1 major +20 %
and minor +20 %, P-2 +20 % / -20 %, P-3 -20 % / +20 %, P-4 -20 % / -20 %), times
each arrival type, times both controllers, times the robustness seeds. Both
controllers run on the same seeds, so every comparison is paired (common random
numbers). With ``params="best"`` the paper's parameters also run at base demand
on the same seeds (``params_source="paper"``), so the tuned optimum can be
compared with the published one.

The penetration sweep (issue 7): when the experiment sets
``robustness.penetration_rates``, the QL controller also runs, with the same
frozen parameters, from connected-vehicle estimates of its end-of-red queues
(``robustness.estimator``, est2 by default) at each rate p, on the sweep
scenarios (``robustness.sweep_scenarios``, 1-1 and 3-1 by default; a scenario
whose profile is not in the experiment is skipped), for each arrival type and
seed. The typical controller's main-stage run on the same scenario and seed is
its paired baseline (the CV draw has a stream of its own, so the demanded
vehicles are the same). Main-stage runs have queue source ``estimator="true"``,
``penetration=1.0``.

On a SUMO-network site (`Experiment.on_network_site`) the demand is the site's own:
one base scenario ("own"), and with a perturbation its two street groups scaled in
the same 2 x 2 design ("own-1" ... "own-4", the first group as the major street), the
route files resampled with each run's seed (`tuner.simulation.site_demand`); no
penetration sweep and no saturation flow there.

The stage also stores the intersection's stop-line saturation flow, once per
results database: the value `tuner calibrate` recorded when it was measured by
this SUMO version, else measured (`tuner.simulation.saturation`).

Results go to one SQLite database (`tuner.stages.results`, which also reads them).
Worker processes (joblib, loky) simulate, or the workers of a Dask cluster
(`--cluster`, `tuner.stages.cluster`); the parent writes each finished run in one
transaction as it arrives, so a killed stage keeps every finished run and a
rerun computes only what is missing.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import sqlite3
import sys
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from tuner.controllers import registry
from tuner.errors import InputError, ignore_ctrl_c_in_worker, workers_ignore_ctrl_c
from tuner.experiment import Experiment, Study, add_root_argument
from tuner.paths import shown
from tuner.simulation.outcome import Evaluation
from tuner.simulation.saturation import saturation_flow
from tuner.site.intersection import Intersection, simulated_settings
from tuner.site.network_site import NetworkSite
from tuner.site.profile import Profile
from tuner.stages import cluster as dask_cluster
from tuner.stages import replication, results
from tuner.stages.results import Run
from tuner.vocabulary import SITE_SCENARIO, is_base, profile_numbers, scenarios

PARAMS_SOURCES = ("best", "paper")
# {profile: {params_source: {controller: parameters}}}: the parameters the stage runs
Frozen = dict[str, dict[str, dict[str, dict[str, float]]]]
# a run's result as it arrives: (run, its measures, wall_s, cpu_s)
OnResult = Callable[[Run, Evaluation, float, float], None]


# --------------------------------------------------------------------------- the plan


def _check_params_mode(params: str) -> None:
    if params not in PARAMS_SOURCES:
        raise InputError(f"--params: must be best or paper, got {params!r}")


def _studies_by_profile(experiment: Experiment) -> dict[str, dict[str, Study]]:
    """{profile: {controller: study}} for the stage's tuned controllers."""
    if registry.BASELINE not in experiment.robustness.controllers:
        raise InputError(
            f"{experiment.path.name}: robustness.controllers: the baseline {registry.BASELINE} "
            "is missing: the stage compares every controller with it; add its studies"
        )
    by_profile: dict[str, dict[str, Study]] = {name: {} for name in experiment.demands}
    for study in experiment.studies:
        if study.controller not in experiment.robustness.controllers:
            continue
        slot = by_profile[study.demand]
        if study.controller in slot:
            raise InputError(
                f"{experiment.path.name}.study: profile {study.demand} has two "
                f"{study.controller} studies ({slot[study.controller].name}, {study.name}); "
                "the robustness stage freezes one per controller: keep one"
            )
        slot[study.controller] = study
    for profile, slot in by_profile.items():
        for controller in experiment.robustness.controllers:
            tuned = registry.get(controller).tuned_on(experiment.intersection)
            if tuned and controller not in slot:
                raise InputError(
                    f"{experiment.path.name}.study: profile {profile} has no {controller} study; "
                    "the robustness stage compares every controller on every profile: add a "
                    "[[study]]"
                )
    return by_profile


def _best_params(experiment: Experiment, study: Study, storage: str | None) -> dict[str, float]:
    from tuner.stages.tuning import best_params

    return dict(best_params(experiment, study, storage))


def frozen_params(
    experiment: Experiment, params: str = "best", storage: str | None = None
) -> Frozen:
    """{profile: {params_source: {controller: parameters}}} for the stage.

    ``params="paper"``: the profiles' Table 4 optimum under "paper", for the
    controllers that have one (the paper's two).
    ``params="best"``: each study's best trial under "best", and the paper's
    optimum under "paper" for the controllers that have one, the baseline among
    them. A computed controller (Webster) takes no parameters, under each source.
    The studies are read from `storage` (default: the experiment's). Raises
    InputError when a study is missing or has no complete trial.
    """
    _check_params_mode(params)
    controllers = experiment.robustness.controllers
    computed: dict[str, dict[str, float]] = {
        c: {} for c in controllers if not registry.get(c).tuned_on(experiment.intersection)
    }
    frozen: Frozen = {}
    for profile, slot in _studies_by_profile(experiment).items():
        paper = {c: dict(study.paper_params) for c, study in slot.items() if study.paper_params}
        sources: dict[str, dict[str, dict[str, float]]] = {}
        if params == "best":
            tuned = {c: _best_params(experiment, slot[c], storage) for c in slot}
            sources["best"] = tuned | computed
            if registry.BASELINE in paper and len(paper) > 1:
                sources["paper"] = paper | computed
        else:
            if registry.BASELINE not in paper or len(paper) < 2:
                raise InputError(
                    f"--params paper: profile {profile} has no [paper_optimum] for "
                    f"{registry.BASELINE} and another controller; add them to the profile file "
                    "or use --params best"
                )
            sources["paper"] = paper | computed
        frozen[profile] = {
            source: {c: values[c] for c in controllers if c in values}
            for source, values in sources.items()
        }
    return frozen


def sweep_scenarios(experiment: Experiment) -> list[tuple[str, str, float, float]]:
    """The penetration sweep's scenarios present in the experiment:
    (profile, label, major_scale, minor_scale), in the order of
    ``robustness.sweep_scenarios``; a label whose profile number is not in the
    experiment is skipped. Empty when ``robustness.penetration_rates`` is."""
    rob = experiment.robustness
    if not rob.penetration_rates:
        return []
    by_number = {n: name for name, n in profile_numbers(experiment.profiles).items()}
    found = []
    for label in rob.sweep_scenarios:
        number = int(label.split("-")[0])
        if number not in by_number:
            continue
        for scenario, major, minor in scenarios(number, rob.perturbation):
            if scenario == label:
                found.append((by_number[number], label, major, minor))
    return found


def sweep_config(experiment: Experiment) -> dict | None:
    """The sweep's settings as hashed into the identity (None: no sweep runs)."""
    found = sweep_scenarios(experiment)
    if not found:
        return None
    rob = experiment.robustness
    return {
        "penetration_rates": list(rob.penetration_rates),
        "estimator": rob.estimator,
        "scenarios": [f"{profile} {label}" for profile, label, _, _ in found],
    }


def plan(
    experiment: Experiment,
    params: str = "best",
    seeds: int | None = None,
    frozen: Frozen | None = None,
) -> list[Run]:
    """Every run of the stage, pairs of controllers adjacent, then the penetration
    sweep (QL-B only, the stage's own params source, from CV estimates at each rate).

    ``seeds=N`` takes the first N robustness seeds (all by default), for the
    sweep too.
    """
    _check_params_mode(params)
    all_seeds = experiment.robustness.seeds
    if seeds is not None:
        if not 1 <= seeds <= len(all_seeds):
            raise InputError(
                f"--seeds: must be between 1 and {len(all_seeds)} "
                f"(robustness.seeds.count in {experiment.path.name}), got {seeds}"
            )
        all_seeds = all_seeds[:seeds]
    frozen = frozen if frozen is not None else frozen_params(experiment, params)
    runs = []
    for profile in experiment.demands:
        sources = frozen[profile]
        for label, major, minor in _scenarios(experiment, profile):
            wanted = [params] + (["paper"] if params == "best" and is_base(label) else [])
            for source in wanted:
                if source not in sources:
                    continue
                for arrivals in experiment.robustness.arrivals:
                    for seed in all_seeds:
                        for controller, values in sources[source].items():
                            runs.append(
                                Run(
                                    profile,
                                    label,
                                    major,
                                    minor,
                                    arrivals,
                                    controller,
                                    source,
                                    values,
                                    seed,
                                )
                            )
    rob = experiment.robustness
    for profile, label, major, minor in sweep_scenarios(experiment):
        if registry.CHALLENGER not in frozen[profile].get(params, {}):
            continue  # the sweep runs QL-B from CV estimates
        challenger = frozen[profile][params][registry.CHALLENGER]
        for arrivals in rob.arrivals:
            for seed in all_seeds:
                for p in rob.penetration_rates:
                    runs.append(
                        Run(
                            profile,
                            label,
                            major,
                            minor,
                            arrivals,
                            registry.CHALLENGER,
                            params,
                            challenger,
                            seed,
                            rob.estimator,
                            p,
                        )
                    )
    return runs


def needed(experiment: Experiment, params: str, frozen: Frozen, done: set[tuple]) -> list[Run]:
    """With `seeds.until = "decided"` (`tuner.stages.replication`): the runs the
    stage needs so far, batch of seeds by batch, each batch only for the cells
    still undecided on the batches before; stops at the first batch not yet done."""
    every = plan(experiment, params, None, frozen)
    cells = {_cell(run) for run in every}
    runs, seen, overall = [], set(), None
    for batch in replication.steps(experiment.robustness.seeds):
        step = [r for r in every if r.seed in batch and _cell(r) in cells]
        runs += step
        seen |= set(batch)
        if any(r.key not in done for r in step):
            return runs
        if overall is None:  # read once: each step judges only the seeds before it
            rows = results.load_results(experiment)
            overall = rows[rows["street"] == "overall"]
        cells = replication.undecided(overall, cells, seen, registry.BASELINE)
        if not cells:
            break
    return runs


def _cell(run: Run) -> tuple:
    return tuple(getattr(run, key) for key in replication.CELL)


def _scenarios(experiment: Experiment, demand: str) -> list[tuple[str, float, float]]:
    """A demand's scenarios (label, major_scale, minor_scale): a profile's five; a
    network site's own demand ("own"), and with a perturbation its two street groups
    scaled as the paper's streets are ("own-1" ... "own-4"; major: the first group)."""
    if experiment.on_network_site:
        perturbation = experiment.robustness.perturbation
        if not perturbation:
            return [(SITE_SCENARIO, 1.0, 1.0)]
        levels = scenarios(0, perturbation)
        return [
            (SITE_SCENARIO if k == 0 else f"{SITE_SCENARIO}-{k}", major, minor)
            for k, (_, major, minor) in enumerate(levels)
        ]
    number = profile_numbers(experiment.profiles)[demand]
    return scenarios(number, experiment.robustness.perturbation)


def _config(experiment: Experiment) -> dict:
    """Everything but the frozen parameters that changes the stage's results,
    for the identity hash."""
    profiles = {}
    for p in filter(None, (study.profile for study in experiment.studies)):
        profiles[p.name] = {
            "interval_s": p.interval_s,
            "major_veh_h": list(p.major_veh_h),
            "minor_veh_h": list(p.minor_veh_h),
        }
    rob = experiment.robustness
    return {
        "seeds": list(rob.seeds),
        **({"until": rob.until} if rob.until != "all" else {}),
        "perturbation": rob.perturbation,
        "arrivals": list(rob.arrivals),
        "horizon_s": experiment.horizon_s,
        "profiles": profiles,
        "intersection": simulated_settings(experiment.intersection),
        "sweep": sweep_config(experiment),
        **(
            {"groups": experiment.intersection.groups}
            if isinstance(experiment.intersection, NetworkSite)
            else {}
        ),
    }


# --------------------------------------------------------------------------- running


@dataclass(frozen=True)
class StageSummary:
    """What one call of `run_robustness` did."""

    path: Path
    planned: int
    already_done: int
    ran: int  # runs saved now
    simulated: int  # simulations for them (fewer when the tuned optimum is the paper's)
    wall_s: float
    jobs: int
    sweep_planned: int = 0  # of `planned`: runs of the penetration sweep


def run_robustness(
    experiment: Experiment,
    params: str = "best",
    seeds: int | None = None,
    jobs: int | None = None,
    *,
    storage: str | None = None,
    cluster: str | None = None,
    callback: Callable[[Run, Evaluation], None] | None = None,
    progress: bool = True,
) -> StageSummary:
    """Run (or resume) the robustness stage; return what was done.

    The tuned parameters are read from `storage` (default: the experiment's);
    the runs are simulated by `jobs` local processes, or by the workers of the
    Dask scheduler at `cluster` ("tcp://HOST:8786"). `callback(run, evaluation)`
    is called after each run is saved (tests use it to interrupt the stage).
    All input is checked, and the cluster reached, before the results database
    is created or opened for writing. The saturation flow is stored first, when
    the database has none.
    """
    _check_params_mode(params)
    if jobs is not None and jobs < 1:
        raise InputError(f"--jobs: must be >= 1, got {jobs}")
    adaptive = experiment.robustness.until == "decided"
    if adaptive and seeds is not None:
        raise InputError(
            '--seeds: robustness.seeds.until = "decided" picks the seeds itself; leave --seeds out'
        )
    frozen = frozen_params(experiment, params, storage)
    runs = plan(experiment, params, seeds, frozen)
    config = _config(experiment)
    path = results.results_path(experiment)
    initialised = results.check_identity(path, experiment.name, config, frozen)
    client = None
    if cluster is not None:
        client = dask_cluster.connect(cluster)
    conn = results.open_for_writing(path, experiment.name, config, frozen, initialised)
    start = time.perf_counter()
    try:
        intersection = experiment.intersection  # a network site stores no saturation flow
        if isinstance(intersection, Intersection) and not results.has_saturation_flow(conn):
            results.save_saturation_flow(conn, saturation_flow(intersection))
        done = results.done(conn)
        if adaptive:
            runs = needed(experiment, params, frozen, done)
        pending = [r for r in runs if r.key not in done]
        if client is None:
            n_jobs = max(1, min(jobs or os.cpu_count() or 1, len(pending)))
            simulate = functools.partial(execute, jobs=n_jobs)
        else:
            n_jobs = dask_cluster.workers(client)
            simulate = functools.partial(dask_cluster.execute, client, _simulate)
        simulated, already = 0, len(runs) - len(pending)
        while pending:
            simulated += _run_pending(
                conn, experiment, len(runs), pending, simulate, callback, progress
            )
            if not adaptive:
                break
            done = results.done(conn)
            runs = needed(experiment, params, frozen, done)
            pending = [r for r in runs if r.key not in done]
    finally:
        conn.close()
        if client is not None:
            client.close()
    return StageSummary(
        path,
        len(runs),
        already,
        len(runs) - already,
        simulated,
        time.perf_counter() - start,
        n_jobs,
        sum(r.is_sweep for r in runs),
    )


class Execute(Protocol):
    """`execute`'s shape, its jobs (or the cluster) bound: simulate `runs`, calling
    `on_result` with each as it finishes."""

    def __call__(self, experiment: Experiment, runs: list[Run], *, on_result: OnResult) -> None: ...


def _run_pending(
    conn: sqlite3.Connection,
    experiment: Experiment,
    planned: int,
    pending: list[Run],
    simulate: Execute,
    callback: Callable[[Run, Evaluation], None] | None,
    progress: bool,
) -> int:
    """Save the pending runs, simulating each distinct simulation once by
    `simulate(experiment, runs, on_result)` (`execute`'s shape); return how many
    simulations ran. A run identical to a saved or simulated one (same demand,
    seed, controller and parameters, other params_source) is saved as a copy,
    with wall_s = cpu_s = 0."""
    from tqdm import tqdm

    bar = tqdm(
        total=planned,
        initial=planned - len(pending),
        desc="robustness",
        unit="run",
        file=sys.stderr,
        disable=not progress,
        dynamic_ncols=True,
    )
    groups: dict[tuple, list[Run]] = {}
    for run in pending:
        groups.setdefault(run.simulation, []).append(run)

    def save(run: Run, evaluation: Evaluation, wall_s: float, cpu_s: float) -> None:
        for k, twin in enumerate(groups[run.simulation]):
            results.save(
                conn, twin, evaluation, wall_s if k == 0 else 0.0, cpu_s if k == 0 else 0.0
            )
            bar.update(1)
            if callback is not None:
                callback(twin, evaluation)

    try:
        to_simulate = []
        for twins in groups.values():
            saved = results.saved_twin(conn, twins[0])
            if saved is None:
                to_simulate.append(twins[0])
            else:
                save(twins[0], saved, 0.0, 0.0)
        if to_simulate:
            simulate(experiment, to_simulate, on_result=save)
        return len(to_simulate)
    finally:
        bar.close()


def execute(experiment: Experiment, runs: list[Run], jobs: int, on_result: OnResult) -> None:
    """Simulate `runs` in `jobs` worker processes (joblib, loky) and call
    `on_result(run, evaluation, wall_s, cpu_s)` here, in the calling process, as
    each finishes (in any order). An exception from `on_result` (or Ctrl-C)
    cancels the runs not yet started."""
    from joblib import Parallel, delayed

    tasks = (
        delayed(_simulate)(
            experiment.intersection, experiment.profile(run.profile), experiment.horizon_s, run
        )
        for run in runs
    )
    parallel = Parallel(
        n_jobs=min(jobs, len(runs)), backend="loky", batch_size=1, return_as="generator_unordered"
    )
    with workers_ignore_ctrl_c():  # the pool starts here
        finished = parallel(tasks)
    try:
        for run, evaluation, wall_s, cpu_s in finished:
            on_result(run, evaluation, wall_s, cpu_s)
    finally:
        with warnings.catch_warnings():  # "N tasks ... have been cancelled" after Ctrl-C
            warnings.simplefilter("ignore", UserWarning)
            finished.close()


def _simulate(
    intersection: Intersection | NetworkSite,
    profile: Profile | None,
    horizon_s: float | None,
    run: Run,
) -> tuple[Run, Evaluation, float, float]:
    """Worker: one simulation (a separate process under loky); also its wall and
    CPU seconds (CPU time does not grow when other programs share the cores)."""
    from tuner.simulation.estimators import QueueSource
    from tuner.simulation.evaluation import evaluate
    from tuner.simulation.site_demand import scaled_site
    from tuner.site.demand import Demand

    ignore_ctrl_c_in_worker()
    start, cpu = time.perf_counter(), time.process_time()
    demand = None  # a network site's own, its groups scaled with the run's seed
    if profile is not None:
        demand = Demand(profile, run.arrivals, run.major_scale, run.minor_scale, horizon_s)
    elif (run.major_scale, run.minor_scale) != (1.0, 1.0):
        assert isinstance(intersection, NetworkSite), "only a network site runs its own demand"
        major, minor = intersection.groups
        scale = {major: run.major_scale, minor: run.minor_scale}
        intersection = scaled_site(intersection, scale, run.seed)
    source = QueueSource(run.estimator, run.penetration)
    result = evaluate(intersection, demand, run.controller, run.params, run.seed, source)
    return run, result, time.perf_counter() - start, time.process_time() - cpu


def is_complete(experiment: Experiment, params: str = "best", storage: str | None = None) -> bool:
    """True when the results database holds the saturation flow and every run of
    the full stage (all seeds) in this params mode under the current settings
    and parameters. When the database holds runs of this mode,
    ``params="best"`` reads the studies in `storage` (InputError when one is
    missing or has no complete trial)."""
    _check_params_mode(params)
    path = results.results_path(experiment)
    meta = results.read_meta(path)
    if not meta or meta.get("name") != experiment.name:
        return False
    if not experiment.on_network_site and "saturation_flow" not in meta:
        return False
    recorded = json.loads(meta.get("frozen", "{}"))
    if not any(params in sources for sources in recorded.values()):
        return False  # no run of this mode yet (and no need to read the studies)
    frozen = frozen_params(experiment, params, storage)
    try:
        if not results.check_identity(path, experiment.name, _config(experiment), frozen):
            return False
    except InputError:
        return False
    conn = results.connect(experiment)
    try:
        done = results.done(conn)
    finally:
        conn.close()
    if experiment.robustness.until == "decided":
        return all(r.key in done for r in needed(experiment, params, frozen, done))
    return all(r.key in done for r in plan(experiment, params, None, frozen))


# --------------------------------------------------------------------------- command line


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
    from tuner.experiment import load_experiment

    _check_params_mode(args.params)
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
    if experiment.on_network_site:
        _print_league(experiment)
    else:
        _print_overview(experiment)


def _print_league(experiment: Experiment) -> None:
    """Every controller's mean delay on the held-out seeds, and how much better than
    the baseline's (paired by seed: the delay saved, its 95 % CI, Holm-adjusted p)."""
    from tuner.stages.comparison_tables import league_table

    table = league_table(results.load_results(experiment), ("delay_s",), baseline=registry.BASELINE)
    table = table[table["street"] == "overall"].sort_values("mean")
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
