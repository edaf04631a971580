"""What a study's trials say: counts, simulations, the best and the paper's trial.

Read by the engine (`tuner.search.engine`) while it runs and by the stages that use
a finished study (the tuned parameters, the report).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

from tuner.search.progress import Snapshot

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna
    from optuna.trial import FrozenTrial


def state() -> type[optuna.trial.TrialState]:
    """optuna.trial.TrialState, imported when first needed."""
    import optuna

    return optuna.trial.TrialState


def value_of(trial: FrozenTrial) -> float:
    """A finished trial's value (Optuna's `FrozenTrial.value`, None before it finishes)."""
    if trial.value is None:
        raise ValueError(f"trial {trial.number} has no value")
    return trial.value


def finished(trials: Iterable[FrozenTrial]) -> list[FrozenTrial]:
    """The COMPLETE trials (pruned ones included)."""
    return [t for t in trials if t.state == state().COMPLETE]


def claimed(optuna_study: optuna.Study) -> int:
    """Trials that count towards a target: COMPLETE or RUNNING."""
    return len(optuna_study.get_trials(deepcopy=False, states=(state().COMPLETE, state().RUNNING)))


def _simulations(trials: Iterable[FrozenTrial]) -> int:
    # A WAITING retry carries a copy of its failed original's attrs: not its own work.
    return sum(
        int(t.user_attrs.get("simulations", 0)) for t in trials if t.state != state().WAITING
    )


def simulations_used(optuna_study: optuna.Study) -> int:
    """Simulations run by every trial, finished, failed or running (not waiting)."""
    return _simulations(optuna_study.get_trials(deepcopy=False))


def _full(trials: Iterable[FrozenTrial]) -> list[FrozenTrial]:
    """COMPLETE trials that ran every instance (not pruned)."""
    return [t for t in finished(trials) if not t.user_attrs.get("pruned", False)]


def best_trial(optuna_study: optuna.Study) -> FrozenTrial | None:
    """The best COMPLETE trial that was not pruned, or None."""
    full = _full(optuna_study.get_trials(deepcopy=False))
    return min(full, key=value_of) if full else None


def paper_trial(
    optuna_study: optuna.Study, params: dict[str, Any] | None = None
) -> FrozenTrial | None:
    """The trial enqueued with the paper's Table 4 optimum (the latest retry), or None.

    With `params` (a Study's `paper_params`), a COMPLETE trial that the sampler
    happened to run at those parameters before they were enqueued also counts.
    """
    trials = optuna_study.get_trials(deepcopy=False)
    marked = [t for t in trials if t.user_attrs.get("paper")]
    if not marked and params:
        marked = [t for t in trials if same_params(t.params, params)]
    chosen = finished(marked) or marked
    return chosen[-1] if chosen else None


def repeat_of(trials: Iterable[FrozenTrial], params: dict[str, Any]) -> FrozenTrial | None:
    """Of `trials`, the COMPLETE one at exactly `params` that ran the most instances
    (its pruning steps), or None: a trial sampled at a point already run can reuse
    its instances, as every instance's value is a function of the point and the
    instance alone (a seeded simulation)."""
    same = [t for t in finished(trials) if t.params == params]
    return max(same, key=lambda t: (len(t.intermediate_values), -t.number)) if same else None


def same_params(values: dict[str, Any] | None, params: dict[str, Any]) -> bool:
    """Whether `values` holds every one of `params`, equal to within 1e-9."""
    if not values:
        return False
    return all(
        name in values and abs(float(values[name]) - float(v)) < 1e-9 for name, v in params.items()
    )


def snapshot(optuna_study: optuna.Study) -> Snapshot:
    """The study's counts now, for the progress display and the outcome."""
    trials = optuna_study.get_trials(deepcopy=False)
    done, full = finished(trials), _full(trials)
    return Snapshot(
        complete=len(done),
        pruned=sum(1 for t in done if t.user_attrs.get("pruned")),
        failed=sum(1 for t in trials if t.state == state().FAIL),
        simulations=_simulations(trials),
        best=min(map(value_of, full)) if full else None,
    )
