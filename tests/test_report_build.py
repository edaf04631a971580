"""tuner.report.build: the whole report, its swap into place, the engineer's own
report, and the command line."""

from __future__ import annotations

import pytest
from report_fakes import read, write_experiment, write_studies

from tuner.cli import main
from tuner.report import engineer, paper
from tuner.report.build import build_report


def test_rebuilding_gives_identical_tables(fake):
    experiment = fake()
    out = build_report(experiment).parent
    first = {p.name: p.read_bytes() for p in sorted(out.glob("*.csv"))}
    first_md = (out / "report.md").read_bytes()
    assert len(first) == 6
    build_report(experiment)
    assert {p.name: p.read_bytes() for p in sorted(out.glob("*.csv"))} == first
    assert (out / "report.md").read_bytes() == first_md


def test_a_failed_build_leaves_the_previous_report_intact(fake, monkeypatch):
    experiment = fake()
    out = build_report(experiment).parent
    before = {p.name: p.read_bytes() for p in sorted(out.iterdir())}
    (out / "stale.csv").write_text("from an older build\n")

    def broken(*args):
        raise RuntimeError("a section failed")

    with monkeypatch.context() as patch, pytest.raises(RuntimeError, match="a section failed"):
        patch.setattr(paper, "table8", broken)  # after every CSV and figure is written
        build_report(experiment)
    assert {p.name: p.read_bytes() for p in sorted(out.iterdir())} == {
        **before,
        "stale.csv": b"from an older build\n",
    }
    assert sorted(p.name for p in out.parent.iterdir()) == ["fake"]  # no temporary left
    build_report(experiment)
    assert not (out / "stale.csv").exists()  # the new build replaced the whole directory
    assert {p.name for p in out.iterdir()} == set(before)


def test_one_profile_skips_what_is_absent_and_says_so(fake):
    experiment = fake(profiles=("profile1",), name="small", horizon_s=900.0, figures=True)
    path = build_report(experiment)
    table = read(path.parent / "table5_random.csv")
    assert list(table["scenario"]) == ["1-1", "1-2", "1-3", "1-4"]
    text = path.read_text()
    assert "profile2, profile3 are not in this experiment" in text
    assert "Figs. 8 and 10 (scenario 3-1" in text
    assert "fig7_series_1-1.png" in text and "fig9_greens_1-1.png" in text
    assert "fig8_series_3-1.png" not in text
    assert "only 15 minutes" in text


def test_own_profile_report_leads_with_the_timing_sheet(fake):
    """The README's own profile: a timing sheet and QL-B against typical control, no
    paper claims, columns or table numbering, and no estimator experiment."""
    experiment = fake(profiles=("own",), name="mine", figures=True)
    path = build_report(experiment)
    out, text = path.parent, path.read_text()
    headings = [line for line in text.splitlines() if line.startswith("#")]
    assert headings[:5] == [
        "# Signal timing report: mine",
        "## Summary",
        "## Recommended timing",
        "### main-and-5th",
        "## QL-B against typical actuated control",
    ]
    for absent in (
        "Table 3",
        "Table 4",
        "Table 5",
        "Table 6",
        "Table 8",
        "Paper's claim",
        "Paper Typ",
        "paper's Fig",
        "Queue lengths from connected vehicles",
        "inconsistencies",
        "| Paper |",
    ):
        assert absent not in text, absent
    sheet = read(out / "timing_sheet.csv")
    assert set(sheet["parameter"]) == {
        "gmax1",
        "gmax2",
        "beta",
        "lb1",
        "lb2",
        "ub",
        "gmin1",
        "gmin2",
        "yellow",
        "all_red",
        "gap",
    }
    assert "| Typical actuated (fixed max greens) | `gmax1` |" in text
    assert "| Both controllers (the intersection's timing) | `yellow` | 2 s | yellow |" in text
    controllers = read(out / "controllers.csv")
    assert len(controllers) == 10 and set(controllers["arrivals"]) == {"random", "platoon"}
    assert "- main-and-5th, your demand (random arrivals): QL-B changes delay by -10.0 %" in text
    tuning = read(out / "tuning.csv")
    assert list(tuning["source"]) == ["reference", "tuned", "tuned"]  # typical has a reference
    assert sorted(p.name for p in out.glob("*.csv")) == [
        "controllers.csv",
        "timing_sheet.csv",
        "tuning.csv",
    ]
    figures = sorted(p.name for p in out.glob("*.png"))
    assert figures == [
        "greens_main-and-5th.png",
        "landscape_main-and-5th-ql.png",
        "landscape_main-and-5th-typical.png",
        "series_main-and-5th.png",
        "tuning_convergence.png",
    ]
    for name in figures:
        assert f"![{name}]({name})" in text


def test_mixed_experiment_has_paper_sections_only_for_the_papers_profiles(fake):
    experiment = fake(profiles=("profile1", "own"), name="mixed")
    path = build_report(experiment)
    out, text = path.parent, path.read_text()
    assert set(read(out / "table5_random.csv")["profile"]) == {"profile1"}
    assert set(read(out / "table4_optimum.csv")["profile"]) == {"profile1"}
    assert set(read(out / "controllers.csv")["profile"]) == {"main-and-5th"}
    assert "## Summary: which of the paper's conclusions hold here" in text
    assert "## Summary: profiles without paper values" in text
    assert text.index("## Recommended timing") < text.index("## Table 4")


def test_engineer_sections_say_when_results_are_missing():
    import pandas as pd

    class Experiment:
        horizon_s, studies = None, ()

    assert "No robustness results" in engineer.summary(Experiment(), pd.DataFrame())


def test_no_studies_says_run_tune_first(tmp_path, monkeypatch, capsys):
    from report_fakes import write_experiment

    monkeypatch.chdir(tmp_path)
    path = write_experiment(tmp_path)
    assert main(["report", str(path)]) == 2
    err = capsys.readouterr().err
    assert "tuner tune" in err and "first" in err
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_no_robustness_results_says_run_robustness_first(tmp_path, monkeypatch, capsys):
    from tuner.experiment.file import load_experiment

    monkeypatch.chdir(tmp_path)
    path = write_experiment(tmp_path, profiles=("profile1",))
    write_studies(load_experiment(path), trials=4)
    assert main(["report", str(path)]) == 2
    err = capsys.readouterr().err
    assert "tuner robustness" in err and "first" in err
    assert "Traceback" not in err
    assert not (tmp_path / "reports" / "fake").exists()


def test_report_help_has_an_example(capsys):
    with pytest.raises(SystemExit):
        main(["report", "--help"])
    out = capsys.readouterr().out
    assert "tuner report studies/" in out and "--no-saturation" not in out
