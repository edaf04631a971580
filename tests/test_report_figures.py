"""tuner.report.figures: every figure drawn, linked and captioned; the data they draw."""

from __future__ import annotations

import math
from types import SimpleNamespace

from report_fakes import fake_run

from tuner.report import figures
from tuner.report.build import build_report


def test_every_linked_image_exists_and_has_a_caption(fake):
    experiment = fake(figures=True)
    path = build_report(experiment)
    text = path.read_text()
    lines = text.splitlines()
    images = [i for i, line in enumerate(lines) if line.startswith("![")]
    assert len(images) >= 10  # Figs. 7-10, convergence, 6 landscapes, comparison
    for i in images:
        name = lines[i].split("(")[1].rstrip(")")
        assert (path.parent / name).stat().st_size > 10_000
        assert lines[i + 2].startswith("*") and len(lines[i + 2]) > 40
    assert sorted(p.name for p in path.parent.glob("*.png")) == sorted(
        lines[i].split("(")[1].rstrip(")") for i in images
    )
    assert "### Performance over time (paper's Figs. 7-8)" in text


def test_mean_time_series_pools_vehicles_and_averages_queues():
    runs = {
        c: [fake_run(None, "profile1", "1-1", "platoon", c, s) for s in (1, 2)]
        for c in ("typical", "ql")
    }
    series = figures.mean_time_series(runs, 300.0)
    assert len(series) == 2 * 2 * 12 and (series["seeds"] == 2).all()
    first = series[(series["controller"] == "ql") & (series["street"] == "minor")].iloc[0]
    delays = [r.time_series[12].delay_s for r in runs["ql"]]  # minor, first bin
    assert math.isclose(first["delay_s"], sum(delays) / 2)  # equal vehicles: the plain mean
    assert first["vehicles"] == 160


def test_complete_cycles_leave_the_last_incomplete_one_out():
    run = fake_run(None, "profile1", "1-1", "random", "typical", 3)
    complete = figures.complete_cycles(run)
    assert complete == run.cycles[:59]  # the last cycle is incomplete
    assert all(c.complete for c in complete)


def test_the_convergence_caption_names_the_pruner_the_studies_used(fake):
    def caption(pruner):
        text = build_report(fake(profiles=("profile1",), name=pruner, pruner=pruner)).read_text()
        return next(line for line in text.splitlines() if "mean training delay against" in line)

    assert "trials stopped by the Wilcoxon pruner" in caption("wilcoxon")
    unpruned = caption("none")
    assert "Wilcoxon" not in unpruned and 'pruner "none"' in unpruned
    studies = [
        SimpleNamespace(study=SimpleNamespace(name=name, pruner=pruner))
        for name, pruner in (("a-typical", "wilcoxon"), ("a-ql", "none"))
    ]
    assert "Wilcoxon pruner (in a-typical; the others: none)" in figures._pruning(studies)
