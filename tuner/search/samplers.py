"""The samplers and pruners a search may name, seeded from its file."""

from __future__ import annotations

from typing import TYPE_CHECKING

from tuner.search.objective import Pruner, Sampler

if TYPE_CHECKING:  # imported lazily: optuna costs half a second at start-up
    import optuna

    from tuner.search.objective import Settings

SAMPLERS: tuple[Sampler, ...] = ("tpe", "grid", "random")
PRUNERS: tuple[Pruner, ...] = ("wilcoxon", "none")


def make_sampler(study: Settings, seed: int | None = None) -> optuna.samplers.BaseSampler:
    """The study's sampler, seeded with `seed` or else the study's `sampler_seed`."""
    import optuna

    samplers = {
        "tpe": optuna.samplers.TPESampler,  # Optuna 5: multivariate and constant_liar by default
        "random": optuna.samplers.RandomSampler,
        "grid": optuna.samplers.BruteForceSampler,  # deduplicates an enqueued on-grid point
    }
    return samplers[study.sampler](seed=study.sampler_seed if seed is None else seed)


def make_pruner(study: Settings) -> optuna.pruners.BasePruner:
    import optuna

    if study.pruner == "wilcoxon":
        return optuna.pruners.WilcoxonPruner(p_threshold=study.p_threshold)
    return optuna.pruners.NopPruner()
