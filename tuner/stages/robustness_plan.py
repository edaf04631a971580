"""The robustness stage's plan (paper section 4, Tables 5, 6 and 8): the frozen
parameters, the scenarios and every run the stage does.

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

On a site of its own demand (`Site.own_demand`: a SUMO network's) the demand is its own:
one base scenario ("own"), and with a perturbation its two street groups scaled in
the same 2 x 2 design ("own-1" ... "own-4", the first group as the major street), the
route files resampled with each run's seed (`tuner.simulation.site_demand`); no
penetration sweep and no saturation flow there.

`config` is everything else that changes the stage's results, hashed into the
identity of its results database (`tuner.stages.results`).
"""

from __future__ import annotations

from tuner.controllers import registry
from tuner.errors import InputError
from tuner.experiment.file import Experiment
from tuner.experiment.study import Study
from tuner.simulation import simulator
from tuner.site.intersection import simulated_settings
from tuner.stages import replication, results
from tuner.stages.planned_run import Run
from tuner.vocabulary import SITE_SCENARIO, is_base, profile_numbers, scenarios

PARAMS_SOURCES = ("best", "paper")
# {profile: {params_source: {controller: parameters}}}: the parameters the stage runs
Frozen = dict[str, dict[str, dict[str, dict[str, float]]]]


def check_params_mode(params: str) -> None:
    """InputError unless `params` (`--params`) names one of `PARAMS_SOURCES`."""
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
    check_params_mode(params)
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
    check_params_mode(params)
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
    if experiment.intersection.own_demand:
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


def config(experiment: Experiment) -> dict:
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
        **simulator.identity_settings(),
        "sweep": sweep_config(experiment),
        **(
            {"groups": experiment.intersection.groups} if experiment.intersection.own_demand else {}
        ),
    }
