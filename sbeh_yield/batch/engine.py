"""Engines: run units of work (:mod:`sbeh_yield.batch.units`) on this machine or a Dask cluster.

An engine runs ``work(unit, progress)`` for each unit and yields ``(unit, result)`` as they
finish; the caller writes each into the store (:mod:`sbeh_yield.batch.store`) at once, so an
interrupted study loses only the units that were running. ``work`` is a module-level function
(so that it pickles to the workers by reference), :func:`sbeh_yield.batch.run.run_unit` for a
scenario run. Within :meth:`session` every batch of work runs on the same workers (the units,
then the assessment's tasks per bump), started once.

- :class:`LocalEngine`: a ``ProcessPoolExecutor`` (spawn) over the machine's cores, numba
  threads per worker set so that workers x threads <= cores; one unit runs in process.
- :class:`DaskEngine`: Dask distributed, ``Client(address)`` for a cluster or a
  ``LocalCluster`` when no address is given. Each task holds a per-process lock around its
  SUMO run (libsumo allows one simulation per process at a time; sequential runs in one
  process are fine) and sets numba's threads to the host's cores over its workers there.

Workers must see the scenario folder at the same absolute path (a shared file system) and
have the same package installed; results travel back to the caller, who writes the store.

While a unit runs, its SUMO run reports its simulated time: ``progress(unit, sim_time_s,
crossings)`` is called in the caller's process wherever the unit runs (in process directly; from
a pool worker through a ``multiprocessing`` queue the pool is started with; from a Dask worker
as cluster events, ``Worker.log_event`` / ``Client.subscribe_topic``), so one bar
(:class:`sbeh_yield.output.progress.BatchProgress`) shows them all.
"""

from __future__ import annotations

import contextlib
import functools
import os
import socket
import sys
import threading
import time
from typing import TYPE_CHECKING, Callable, Iterator

from sbeh_yield import lifeline
from sbeh_yield.errors import InputError
from sbeh_yield.hashing import code_digest
from sbeh_yield.inputs.validate import check_workers

if TYPE_CHECKING:  # pragma: no cover
    from sbeh_yield.batch.units import Unit  # annotations only: the CLI's parser takes ENGINES from here

ENGINES = ("local", "dask")

#: One SUMO simulation at a time per process (libsumo's limit), whatever the worker's threads.
_SUMO_LOCK = threading.Lock()


# --- running one unit in a worker ----------------------------------------------------------------

def cores() -> int:
    """CPU cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def numba_threads(workers: int, ncores: int | None = None) -> int:
    """Numba threads per worker so that workers x threads <= cores (at least 1)."""
    return max(1, (ncores or cores()) // max(1, workers))


def _set_numba_threads(n: int) -> None:
    """Limit numba's parallel threads for the calling thread (its setting is thread-local)."""
    import numba

    numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))


def execute(work: Callable, unit: Unit, threads: int | None = None, progress: Callable | None = None):
    """Run ``work(unit, progress)`` here under the per-process SUMO lock; returns ``(frames, stats)``."""
    with _SUMO_LOCK:
        if threads is not None:
            _set_numba_threads(threads)
        t0, started, cpu0 = time.perf_counter(), time.time(), time.process_time()
        frames, stats = work(unit, progress=progress)
        ran_on = stats.get("prepared_digest")
        if getattr(unit, "prepared", "") and ran_on and ran_on != unit.prepared:
            raise InputError(f"unit {unit.label()} ran on prepared files {ran_on[:12]} but its key names "
                             f"{unit.prepared[:12]} (this host's SUMO preparation differs; run "
                             "'sbeh-yield cache --clear' here)", field=f"host {socket.gethostname()}")
        stats.update(wall_s=time.perf_counter() - t0, cpu_s=time.process_time() - cpu0,
                     started_unix_s=started, ended_unix_s=time.time(),
                     host=socket.gethostname(), pid=os.getpid(),
                     numba_threads=_numba_threads_now(), code=code_digest())
        return frames, stats


def _numba_threads_now() -> int:
    """numba's thread count here; 0 if numba was never loaded (no kernel ran: an empty period)."""
    numba = sys.modules.get("numba")
    return int(numba.get_num_threads()) if numba is not None else 0


#: In a pool worker: the queue its units' progress goes to (set by :func:`_init_pool_worker`).
_PROGRESS_QUEUE = None
#: The Dask event topic of units' progress (:meth:`distributed.Client.subscribe_topic`).
PROGRESS_TOPIC = "sbeh-yield-progress"


