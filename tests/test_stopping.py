"""tuner.search.stopping: when a study has converged, on hand-made trials."""

from __future__ import annotations

import optuna
import pytest

from tuner.search.stopping import converged, minimum_trials, paired_error, recent_improvement

PATIENCE = 3


def study_of(*trials) -> optuna.Study:
    """Finished trials in turn: (per-seed values, pruned)."""
    study = optuna.create_study()
    for values, pruned in trials:
        study.add_trial(
            optuna.trial.create_trial(
                value=sum(values) / len(values),
                intermediate_values=dict(enumerate(values)),
                user_attrs={"pruned": pruned},
            )
        )
    return study


BEFORE = ([10.0, 12.0, 11.0, 13.0], False)  # mean 11.5
WORSE = ([14.0, 15.0, 14.0, 16.0], False)
PRUNED_BEST = ([1.0, 1.0], True)  # looks best, but ran on two seeds only


def improvement_and_error(study):
    trials = study.get_trials()
    return recent_improvement(trials, PATIENCE), paired_error(trials, PATIENCE)


def test_too_few_trials_never_converge():
    assert not converged(study_of(BEFORE, WORSE, WORSE), PATIENCE, 0)  # 3, not patience + 1


def test_no_study_converges_before_its_minimum_of_finished_trials():
    # nothing beats the first trial, but a run of (random, pruned) trials this short says
    # nothing: Optuna's Terminator waits for 20 too
    study = study_of(BEFORE, *[WORSE] * 18)
    assert not converged(study, PATIENCE)  # 19 finished
    study.add_trial(
        optuna.trial.create_trial(
            value=15.0, intermediate_values={0: 15.0}, user_attrs={"pruned": True}
        )
    )
    assert converged(study, PATIENCE)  # 20


def test_a_study_spends_at_least_half_its_cap_before_it_may_stop():
    assert [minimum_trials(cap) for cap in (10, 40, 41, 60, 120)] == [20, 20, 21, 30, 60]
    study = study_of(BEFORE, *[WORSE] * 58)  # converged by any patience short of 58
    assert converged(study, PATIENCE)
    assert not converged(study, PATIENCE, minimum_trials(120))  # 59 finished
    study.add_trial(
        optuna.trial.create_trial(
            value=15.0, intermediate_values={0: 15.0}, user_attrs={"pruned": True}
        )
    )
    assert converged(study, PATIENCE, minimum_trials(120))  # 60


def test_no_new_best_in_the_window_converges_against_the_bests_own_error():
    study = study_of(BEFORE, WORSE, PRUNED_BEST, WORSE)
    improvement, error = improvement_and_error(study)
    # the same best trial: nothing gained; its mean's standard error: sd of 10, 12, 11,
    # 13 (1.291) over 2
    assert improvement == 0.0 and error == pytest.approx(1.2909944 / 2)
    assert converged(study, PATIENCE, 0)


def test_a_new_best_beyond_its_paired_error_keeps_the_study_going():
    # differences 0.5, 1.0, -0.2, 0.7: mean 0.5, sd 0.5099, standard error 0.255
    better = ([9.5, 11.0, 11.2, 12.3], False)
    study = study_of(BEFORE, WORSE, WORSE, better)
    improvement, error = improvement_and_error(study)
    assert improvement == pytest.approx(0.5) and error == pytest.approx(0.2549510)
    assert not converged(study, PATIENCE, 0)


def test_a_new_best_within_its_paired_error_converges():
    # differences 0.6, -0.4, 0.6, -0.4: mean 0.1, sd 0.5774, standard error 0.2887
    barely = ([9.4, 12.4, 10.4, 13.4], False)
    study = study_of(BEFORE, WORSE, WORSE, barely)
    improvement, error = improvement_and_error(study)
    assert improvement == pytest.approx(0.1) and error == pytest.approx(0.2886751)
    assert converged(study, PATIENCE, 0)


def test_the_window_is_the_last_patience_finished_trials():
    better = ([9.5, 11.0, 11.2, 12.3], False)  # beyond its error against BEFORE
    # the better trial is the window's first: compared with BEFORE, not converged
    assert not converged(study_of(BEFORE, better, WORSE, WORSE), PATIENCE, 0)
    # one trial more and the better trial is before the window: nothing new since
    assert converged(study_of(BEFORE, better, WORSE, WORSE, WORSE), PATIENCE, 0)
