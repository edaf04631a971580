"""What the trial engine searches: a `Search` (its settings, identity and
`TrialObjective`), and `ObjectiveTrial`, what an objective uses of a trial.

A trial runs instance by instance (training seeds, or simulations x seeds),
reporting each instance's value as a pruning step, so a WilcoxonPruner can stop
a trial that is significantly worse than the best. A pruned trial returns the
mean over the instances it ran and is marked `user_attrs["pruned"] = True`
(raising TrialPruned would make TPE rank it by one arbitrary instance).
"""

from __future__ import annotations

import abc
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Literal, Protocol

from tuner.search.trials import repeat_of

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    from multiprocessing.synchronize import Lock

    import optuna

    from tuner.search.postgres import StudyLock


# A search's choices, as its file names them (`tuner.search.samplers`, `tuner.search.engine`).
Sampler = Literal["tpe", "grid", "random"]
Pruner = Literal["wilcoxon", "none"]
# "batches": the same trials whatever the workers (`tuner.search.batches`);
# "async": each worker samples as soon as it is free (more throughput, no reruns).
Parallel = Literal["batches", "async"]
Stop = Literal["trials", "converged"]  # all the trials, or until converged (the trials a cap)


class Settings(Protocol):
    """What the engine reads of a search's settings (an experiment's `Study`, a
    `Calibration`; a grid study's `space` too: `GridSettings`), read-only."""

    @property
    def name(self) -> str: ...

    @property
    def trials(self) -> int: ...

    @property
    def sampler(self) -> Sampler: ...

    @property
    def sampler_seed(self) -> int: ...

    @property
    def pruner(self) -> Pruner: ...

    @property
    def p_threshold(self) -> float: ...

    @property
    def parallel(self) -> Parallel: ...

    @property
    def batch_size(self) -> int: ...

    @property
    def stop(self) -> Stop: ...


class GridDimension(Protocol):
    """One parameter of a grid study's space."""

    def grid(self) -> list[float]: ...


class GridSettings(Settings, Protocol):
    """The settings of a study searched by the grid sampler: its space too."""

    @property
    def space(self) -> Sequence[GridDimension]: ...


class ObjectiveTrial(Protocol):
    """What a `TrialObjective` uses of a trial: an `optuna.Trial` in the asynchronous
    workers, a `tuner.search.batches.BatchTrial` in batches."""

    @property
    def number(self) -> int: ...

    @property
    def params(self) -> dict[str, Any]: ...

    @property
    def user_attrs(self) -> dict[str, Any]: ...

    def set_user_attr(self, key: str, value: Any) -> None: ...

    def suggest_float(
        self, name: str, low: float, high: float, *, step: float | None = None, log: bool = False
    ) -> float: ...

    def suggest_int(
        self, name: str, low: int, high: int, *, step: int = 1, log: bool = False
    ) -> int: ...

    def suggest_categorical(self, name: str, choices: Sequence[float]) -> float:
        """One of `choices`: numbers, as tuner's searches give (Optuna's take strings too)."""
        ...

    def report(self, value: float, step: int) -> None: ...

    def should_prune(self) -> bool: ...


class Search(abc.ABC):
    """One Optuna study as the trial engine sees it: settings, identity, objective.

    `study` holds the settings the engine reads.
    """

    study: Settings

    @property
    @abc.abstractmethod
    def owner(self) -> str:
        """The name of the file the search belongs to."""

    @property
    def unit(self) -> str:
        """The unit of the objective's value."""
        return "s/veh"

    @abc.abstractmethod
    def config(self) -> dict[str, Any]:
        """What the trials' values depend on; a resumed study must match it."""

    @abc.abstractmethod
    def objective(self, lock: Lock | StudyLock | None = None) -> TrialObjective:
        """The objective a worker runs, releasing `lock` once it has sampled."""

    @abc.abstractmethod
    def enqueue(self, optuna_study: optuna.Study) -> None:
        """Enqueue known points (once, across resumes)."""

    @property
    def reference_params(self) -> dict[str, Any] | None:
        """Published parameters to report beside the best (the paper's optimum)."""
        return None


class TrialObjective(abc.ABC):
    """A trial run instance by instance, each instance's value reported as a
    pruning step (WilcoxonPruner pairs steps across trials), so a trial
    significantly worse than the best stops early."""

    def __init__(self, pruner: str, lock: Lock | StudyLock | None = None):
        self.pruning = pruner != "none"
        self.lock = lock
        self.lock_held = False

    def release(self) -> None:
        if self.lock is not None and self.lock_held:
            self.lock_held = False
            self.lock.release()

    @abc.abstractmethod
    def suggest(self, trial: ObjectiveTrial) -> dict[str, Any]:
        """Sample the trial's parameters."""

    @abc.abstractmethod
    def instances(self) -> list[Any]:
        """The pruning steps, in order (e.g. training seeds)."""

    @abc.abstractmethod
    def run(self, params: dict[str, Any], instance: Any) -> tuple[float, int]:
        """Evaluate one instance: (the value to report, simulations it took)."""

    @abc.abstractmethod
    def value(self, trial: ObjectiveTrial, done: list[Any]) -> float:
        """The trial's value from the instances run so far; sets its user attrs."""

    def recall(self, earlier: optuna.trial.FrozenTrial, instance: Any) -> float | None:
        """Instead of `run`: the value `earlier`, a finished trial at the same
        parameters, reported for `instance` (kept for `value` as `run` keeps its
        own), or None if it did not run it; by default nothing is recalled."""
        return None

    def __call__(
        self, trial: ObjectiveTrial, earlier: optuna.trial.FrozenTrial | None = None
    ) -> float:
        """Run the trial instance by instance; an instance that `earlier` (by default
        the study's `repeat_of` the trial's parameters) ran is recalled, not run."""
        import optuna

        try:
            params = self.suggest(trial)
        finally:
            self.release()  # sampled: the next worker may ask now
        started = time.perf_counter()
        # A retried trial starts with its failed original's attrs: reset the counters.
        for key, reset in (("interrupted", False), ("simulations", 0), ("recalled", 0)):
            if key in trial.user_attrs:
                trial.set_user_attr(key, reset)
        if earlier is None and isinstance(trial, optuna.Trial):
            earlier = repeat_of(trial.study.get_trials(deepcopy=False), trial.params)
        instances = self.instances()
        done: list[Any] = []
        simulations, recalled, pruned = 0, 0, False
        try:
            for index, instance in enumerate(instances):
                reported = None if earlier is None else self.recall(earlier, instance)
                if reported is None:
                    reported, used = self.run(params, instance)
                else:
                    used, recalled = 0, recalled + 1
                    trial.set_user_attr("recalled", recalled)
                done.append(instance)
                simulations += used
                trial.set_user_attr("simulations", simulations)
                trial.report(reported, step=index)
                last = index == len(instances) - 1
                if self.pruning and not last and trial.should_prune():
                    pruned = True
                    break
        except KeyboardInterrupt:
            trial.set_user_attr("interrupted", True)  # failed by Optuna, retried on resume
            raise
        value = self.value(trial, done)
        trial.set_user_attr("pruned", pruned)
        trial.set_user_attr("wall_s", round(time.perf_counter() - started, 3))
        return value
