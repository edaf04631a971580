"""The robustness stage's results: one SQLite database, ``results/<name>/robustness.db``.

- ``runs``: one row per run and street (overall, major, minor), with the columns
  of `STORED_COLUMNS`, UNIQUE on (profile, scenario, arrivals, controller,
  params_source, estimator, penetration, seed, street);
- ``run_details``: the run's full `Evaluation.to_dict()` JSON (cycles and time
  series, for the figures) with its wall and CPU seconds, UNIQUE on the same
  key without street; a run is done when its row is here;
- ``meta``: the experiment's name, a hash of the settings that change the
  results (``identity``, of ``config``), the frozen parameters of each profile
  and params source run so far (``frozen``), and the stop-line saturation flow
  (``saturation_flow``, outside the identity), and the SUMO the runs were simulated
  on (``simulator``: "Eclipse SUMO sumo 1.28.0", for the report; a resume on
  another SUMO is refused, the wheel's upgrades too). Runs with the tuned and the
  paper's parameters live side by side; a database made under other settings,
  with other parameters for a source it holds, or by an older tuner (another
  ``schema``), is refused, never modified.

Each run is written in one transaction, so a killed stage keeps every finished
run; SQLite's journal makes a kill during a write harmless. Readers open the
file read-only.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
import time
from pathlib import Path
from typing import TYPE_CHECKING

from tuner.errors import InputError
from tuner.paths import shown
from tuner.simulation import simulator
from tuner.simulation.network import sumo_version
from tuner.simulation.outcome import Evaluation
from tuner.stages.planned_run import Run
from tuner.vocabulary import RUN_MEASURES, STREET_ROWS

if TYPE_CHECKING:
    import pandas as pd

    from tuner.experiment.file import Experiment

MEASURES = RUN_MEASURES
KEY = (
    "profile",
    "scenario",
    "arrivals",
    "controller",
    "params_source",
    "estimator",
    "penetration",
    "seed",
)
# What `load_results` returns (main stage: true queues); `load_sweep` adds the queue source.
COLUMNS = (
    "profile",
    "scenario",
    "major_scale",
    "minor_scale",
    "arrivals",
    "controller",
    "params_source",
    "params",
    "seed",
    "street",
    *MEASURES,
)
SWEEP_COLUMNS = (*COLUMNS[:8], "estimator", "penetration", *COLUMNS[8:])
STORED_COLUMNS = SWEEP_COLUMNS
DB_NAME = "robustness.db"
# 2: the queue source (estimator, penetration) is part of the key; 3: the frozen
# parameters per source in meta (and sweep runs from the corrected CV observation); 4: a
# cycle's greens as a list of records in the details (`tuner.simulation.measures.Cycle`)
SCHEMA_VERSION = "4"

_SCHEMA = f"""
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
    profile TEXT NOT NULL, scenario TEXT NOT NULL,
    major_scale REAL NOT NULL, minor_scale REAL NOT NULL,
    arrivals TEXT NOT NULL, controller TEXT NOT NULL, params_source TEXT NOT NULL,
    params TEXT NOT NULL,
    estimator TEXT NOT NULL DEFAULT 'true', penetration REAL NOT NULL DEFAULT 1.0,
    seed INTEGER NOT NULL, street TEXT NOT NULL,
    delay_s REAL, stops REAL, queue_m REAL, max_queue_m REAL,
    vehicles INTEGER, served INTEGER, max_outs INTEGER,
    UNIQUE ({", ".join(KEY)}, street)
);
CREATE TABLE IF NOT EXISTS run_details (
    profile TEXT NOT NULL, scenario TEXT NOT NULL, arrivals TEXT NOT NULL,
    controller TEXT NOT NULL, params_source TEXT NOT NULL,
    estimator TEXT NOT NULL DEFAULT 'true', penetration REAL NOT NULL DEFAULT 1.0,
    seed INTEGER NOT NULL,
    wall_s REAL NOT NULL, cpu_s REAL NOT NULL, details TEXT NOT NULL,
    UNIQUE ({", ".join(KEY)})
);
"""


def results_path(experiment: Experiment) -> Path:
    return Path(experiment.results_dir) / DB_NAME


# Settings that results of an earlier tuner recorded in their config and this one leaves
# out, since they change no simulation (the intersection's calibration record): ignored.
_NOT_SIMULATED = (("intersection", "calibration"),)


def identity(config: dict) -> str:
    """The settings' hash recorded in meta (this form since schema 1: kept so
    existing results stay valid)."""
    text = json.dumps(config, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _changed_settings(stored: dict, config: dict) -> list[str]:
    """The settings that differ between a stored config and this one, as dotted
    names down to the changed field ("intersection.simulation.vehicle.tau")."""
    stored = json.loads(json.dumps(stored))
    for parent, key in _NOT_SIMULATED:
        stored.get(parent, {}).pop(key, None)
    return _differences(stored, json.loads(json.dumps(config)), "")


def _differences(old: object, new: object, name: str) -> list[str]:
    if isinstance(old, dict) and isinstance(new, dict):
        return [
            changed
            for key in sorted(old.keys() | new.keys())
            for changed in _differences(old.get(key), new.get(key), f"{name}{key}.")
        ]
    return [] if old == new else [name.rstrip(".")]


# --------------------------------------------------------------------------- checks


def _read_only(path: Path) -> sqlite3.Connection:
    """Open without any chance of writing (a refused database stays byte-identical)."""
    return sqlite3.connect(f"{path.resolve().as_uri()}?mode=ro", uri=True)


def read_meta(path: Path) -> dict[str, str] | None:
    """The meta table of a database, read-only; None when there is no file or no
    meta yet."""
    if not path.exists():
        return None
    try:
        conn = _read_only(path)
        try:
            tables = {r[0] for r in conn.execute("SELECT name FROM sqlite_master")}
            if "meta" not in tables:
                runs = "runs" in tables and conn.execute("SELECT 1 FROM runs LIMIT 1").fetchone()
                return {"_unknown": "1"} if runs else None
            return dict(conn.execute("SELECT key, value FROM meta"))
        finally:
            conn.close()
    except sqlite3.DatabaseError as error:
        raise InputError(
            f"{shown(path)}: not a tuner results database ({error}); move it away and rerun"
        ) from None


def check_identity(path: Path, name: str, config: dict, frozen: dict) -> bool:
    """Refuse (InputError) a database made by another experiment, other
    settings (naming each changed field) or other parameters for a (profile,
    params source) it holds, without touching it. Returns True when it is ours
    and initialised."""
    meta = read_meta(path)
    if meta is None:
        return False
    where = shown(path)
    if "_unknown" in meta or "identity" not in meta:
        raise InputError(f"{where}: results without an experiment record; move it away and rerun")
    if meta.get("name") != name:
        raise InputError(
            f"{where}: holds results of experiment {meta.get('name')!r}, not "
            f"{name!r}; move it away or use that experiment's file"
        )
    _check_schema(path, meta)
    simulated_on, now = meta.get("simulator"), sumo_version()
    if simulated_on is not None and simulated_on != now:
        raise InputError(
            f"{where}: its runs were simulated on {simulated_on}, this is {now}; run on "
            f"that SUMO ({simulator.SUMO_HOME_VARIABLE}) or move the file away to start afresh"
        )
    stored = json.loads(meta.get("config", "{}"))
    changed = _changed_settings(stored, config) if meta["identity"] != identity(config) else []
    if changed:
        raise InputError(
            f"{where}: made with other settings (changed: {', '.join(changed)}); "
            "move the file away to start afresh"
        )
    stored_frozen = json.loads(meta.get("frozen", "{}"))
    for profile, sources in json.loads(json.dumps(frozen)).items():
        for source, params in sources.items():
            old = stored_frozen.get(profile, {}).get(source)
            if old is not None and old != params:
                changes = "; ".join(
                    f"{c} {old.get(c)} now {params[c]}" for c in params if old.get(c) != params[c]
                )
                raise InputError(
                    f"{where}: holds {profile} runs with other {source} parameters ({changes}); "
                    "move the file away to start afresh"
                )
    return True


def _check_schema(path: Path, meta: dict) -> None:
    if meta.get("schema") != SCHEMA_VERSION:
        raise InputError(
            f"{shown(path)}: made by another tuner version (results schema "
            f"{meta.get('schema', '?')}, this one writes {SCHEMA_VERSION}); move it away and rerun"
        )


# --------------------------------------------------------------------------- writing


def open_for_writing(
    path: Path, name: str, config: dict, frozen: dict, initialised: bool
) -> sqlite3.Connection:
    """Open (after `check_identity`), creating the tables when new; add
    `frozen`'s parameters to those recorded."""
    path.parent.mkdir(parents=True, exist_ok=True)
    conn = sqlite3.connect(path, timeout=60)
    with conn:
        if not initialised:
            conn.executescript(_SCHEMA)
            conn.executemany(
                "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)",
                [
                    ("name", name),
                    ("identity", identity(config)),
                    ("config", json.dumps(config, sort_keys=True)),
                    ("schema", SCHEMA_VERSION),
                    ("created", time.strftime("%Y-%m-%dT%H:%M:%S%z")),
                ],
            )
        # a database made before the simulator was recorded gains it on its first resume
        conn.execute(
            "INSERT OR IGNORE INTO meta (key, value) VALUES ('simulator', ?)", (sumo_version(),)
        )
        recorded = json.loads(_meta_value(conn, "frozen") or "{}")
        merged = json.loads(json.dumps(recorded))
        for profile, sources in json.loads(json.dumps(frozen)).items():
            merged.setdefault(profile, {}).update(sources)
        if merged != recorded:  # an unchanged file stays byte-identical
            conn.execute(
                "INSERT OR REPLACE INTO meta (key, value) VALUES ('frozen', ?)",
                (json.dumps(merged, sort_keys=True),),
            )
    return conn