def _init_pool_worker(threads: int, queue=None, parent_pid: int | None = None) -> None:
    """Pool initializer: the worker ends when ``parent_pid`` (the run) dies
    (:func:`sbeh_yield.lifeline.die_with_parent`: no orphans after a ``kill -9``); numba threads
    before numba starts its pool (and after, if it already has); the worker exits without the
    interpreter's last garbage collections, as the program does
    (:func:`sbeh_yield.cli.main.command_line`: its tables are written and sent by then, and
    ``atexit`` work still runs), so that a pool's shutdown does not wait for them. ``queue``: where
    the worker's units report their simulated time (:func:`_queue_reporter`)."""
    import atexit
    import gc

    import warnings

    global _PROGRESS_QUEUE
    if parent_pid is not None:
        lifeline.die_with_parent(parent_pid)
    os.environ["NUMBA_NUM_THREADS"] = str(threads)
    _set_numba_threads(threads)
    _PROGRESS_QUEUE = queue
    warnings.formatwarning = _worker_warning  # one line each, as the command's own
    atexit.register(gc.freeze)


def _worker_warning(message, category, filename, lineno, line=None) -> str:
    """A warning in a pool worker as one line (Python's format adds the file and the source line)."""
    return f"sbeh-yield (worker {os.getpid()}): {category.__name__}: {' '.join(str(message).split())}\n"


def _die_with_parent() -> None:
    """A local Dask worker: end when its parent (this run, whose nanny started it) dies."""
    lifeline.die_with_parent(os.getppid())


def _kept(unit: Unit, result: tuple, keep: Callable | None) -> tuple:
    """``result`` as it goes back to the caller: ``keep(unit, frames, stats)`` done here, then
    only the stats travel (``(None, stats)``)."""
    if keep is None:
        return result
    keep(unit, *result)
    return None, result[1]


def _queue_reporter(unit) -> Callable | None:
    """``progress(sim_time_s, crossings)`` of a pool worker's unit: onto the pool's queue."""
    queue, key = _PROGRESS_QUEUE, getattr(unit, "key", None)
    if queue is None or key is None:
        return None

    def report(sim_time_s: float, crossings: int) -> None:
        with contextlib.suppress(Exception):  # progress only: never the unit's failure
            queue.put_nowait((key, float(sim_time_s), int(crossings)))

    return report


def _pool_task(work: Callable, unit: Unit, keep: Callable | None = None):
    with _portable_errors():
        return _kept(unit, execute(work, unit, progress=_queue_reporter(unit)), keep)


def _dask_task(unit: Unit, work: Callable, workers_per_host: dict[str, int], keep: Callable | None = None,
               report: bool = False):
    """A Dask task: threads = this host's cores over the workers the scheduler knows on it; with
    ``report``, the unit's simulated time goes to the client as events (:data:`PROGRESS_TOPIC`)."""
    from distributed import get_worker

    worker = get_worker()
    key = getattr(unit, "key", None)
    def to_client(sim_time_s: float, crossings: int) -> None:
        with contextlib.suppress(Exception):
            worker.log_event(PROGRESS_TOPIC, [key, float(sim_time_s), int(crossings)])
    progress = to_client if report and key is not None else None
    with _portable_errors():
        return _kept(unit, execute(work, unit, threads=numba_threads(workers_per_host.get(worker.address, cores())),
                                   progress=progress), keep)


@contextlib.contextmanager
def _portable_errors():
    """Re-raise an exception that cannot be pickled (libsumo's hold SWIG pointers) as a
    RuntimeError with its type and text, so its cause reaches the caller of a worker."""
    import pickle

    try:
        yield
    except Exception as err:
        try:
            pickle.loads(pickle.dumps(err))
        except Exception:
            raise RuntimeError(f"{type(err).__module__}.{type(err).__name__}: {err}") from None
        raise


# --- engines -------------------------------------------------------------------------------------

