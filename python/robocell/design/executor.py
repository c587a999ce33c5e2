"""Where candidates are evaluated: in this process, on any
:class:`concurrent.futures.Executor`, or through ``dask.distributed`` (a
:class:`~dask.distributed.LocalCluster` started here, a scheduler address, or a
:class:`~dask.distributed.Client` the caller passes).

Every runner takes a batch of tasks and yields ``(index, result)`` as the tasks finish;
the search (robocell.design.search) stores each result as it arrives and reduces the
batch in index order, so the outcome does not depend on the runner or the number of
workers. Dask is optional (``pip install 'robocell[design]'``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Executor, as_completed
from typing import Any

from robocell.errors import InputError


class InProcess:
    """Evaluate the tasks one after the other in this process."""

    workers = 1
    name = "in-process"

    def run(
        self, fn: Callable[..., Any], shared: Any, tasks: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, Any]]:
        for i, t in enumerate(tasks):
            yield i, fn(shared, *t)

    def close(self) -> None:
        pass


class FuturesRunner:
    """Evaluate on a :class:`concurrent.futures.Executor` (a process pool, or any
    executor with that interface); ``fn`` and its arguments must pickle."""

    name = "executor"

    def __init__(self, executor: Executor, workers: int | None = None) -> None:
        self.executor = executor
        self.workers = workers or int(getattr(executor, "_max_workers", 1) or 1)

    def run(
        self, fn: Callable[..., Any], shared: Any, tasks: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, Any]]:
        futs = {self.executor.submit(fn, shared, *t): i for i, t in enumerate(tasks)}
        for f in as_completed(futs):
            yield futs[f], f.result()

    def close(self) -> None:
        pass


def _apply_chunk(
    chunk: list[tuple[int, tuple[Any, ...]]], fn: Callable[..., Any], shared: Any
) -> list[tuple[int, Any]]:
    return [(i, fn(shared, *task)) for i, task in chunk]


class DaskRunner:
    """Evaluate through a ``dask.distributed`` client: the shared context is scattered to
    every worker once, then each batch goes as two chunks of candidates per worker
    (``pure=False``: nothing is taken from Dask's cache). ``owned`` clients (and clusters) are closed by
    :meth:`close`."""

    name = "dask"

    def __init__(self, client: Any, owned: list[Any] | None = None) -> None:
        self.client = client
        self.owned = owned or []
        self._shared_id: int | None = None
        self._shared: Any = None

    @property
    def workers(self) -> int:
        return max(1, len(self.client.scheduler_info(n_workers=-1).get("workers", {})))

    def run(
        self, fn: Callable[..., Any], shared: Any, tasks: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, Any]]:
        from dask.distributed import as_completed as dask_completed

        if self._shared_id != id(shared):
            self._shared = self.client.scatter(shared, broadcast=True, hash=False)
            self._shared_id = id(shared)
        # One message for the batch (client.map); the tasks go in chunks, two per worker,
        # so Dask's per-task cost (scheduler round trips, tens of ms on a loaded machine,
        # docs/performance.md) is paid per chunk, not per candidate.
        n = max(1, -(-len(tasks) // (2 * self.workers)))
        chunks = [list(enumerate(tasks))[k : k + n] for k in range(0, len(tasks), n)]
        futs = self.client.map(_apply_chunk, chunks, fn=fn, shared=self._shared, pure=False)
        for _, res in dask_completed(futs, with_results=True):
            yield from res

    def close(self) -> None:
        for x in self.owned:
            x.close()


Runner = InProcess | FuturesRunner | DaskRunner

#: Environment of the LocalCluster's worker processes: the native extension's thread pool
#: (Rayon: batched FK, IK, dynamics) at one thread, so N workers use N cores instead of
#: each one starting a pool over every core.
SINGLE_THREADED = {"RAYON_NUM_THREADS": "1"}


def _dask() -> Any:
    try:
        import dask.distributed as dd
    except ImportError:
        raise InputError(
            "the design search on several workers needs Dask: pip install 'robocell[design]' "
            "(or run it in-process with --workers 0)"
        ) from None
    return dd


def make_runner(
    workers: int | None = None,
    scheduler: str | None = None,
    client: Any = None,
    executor: Executor | None = None,
) -> Runner:
    """The runner for the arguments, first that applies: ``client`` (a Dask client) —
    ``executor`` — ``scheduler`` (``tcp://HOST:PORT``: connect a client) — ``workers`` ≥ 1
    (a LocalCluster of that many single-threaded worker processes on the loopback
    interface, no dashboard, :data:`SINGLE_THREADED`) — else in-process."""
    if client is not None:
        return DaskRunner(client)
    if executor is not None:
        return FuturesRunner(executor)
    if scheduler is not None:
        dd = _dask()
        c = dd.Client(scheduler)
        return DaskRunner(c, [c])
    if workers is not None and workers >= 1:
        cluster = local_cluster(workers)
        c = _dask().Client(cluster)
        return DaskRunner(c, [c, cluster])
    return InProcess()


def local_cluster(workers: int) -> Any:
    """A LocalCluster for the search: ``workers`` single-threaded worker processes on the
    loopback interface, no dashboard, the native thread pool at one thread
    (:data:`SINGLE_THREADED`), no worker profiler, and glibc's own memory-trimming policy: Dask's nannies
    set ``MALLOC_TRIM_THRESHOLD_=65536`` in their workers by default, which makes the
    planner's many small NumPy arrays go back and forth to the system — it doubled the
    CPU time of a candidate (0.34 s against 0.18 s per first-pass plan of the demo,
    docs/performance.md)."""
    import dask

    dd = _dask()
    quiet = {
        "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
        # the workers' statistical profiler samples the running task's stack every 10 ms
        # (13 % of a candidate's CPU time in our measurement); the search never reads it
        "distributed.worker.profile.enabled": False,
    }
    with dask.config.set(quiet):
        return dd.LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            env=dict(SINGLE_THREADED),
        )
