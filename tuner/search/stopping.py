"""When a study stops (`stop = "converged"`, its `trials` the cap).

The rule: a study has converged when the best full trial (run on every training
seed, not pruned) beats the best full trial that had finished `patience` trials
earlier by less than one standard error of their paired difference over the
training seeds (when it is that same trial: by 0, less than the standard error of
its own mean). Both ran on the same seeds (common random numbers), so the seed-
to-seed spread of that difference is the noise an improvement must exceed to be
told from chance; once the last `patience` trials have found nothing beyond it,
more trials are unlikely to find a difference worth the simulations. No study
stops before half its cap (`minimum_trials`), and never before `MIN_TRIALS`
finished trials, Optuna's `Terminator` default: TPE's first 10 trials are random,
and TPE finds a better basin after long runs without a gain often enough that an
earlier stop costs quality (benchmarks/bench_converged.py measures it). It is the
comparison Optuna's `Terminator` makes, what is left to gain against the objective's
error, with training seeds in place of cross-validation folds and the observed
recent improvement in place of a Gaussian-process regret bound; written here
because `optuna.terminator` is deprecated since Optuna 4.9 (to be removed in 6.0)
and its regret bound needs torch. Only finished trials are read, so with batches of
trials every process stops at the same trial.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Sequence

import optuna
from optuna.trial import FrozenTrial

from tuner.search.trials import finished, value_of

# Finished trials without an improvement beyond the error: six batches of four, and no
# stop before half the cap. Chosen with benchmarks/bench_converged.py, which replays the
# rule on finished studies and scores its choices on held-out seeds: a longer patience
# costs simulations, a shorter one or an earlier start costs quality.
PATIENCE = 24
MIN_TRIALS = 20  # optuna.terminator.Terminator's min_n_trials


def minimum_trials(cap: int) -> int:
    """Finished trials before a study capped at `cap` may stop: half the cap, and at
    least `MIN_TRIALS`."""
    return max(MIN_TRIALS, math.ceil(cap / 2))


def converged(
    optuna_study: optuna.Study, patience: int = PATIENCE, min_trials: int = MIN_TRIALS
) -> bool:
    """Whether the study has converged (module docstring)."""
    trials = optuna_study.get_trials(deepcopy=False)
    if len(finished(trials)) < min_trials:
        return False
    return recent_improvement(trials, patience) < paired_error(trials, patience)


def _pair(trials: Sequence[FrozenTrial], patience: int) -> tuple[FrozenTrial, FrozenTrial] | None:
    """(best full trial now, best full trial `patience` finished trials ago), or None."""
    done = sorted(
        (t for t in trials if t.state.is_finished() and t.value is not None), key=lambda t: t.number
    )
    full = [
        t
        for t in done
        if t.state == optuna.trial.TrialState.COMPLETE and not t.user_attrs.get("pruned")
    ]
    if len(done) <= patience or not full:
        return None
    cut = done[-patience - 1].number
    before = [t for t in full if t.number <= cut]
    if not before:
        return None
    return min(full, key=value_of), min(before, key=value_of)


def _differences(now: FrozenTrial, before: FrozenTrial) -> list[float]:
    """Per training seed (pruning step), `before` less `now`: what `now` saves."""
    steps = sorted(set(now.intermediate_values) & set(before.intermediate_values))
    return [before.intermediate_values[k] - now.intermediate_values[k] for k in steps]


def recent_improvement(trials: Sequence[FrozenTrial], patience: int) -> float:
    """How much the best full trial improved on the best of `patience` finished
    trials ago, as the mean paired difference over the training seeds (inf until
    there is a full trial before the window)."""
    pair = _pair(trials, patience)
    if pair is None:
        return math.inf
    differences = _differences(*pair)
    return statistics.fmean(differences) if differences else math.inf


def paired_error(trials: Sequence[FrozenTrial], patience: int) -> float:
    """The standard error of that paired difference over the training seeds; with
    no new best in the window (the same trial, improvement 0), the standard error
    of the best's own mean over its seeds."""
    pair = _pair(trials, patience)
    if pair is None:
        return 0.0
    now, before = pair
    if now.number == before.number:
        values = list(now.intermediate_values.values())
    else:
        values = _differences(now, before)
    return statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else 0.0