class LocalEngine:
    """A process pool (spawn) on this machine; ``workers`` default: one per core.

    ``in_process`` None runs a single worker's units in this process (no start-up cost);
    False always uses the pool (a benchmark comparing pool sizes wants the same costs).
    """

    name = "local"
    #: The workers see the caller's files (the store): results may be kept where they are made.
    shares_files = True

    def __init__(self, workers: int | None = None, in_process: bool | None = None):
        self.workers, self.in_process = check_workers(workers), in_process

    def size(self, n_units: int) -> int:
        return max(1, min(self.workers or cores(), n_units))

    def runs_here(self, n_units: int) -> bool:
        """Whether ``n_units`` units run in this process (one worker), not in a pool."""
        return self.size(n_units) == 1 and self.in_process is not False

    def run(self, units: list[Unit], work: Callable, progress: Callable | None = None
            ) -> Iterator[tuple[Unit, tuple]]:
        """Yield ``(unit, work(unit))`` as units finish (one worker: in this process, in order);
        ``progress(unit, sim_time_s, crossings)`` while they run, from the workers too."""
        with self.session(len(units)) as run:
            yield from run(units, work, progress)

    @contextlib.contextmanager
    def session(self, n_units: int):
        """Yield ``run(items, work, progress=None, keep=None)``, which submits ``items`` at once
        and returns an iterator of ``(item, work(item))`` as they finish; every call runs on the
        same pool of :meth:`size` workers, or in this process, in order, when :meth:`runs_here`.
        With ``keep``, ``keep(item, frames, stats)`` runs where the item ran and only ``(None,
        stats)`` comes back."""
        if self.runs_here(n_units):
            yield _run_here
            return
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor  # only for a pool

        n = self.size(n_units)
        ctx = multiprocessing.get_context("spawn")
        relay = _Relay(ctx.Queue())
        pool = ProcessPoolExecutor(max_workers=n, mp_context=ctx, initializer=_init_pool_worker,
                                   initargs=(numba_threads(n), relay.queue, os.getpid()))
        try:
            yield functools.partial(_run_on_pool, pool, relay)
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
            relay.close()


class DaskEngine:
    """Dask distributed: ``scheduler`` is an address (``tcp://host:8786``), a ``Client``, or None
    for a ``LocalCluster`` of ``workers`` single-threaded worker processes on this machine."""

    name = "dask"
    #: A cluster's workers may not see the caller's files: results come back to the caller.
    shares_files = False

    def __init__(self, scheduler=None, workers: int | None = None):
        self.scheduler, self.workers = scheduler, check_workers(workers)

    def runs_here(self, n_units: int) -> bool:
        """Never: the cluster's workers run every unit."""
        return False

    @contextlib.contextmanager
    def client(self):
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise InputError("the Dask engine needs Dask distributed: pip install 'sbeh-yield[dask]'",
                             field="engine") from None

        if self.scheduler is not None and not isinstance(self.scheduler, str):
            yield self.scheduler
            return
        with contextlib.ExitStack() as stack:
            if self.scheduler:
                try:
                    client = stack.enter_context(Client(self.scheduler, timeout="30s"))
                except (OSError, TimeoutError) as err:
                    raise InputError(f"cannot reach the Dask scheduler ({err})", field="scheduler") from None
            else:
                cluster = stack.enter_context(LocalCluster(
                    n_workers=self.workers or cores(), threads_per_worker=1, processes=True,
                    host="127.0.0.1", dashboard_address=None))
                client = stack.enter_context(Client(cluster))
                client.run(_die_with_parent)  # the local workers end with this process
            yield client

    def run(self, units: list[Unit], work: Callable, progress: Callable | None = None
            ) -> Iterator[tuple[Unit, tuple]]:
        """Yield ``(unit, work(unit))`` as the cluster finishes them."""
        if not units:
            return
        with self.session(len(units)) as run:
            yield from run(units, work, progress)

    @contextlib.contextmanager
    def session(self, n_units: int):
        """Yield ``run(items, work, progress=None)`` as :meth:`LocalEngine.session`, on one client."""
        with self.client() as client:
            client.wait_for_workers(1, timeout=120)
            try:
                info = client.scheduler_info(n_workers=-1)["workers"]
            except TypeError:  # distributed before 2025: every worker without asking
                info = client.scheduler_info()["workers"]
            per_host: dict[str, int] = {}
            for w in info.values():
                per_host[w["host"]] = per_host.get(w["host"], 0) + 1
            workers_per_host = {addr: per_host[w["host"]] for addr, w in info.items()}
            try:
                yield functools.partial(_run_on_cluster, client, workers_per_host)
            finally:
                if getattr(client, "_sbeh_yield_progress_routes", None) is not None:
                    with contextlib.suppress(Exception):
                        client.unsubscribe_topic(PROGRESS_TOPIC)
                    del client._sbeh_yield_progress_routes


