"""A calibrated intersection's held-out scores: every target and validation row
simulated on the held-out seeds (observed, simulated mean with a 95 % t-interval,
relative error, evaluation area), journaled run by run so an interrupted scoring
resumes; their CSV; and `tuner calibrate --score-area`, which scores a written
intersection again in another evaluation area, no search."""

from __future__ import annotations

import csv
import dataclasses
import json
import statistics as stats
import sys
from pathlib import Path
from typing import Protocol

from tuner.errors import InputError, ignore_ctrl_c_in_worker, workers_ignore_ctrl_c
from tuner.paths import digest, shown
from tuner.site.intersection import (
    EVALUATION_AREAS,
    EvaluationSettings,
    Intersection,
    load_intersection,
)
from tuner.stages.calibration_targets import Target, groups, relative_error, simulate


class Scored(Protocol):
    """What scoring reads of a calibration (a `tuner.stages.calibration_file.Calibration`)."""

    @property
    def path(self) -> Path: ...
    @property
    def targets(self) -> tuple[Target, ...]: ...
    @property
    def validation(self) -> tuple[Target, ...]: ...
    @property
    def output(self) -> Path: ...
    @property
    def heldout_seeds(self) -> tuple[int, ...]: ...
    @property
    def horizon_s(self) -> float | None: ...
    @property
    def scores_path(self) -> Path: ...


def _heldout_task(
    intersection: Intersection, targets: list[Target], seed: int, horizon_s: float | None
) -> tuple[int, tuple, list[float]]:
    ignore_ctrl_c_in_worker()
    return seed, targets[0].run_key, simulate(intersection, targets, seed, horizon_s)


def score(calibration: Scored, intersection: Intersection, jobs: int) -> list[dict]:
    """Every target and validation row of `calibration` on the held-out seeds: observed,
    simulated mean with a 95 % t-interval over seeds, relative error, and the
    intersection's evaluation area. Each run is appended to a journal as it finishes,
    so an interrupted scoring resumes."""
    from joblib import Parallel, delayed
    from tqdm import tqdm

    from tuner.stages.statistics import mean_ci

    rows = [("calibration", t) for t in calibration.targets]
    rows += [("validation", t) for t in calibration.validation]
    everything = tuple(t for _, t in rows)
    by_key = groups(everything)
    journal = calibration.output.with_suffix(".journal.jsonl")
    settings = digest(intersection.simulation, intersection.evaluation, calibration.horizon_s)
    done: dict[tuple[int, str], list[float]] = {}
    if journal.exists():
        for line in journal.read_text().splitlines():
            record = json.loads(line)
            if record["settings"] == settings:
                done[(record["seed"], record["key"])] = record["values"]
    pending = [
        (seed, key)
        for key in by_key
        for seed in calibration.heldout_seeds
        if (seed, json.dumps(key)) not in done
    ]
    bar = tqdm(
        total=len(by_key) * len(calibration.heldout_seeds),
        initial=len(done),
        desc="held-out scores",
        unit="run",
        file=sys.stderr,
        dynamic_ncols=True,
        disable=not sys.stderr.isatty(),
    )
    tasks = (
        delayed(_heldout_task)(
            intersection, [everything[i] for i in by_key[key]], seed, calibration.horizon_s
        )
        for seed, key in pending
    )
    try:
        if pending:
            parallel = Parallel(
                n_jobs=min(jobs, len(pending)),
                backend="loky",
                batch_size=1,
                return_as="generator_unordered",
            )
            with workers_ignore_ctrl_c():  # the pool starts here
                finished = parallel(tasks)
            with open(journal, "a") as handle:
                for seed, key, values in finished:
                    record = {
                        "settings": settings,
                        "seed": seed,
                        "key": json.dumps(key),
                        "values": values,
                    }
                    handle.write(json.dumps(record) + "\n")
                    handle.flush()
                    done[(seed, record["key"])] = values
                    bar.update(1)
    finally:
        bar.close()
    out = []
    for i, (role, target) in enumerate(rows):
        key = target.run_key
        position = by_key[key].index(i)
        values = [done[(seed, json.dumps(key))][position] for seed in calibration.heldout_seeds]
        mean = stats.fmean(values)
        low, high = mean_ci(values)  # (NaN, NaN) for one seed
        out.append(
            target.row()
            | {
                "role": role,
                "simulated": mean,
                "ci_low": low,
                "ci_high": high,
                "seeds": len(values),
                "error_pct": 100.0 * relative_error(mean, target.value),
                "area": intersection.evaluation.area,
            }
        )
    return out


def area_scores_path(intersection_file: Path, area: str) -> Path:
    """Where `tuner calibrate --score-area AREA` writes the held-out scores of a
    calibrated intersection in an evaluation area other than its own."""
    return Path(intersection_file).with_suffix(f".{area}.scores.csv")


def write_scores(path: Path, scores: list[dict]) -> Path:
    columns = [
        "role",
        "label",
        "profile",
        "arrivals",
        "controller",
        "street",
        "measure",
        "period",
        "weight",
        "observed",
        "simulated",
        "ci_low",
        "ci_high",
        "seeds",
        "error_pct",
        "area",
    ]
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as handle:
        writer = csv.DictWriter(handle, columns, extrasaction="ignore")
        writer.writeheader()
        for row in scores:
            writer.writerow(
                {k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in row.items()}
            )
    tmp.replace(path)
    return path


def summary(scores: list[dict]) -> dict[str, float]:
    """Median and largest absolute relative error of the calibration delays."""
    delays = [
        abs(r["error_pct"])
        for r in scores
        if r["role"] == "calibration" and r["measure"] == "delay_s"
    ]
    if not delays:
        return {}
    return {
        "median_abs_delay_error_pct": stats.median(delays),
        "max_abs_delay_error_pct": max(delays),
    }


def score_area(calibration: Scored, area: str, jobs: int = 1) -> Path:
    """Score the calibrated intersection already written, no search, on the
    held-out seeds it records, in evaluation area `area`: its scores file in its
    own area, `area_scores_path` in another."""
    if area not in EVALUATION_AREAS:
        raise InputError(f"--score-area: unknown {area!r}; choose {', '.join(EVALUATION_AREAS)}")
    if jobs < 1:
        raise InputError(f"--jobs: must be >= 1, got {jobs}")
    where = shown(calibration.output)
    if not calibration.output.exists():
        raise InputError(
            f"{where}: not written yet; run `tuner calibrate {shown(calibration.path)}` first"
        )
    written = load_intersection(calibration.output)
    recorded = written.calibration.get("heldout_seeds")
    seeds = [calibration.heldout_seeds[0], calibration.heldout_seeds[-1]]
    if recorded != seeds:
        raise InputError(
            f"{where}: records held-out seeds {recorded}, "
            f"{calibration.path.name} gives {seeds}; score with the file that "
            "wrote it"
        )
    intersection = dataclasses.replace(written, evaluation=EvaluationSettings(area))
    own = area == written.evaluation.area
    path = calibration.scores_path if own else area_scores_path(calibration.output, area)
    print(
        f"scoring {where} in the {area} evaluation area on held-out seeds {seeds[0]}-{seeds[1]}",
        flush=True,
    )
    write_scores(path, score(calibration, intersection, jobs))
    print(f"scores: {shown(path)}")
    return path
