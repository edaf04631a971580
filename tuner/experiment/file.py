"""Experiment files (studies/*.toml): which studies to tune, how to test them,
and where their outputs go.

An experiment names a set of studies (profile x controller: `tuner.experiment.study`),
the robustness stage's settings (`tuner.experiment.robustness`) and the
queue-estimator experiment's. Read through `tuner.config` into frozen dataclasses;
every check is made on loading, so a bad file fails every command the same way,
naming its field.

Outputs live under a root directory (`tuner.experiment.root`): ROOT/studies/<name>.db
(the Optuna studies), ROOT/results/<name>/ (the robustness stage), ROOT/reports/<name>/
(the report) and ROOT/reports/estimation/ (the queue-estimator experiment). Input
paths in the file (an intersection) are relative to the file's folder.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from tuner.config import Table, read_toml
from tuner.errors import InputError
from tuner.experiment.robustness import Robustness, read_robustness
from tuner.experiment.root import output_root
from tuner.experiment.study import STUDY_FIELDS, Study, read_study
from tuner.simulation.sites import load_site
from tuner.site.intersection import (
    INTERSECTION_FILE,
    Intersection,
    intersection_path,
)
from tuner.site.profile import Profile
from tuner.site.site import Site

FIELDS = (
    "name",
    "intersection",
    "horizon_s",
    "training_seeds",
    "defaults",
    "study",
    "robustness",
    "estimation",
)


@dataclass(frozen=True)
class Estimation:
    """The queue-estimator experiment that `tuner run` runs before the report."""

    seeds: int = 5
    horizon_s: float = 3600.0


@dataclass(frozen=True)
class Experiment:
    """A whole experiment file, resolved and validated, and its output root."""

    name: str
    path: Path
    root: Path
    intersection: Site
    intersection_file: Path
    horizon_s: float | None
    studies: tuple[Study, ...]
    robustness: Robustness
    estimation: Estimation | None = None

    @property
    def profiles(self) -> tuple[str, ...]:
        """The studies' profile names, each once, in file order."""
        return tuple(dict.fromkeys(s.profile.name for s in self.studies if s.profile))

    @property
    def demands(self) -> tuple[str, ...]:
        """The studies' demands, each once, in file order: the profiles, or a network
        site's own (its name)."""
        return tuple(dict.fromkeys(s.demand for s in self.studies))

    @property
    def template(self) -> Intersection:
        """The paper's template intersection, for what only it has (its geometry, its
        two streets' timing); InputError on any other site."""
        if not isinstance(self.intersection, Intersection):
            raise InputError(f"{self.path.name}: this needs the paper's template intersection")
        return self.intersection

    def profile(self, demand: str) -> Profile | None:
        """The profile a demand name stands for (None: a network site's own)."""
        return next((s.profile for s in self.studies if s.demand == demand), None)

    @property
    def storage_path(self) -> Path:
        """The default storage's SQLite file."""
        return self.root / "studies" / f"{self.name}.db"

    @property
    def storage_url(self) -> str:
        return f"sqlite:///{self.storage_path}"

    @property
    def results_dir(self) -> Path:
        return self.root / "results" / self.name

    @property
    def report_dir(self) -> Path:
        return self.root / "reports" / self.name

    @property
    def estimation_dir(self) -> Path:
        """The queue-estimator experiment's tables and figure, which the report reads."""
        return self.root / "reports" / "estimation"

    def study(self, name: str) -> Study:
        for study in self.studies:
            if study.name == name:
                return study
        known = ", ".join(s.name for s in self.studies)
        raise InputError(f"--only: no study named {name!r} in {self.path.name}; known: {known}")


def _estimation(table: Table | None) -> Estimation | None:
    if table is None:
        return None
    table.allow(("seeds", "horizon_s"))
    return Estimation(
        table.integer("seeds", Estimation.seeds, ge=1),
        table.number("horizon_s", Estimation.horizon_s, gt=0),
    )


def load_experiment(path: Path | str, root: Path | str | None = None) -> Experiment:
    """Read and validate an experiment file; its outputs go under `root` (an
    existing directory; default: the current directory)."""
    path = Path(path)
    root = output_root(root)
    table = read_toml(path, "experiment")
    table.allow(FIELDS)
    name = table.string("name", path.stem)
    table.check(
        re.fullmatch(r"[\w-][\w.-]*", name) is not None,
        "name",
        f"{name!r} cannot name files",
        "use letters, digits, '-', '_' and '.'",
    )
    intersection_name = table.string("intersection", str(INTERSECTION_FILE))
    intersection_file = table.located(
        "intersection", intersection_path, intersection_name, path.parent
    ).resolve()
    intersection = table.located("intersection", load_site, intersection_file)
    if intersection.own_demand:
        table.check(
            "horizon_s" not in table,
            "horizon_s",
            "a SUMO-network site runs its own period ([network] begin_s to end_s)",
            "leave it out",
        )
    training_seeds = table.seeds("training_seeds")
    defaults = table.table("defaults", Table({}, table.file, "defaults"))
    defaults.allow(STUDY_FIELDS)
    studies = []
    for study in table.tables("study"):
        study.allow(STUDY_FIELDS)
        with_defaults = Table(study.data, study.file, study.name, defaults=defaults)
        studies.append(
            read_study(with_defaults, training_seeds, intersection, intersection_file.stem)
        )
    names = [s.name for s in studies]
    table.check(
        len(set(names)) == len(names),
        "study",
        f"study names must be unique, got {', '.join(names)}",
        "give the studies of one profile and controller a name each",
    )
    return Experiment(
        name=name,
        path=path.resolve(),
        root=root,
        intersection=intersection,
        intersection_file=intersection_file,
        horizon_s=table.number("horizon_s", None, gt=0),
        studies=tuple(studies),
        robustness=read_robustness(table, training_seeds, studies, intersection),
        estimation=_site_estimation(table, intersection),
    )


def _site_estimation(table: Table, intersection: Site) -> Estimation | None:
    if not intersection.paper_template:
        table.check(
            "estimation" not in table,
            "estimation",
            "the queue-estimator experiment needs the paper's one-lane approaches",
            "leave [estimation] out",
        )
        return None
    return _estimation(table.table("estimation", None))