def _meta_value(conn: sqlite3.Connection, key: str) -> str | None:
    row = conn.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
    return row[0] if row else None


def done(conn: sqlite3.Connection) -> set[tuple]:
    """The keys of every saved run."""
    return {tuple(r) for r in conn.execute(f"SELECT {', '.join(KEY)} FROM run_details")}


def save(
    conn: sqlite3.Connection, run: Run, evaluation: Evaluation, wall_s: float, cpu_s: float
) -> None:
    """One run: its street rows (overall, major, minor; a network site's overall
    alone, its phases being in the details) and its details, in one transaction."""
    measured = {"overall": evaluation.overall, **evaluation.streets}
    params = json.dumps(run.params, sort_keys=True)
    rows = [
        (
            run.profile,
            run.scenario,
            run.major_scale,
            run.minor_scale,
            run.arrivals,
            run.controller,
            run.params_source,
            params,
            run.estimator,
            run.penetration,
            run.seed,
            street,
            *(getattr(measured[street], m) for m in MEASURES),
        )
        for street in STREET_ROWS
        if street in measured
    ]
    with conn:
        conn.executemany(
            f"INSERT OR IGNORE INTO runs ({', '.join(STORED_COLUMNS)}) "
            f"VALUES ({', '.join('?' * len(STORED_COLUMNS))})",
            rows,
        )
        conn.execute(
            f"INSERT OR IGNORE INTO run_details ({', '.join(KEY)}, wall_s, cpu_s, details) "
            f"VALUES ({', '.join('?' * (len(KEY) + 3))})",
            (*run.key, wall_s, cpu_s, json.dumps(evaluation.to_dict())),
        )