def _run_here(items: list, work: Callable, progress: Callable | None = None,
              keep: Callable | None = None) -> Iterator[tuple]:
    """Each item in this process, in order (``progress(item, sim_time_s, crossings)`` while it runs)."""
    for u in items:
        report = None if progress is None else (lambda t, c, u=u: progress(u, t, c))
        yield u, _kept(u, execute(work, u, progress=report), keep)


class _Relay:
    """The pool's progress queue, read by a thread here: each ``(key, sim_time_s, crossings)`` goes
    to the ``progress(item, sim_time_s, crossings)`` of the batch that submitted the item."""

    def __init__(self, queue):
        self.queue, self.routes = queue, {}
        self.thread = threading.Thread(target=self._drain, name="sbeh-yield-progress", daemon=True)
        self.thread.start()

    def route(self, items: list, progress: Callable | None) -> None:
        if progress is not None:
            self.routes.update({u.key: (u, progress) for u in items if getattr(u, "key", None)})

    def _drain(self) -> None:
        while True:
            try:
                msg = self.queue.get()
            except (EOFError, OSError):  # pragma: no cover - the queue closed under us
                return
            if msg is None:
                return
            key, sim_time_s, crossings = msg
            item, progress = self.routes.get(key, (None, None))
            if progress is not None:
                with contextlib.suppress(Exception):  # progress only
                    progress(item, sim_time_s, crossings)

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.queue.put(None)
            self.thread.join(timeout=5)
            self.queue.close()
            self.queue.join_thread()


def _run_on_pool(pool, relay: _Relay, items: list, work: Callable, progress: Callable | None = None,
                 keep: Callable | None = None) -> Iterator[tuple]:
    """Submit every item to ``pool`` now; an iterator of ``(item, result)`` as they finish
    (``progress(item, sim_time_s, crossings)`` while they run)."""
    relay.route(items, progress)
    futures = {pool.submit(_pool_task, work, u, keep): u for u in items}
    return _pool_results(futures)


def _pool_results(futures: dict) -> Iterator[tuple]:
    from concurrent.futures import as_completed

    try:
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    finally:
        for fut in futures:
            fut.cancel()


def _run_on_cluster(client, workers_per_host: dict, items: list, work: Callable,
                    progress: Callable | None = None, keep: Callable | None = None) -> Iterator[tuple]:
    """Submit every item to the cluster now; an iterator of ``(item, result)`` as they finish
    (``progress(item, sim_time_s, crossings)`` from the workers' events while they run)."""
    report = progress is not None
    if report:
        _subscribe(client, items, progress)
    futures = client.map(_dask_task, items, work=work, workers_per_host=workers_per_host, keep=keep,
                         report=report, pure=False) if items else []
    return _cluster_results(client, futures, {f.key: u for f, u in zip(futures, items)})


def _subscribe(client, items: list, progress: Callable) -> None:
    """Route the cluster's progress events of ``items`` to ``progress`` (on the client's thread);
    one handler per client, its routes added batch by batch."""
    routes = getattr(client, "_sbeh_yield_progress_routes", None)
    if routes is None:
        routes = {}

        def handler(event) -> None:
            with contextlib.suppress(Exception):  # progress only
                key, sim_time_s, crossings = event[1]
                item, callback = routes.get(key, (None, None))
                if callback is not None:
                    callback(item, sim_time_s, crossings)

        client.subscribe_topic(PROGRESS_TOPIC, handler)
        client._sbeh_yield_progress_routes = routes
    routes.update({u.key: (u, progress) for u in items if getattr(u, "key", None)})


def _cluster_results(client, futures: list, by_key: dict) -> Iterator[tuple]:
    from distributed import as_completed as dask_completed

    if not futures:
        return
    try:
        for fut in dask_completed(futures):
            result = fut.result()
            yield by_key[fut.key], result
            fut.release()
    finally:
        client.cancel([f for f in futures if not f.done()])


def make_engine(engine: str | object = "local", *, workers: int | None = None, scheduler=None):
    """An engine by name (``local``, ``dask``) or an engine object as it is."""
    if not isinstance(engine, str):
        return engine
    if engine == "local":
        if scheduler is not None:
            raise InputError("a scheduler address needs the dask engine", field="scheduler")
        return LocalEngine(workers)
    if engine == "dask":
        return DaskEngine(scheduler, workers)
    raise InputError(f"unknown engine {engine!r} (known: {', '.join(ENGINES)})", field="engine")


__all__ = ["LocalEngine", "DaskEngine", "make_engine", "execute", "numba_threads", "cores", "ENGINES"]
