"""The robustness stage's runs on a Dask distributed cluster (`--cluster tcp://HOST:8786`).

`execute` is the stand-in for `robustness.execute`: it submits every run to the
scheduler and hands each result back in this process as it arrives, where the
stage writes it into the results database. Every machine's workers need the
same tuner and SUMO (`pip install -e '.[cluster]'`), and one thread each:
libsumo holds one simulation per process, so `connect` refuses workers with more.

A worker lost mid-run (killed, its machine gone) is replaced by its nanny and
the scheduler reruns its runs elsewhere; each future is handed back once, so
nothing is lost or doubled. Ctrl-C (or a failing run) cancels every run not yet
done; the saved ones stay and a rerun does the rest. libsumo's SWIG exceptions
do not pickle (the parent would see an unreadable repr), so a task raises
`TaskError` with their text instead.
"""

from __future__ import annotations

import functools
import pickle
import uuid
from collections.abc import Callable
from typing import TYPE_CHECKING, TypeVar

from tuner.errors import InputError, WorkerError

if TYPE_CHECKING:
    from distributed import Client

    from tuner.experiment.file import Experiment
    from tuner.simulation.outcome import Evaluation
    from tuner.site.profile import Profile
    from tuner.site.site import Site
    from tuner.stages.planned_run import Run

Result = TypeVar("Result")

CONNECT_TIMEOUT_S = 10


class TaskError(RuntimeError):
    """A run failed on a worker with an exception that cannot cross the network."""


def _crosses(error: BaseException | None) -> bool:
    """Whether `error` and the exceptions chained to it pickle (distributed sends
    the chain; when one link does not, the parent gets only a repr)."""
    while error is not None:
        try:
            pickle.loads(pickle.dumps(error))
        except Exception:  # noqa: BLE001 - whatever stops it crossing
            return False
        error = error.__cause__ or error.__context__
    return True


def plain_errors(function: Callable[..., Result]) -> Callable[..., Result]:
    """`function`, raising TaskError with the text of an exception that would not pickle."""

    @functools.wraps(function)
    def task(*args: object) -> Result:
        try:
            return function(*args)
        except Exception as error:  # noqa: BLE001 - re-raised as it is, or as its text
            if _crosses(error):
                raise
            message = f"{type(error).__name__}: {error}"
        raise TaskError(message)  # outside `except`: no unpicklable __context__

    return task


def connect(address: str) -> Client:
    """A client of the scheduler at `address`, whose workers run one thread each;
    InputError naming the fix otherwise."""
    from distributed import Client

    try:
        client = Client(address, timeout=f"{CONNECT_TIMEOUT_S}s")
    except (OSError, TimeoutError, ValueError) as error:
        raise InputError(
            f"--cluster: no Dask scheduler at {address} ({error}); start one with "
            "`dask scheduler` and workers with `dask worker tcp://HOST:8786 --nthreads 1`"
        ) from None
    threads = client.nthreads()
    crowded = sorted(worker for worker, n in threads.items() if n > 1)
    if crowded:
        client.close()
        raise InputError(
            f"--cluster: worker {crowded[0]} runs {threads[crowded[0]]} threads "
            f"({len(crowded)} of {len(threads)} workers run more than one); libsumo holds one "
            "simulation per process: start workers with `--nthreads 1` (and --nworkers N)"
        )
    if not threads:
        print(f"tuner: note: --cluster: {address} has no workers yet; the runs wait for them")
    return client


def workers(client: Client) -> int:
    """The cluster's worker processes now (for the stage's summary)."""
    return len(client.nthreads())


def execute(
    client: Client,
    simulate: Callable[
        [Site, Profile | None, float | None, Run],
        tuple[Run, Evaluation, float, float],
    ],
    experiment: Experiment,
    runs: list[Run],
    on_result: Callable[[Run, Evaluation, float, float], None],
) -> None:
    """`robustness.execute` on the cluster: `simulate(intersection, profile,
    horizon_s, run)` each of `runs` on its workers and call `on_result(run,
    evaluation, wall_s, cpu_s)` here as each finishes (in any order). An exception
    from `on_result` (or Ctrl-C) cancels the runs not yet done."""
    from distributed import KilledWorker, as_completed

    task = plain_errors(simulate)
    batch = uuid.uuid4().hex[:8]  # keys of this call only: never an earlier stage's results
    futures = [
        client.submit(
            task,
            experiment.intersection,
            experiment.profile(run.profile),
            experiment.horizon_s,
            run,
            key=f"tuner-run-{batch}-{i}",
            pure=False,
        )
        for i, run in enumerate(runs)
    ]
    try:
        for future in as_completed(futures):
            on_result(*future.result())
            future.release()  # saved: the scheduler may forget it
    except KilledWorker as error:
        client.cancel(futures)
        raise WorkerError(
            f"--cluster: every one of the {error.allowed_failures + 1} workers that ran one run "
            "died (out of memory? see the workers' logs); finished runs are saved, rerun to resume"
        ) from None
    except BaseException:
        client.cancel(futures)
        raise