def saved_twin(conn: sqlite3.Connection, run: Run) -> Evaluation | None:
    """A saved run that simulated exactly what `run` would."""
    joined = " AND ".join(f"r.{k} = d.{k}" for k in KEY)
    wanted = " AND ".join(f"d.{k} = ?" for k in KEY if k != "params_source")
    row = conn.execute(
        f"SELECT d.details FROM run_details d JOIN runs r ON {joined} AND r.street = 'overall' "
        f"WHERE {wanted} AND r.params = ? LIMIT 1",
        run.simulation,
    ).fetchone()
    return Evaluation.from_dict(json.loads(row[0])) if row else None


def has_saturation_flow(conn: sqlite3.Connection) -> bool:
    return _meta_value(conn, "saturation_flow") is not None


def save_saturation_flow(conn: sqlite3.Connection, record: dict) -> None:
    """Store the saturation flow: ``veh_h``, ``source`` ("calibration" or
    "simulated"), ``sumo`` (version) and, when simulated, ``seeds``."""
    with conn:
        conn.execute(
            "INSERT OR REPLACE INTO meta (key, value) VALUES ('saturation_flow', ?)",
            (json.dumps(record, sort_keys=True),),
        )


# --------------------------------------------------------------------------- reading


def connect(experiment: Experiment) -> sqlite3.Connection:
    """A read-only connection to this experiment's results; InputError when the
    stage has not run or the file is another experiment's or another schema's."""
    path = results_path(experiment)
    meta = read_meta(path)
    if meta is None:
        raise InputError(
            f"no robustness results for {experiment.name}: "
            f"run `tuner robustness {shown(experiment.path)}` first"
        )
    if meta.get("name") != experiment.name:
        raise InputError(
            f"{shown(path)}: holds results of experiment {meta.get('name')!r}, "
            f"not {experiment.name!r}; move it away and rerun the stage"
        )
    _check_schema(path, meta)
    return _read_only(path)


