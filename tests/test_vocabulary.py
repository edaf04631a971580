"""The shared vocabulary: demand-level labels and profile numbers."""

from tuner.vocabulary import is_base, profile_numbers, scenarios


def test_scenario_numbering():
    assert scenarios(1) == [
        ("1-0", 1.0, 1.0),
        ("1-1", 1.2, 1.2),
        ("1-2", 1.2, 0.8),
        ("1-3", 0.8, 1.2),
        ("1-4", 0.8, 0.8),
    ]
    assert [s[0] for s in scenarios(3)] == ["3-0", "3-1", "3-2", "3-3", "3-4"]
    assert scenarios(2, 0.25)[2] == ("2-2", 1.25, 0.75)
    assert profile_numbers(("profile2", "profile3")) == {"profile2": 2, "profile3": 3}
    # No trailing digits (or a clash): the order in the experiment.
    assert profile_numbers(("rush", "profile7")) == {"rush": 1, "profile7": 2}
    assert profile_numbers(("a1", "b1")) == {"a1": 1, "b1": 2}


def test_is_base_only_for_level_zero():
    assert is_base("1-0") and is_base("12-0")
    assert not is_base("1-1") and not is_base("10-4")