def simulated_on(experiment: Experiment) -> str | None:
    """The SUMO the stage's runs were simulated on, as its first line names it
    ("Eclipse SUMO sumo 1.28.0"); None before any run, or for a database made before
    tuner recorded it."""
    meta = read_meta(results_path(experiment))
    return None if meta is None else meta.get("simulator")


def saturation_flow_veh_h(experiment: Experiment) -> float | None:
    """The stop-line saturation flow (veh/h per lane) the robustness stage stored
    for this experiment's intersection; None before the stage has stored one.
    InputError as `connect` for a file of another experiment or schema."""
    if read_meta(results_path(experiment)) is None:
        return None
    conn = connect(experiment)
    try:
        record = _meta_value(conn, "saturation_flow")
    finally:
        conn.close()
    return None if record is None else float(json.loads(record)["veh_h"])


def load_results(experiment: Experiment, sweep: bool = False) -> pd.DataFrame:
    """Every saved main-stage run (true queues) as a pandas DataFrame, one row
    per run and street; ``sweep=True``: the penetration sweep's runs instead
    (`load_sweep`).

    Columns (`COLUMNS`): profile, scenario ("1-0" ... "1-4"), major_scale,
    minor_scale, arrivals, controller, params_source ("best" or "paper"), params
    (JSON text), seed, street ("overall", "major", "minor"), delay_s, stops,
    queue_m, max_queue_m, vehicles, served, max_outs.
    """
    import pandas as pd

    if sweep:
        return load_sweep(experiment)
    conn = connect(experiment)
    try:
        df = pd.read_sql_query(
            f"SELECT {', '.join(COLUMNS)} FROM runs WHERE estimator = 'true' "
            f"ORDER BY {', '.join(KEY)}, street",
            conn,
        )
    finally:
        conn.close()
    if df.empty:
        raise InputError(
            f"no robustness results for {experiment.name}: "
            f"run `tuner robustness {shown(experiment.path)}` first"
        )
    return df


def load_sweep(experiment: Experiment) -> pd.DataFrame:
    """The penetration sweep's runs (QL-B from CV estimates), one row per run and
    street: the columns of `SWEEP_COLUMNS` (`COLUMNS` plus estimator and
    penetration). Empty (with those columns) when the stage has no sweep runs;
    InputError when the stage has not run. The paired baseline, typical control
    on the same scenario and seeds, is in `load_results`."""
    import pandas as pd

    conn = connect(experiment)
    try:
        return pd.read_sql_query(
            f"SELECT {', '.join(SWEEP_COLUMNS)} FROM runs WHERE estimator != 'true' "
            f"ORDER BY {', '.join(KEY)}, street",
            conn,
        )
    finally:
        conn.close()


def load_run(
    experiment: Experiment,
    profile: str,
    scenario: str,
    arrivals: str,
    controller: str,
    seed: int,
    params_source: str | None = None,
    estimator: str = "true",
    penetration: float = 1.0,
) -> Evaluation:
    """One run's every measure, cycles and time series.

    ``params_source=None`` takes the tuned parameters' run ("best") when there
    is one, else the only one saved. ``estimator`` and ``penetration`` pick a
    run of the penetration sweep (default: the main stage's true queues).
    """
    conn = connect(experiment)
    try:
        rows = conn.execute(
            "SELECT params_source, details FROM run_details WHERE profile = ? AND scenario = ? "
            "AND arrivals = ? AND controller = ? AND seed = ? AND estimator = ? "
            "AND penetration = ?",
            (profile, scenario, arrivals, controller, int(seed), estimator, float(penetration)),
        ).fetchall()
    finally:
        conn.close()
    found = dict(rows)
    if params_source is None:
        params_source = "best" if "best" in found else next(iter(found), None)
    if params_source not in found:
        raise InputError(
            f"no robustness run {profile} {scenario} {arrivals} {controller} seed {seed}"
            + (f" ({params_source} params)" if params_source else "")
            + ("" if estimator == "true" else f" from {estimator} at p = {penetration:g}")
            + f" in {experiment.name}: run `tuner robustness {shown(experiment.path)}`"
        )
    return Evaluation.from_dict(json.loads(found[params_source]))
