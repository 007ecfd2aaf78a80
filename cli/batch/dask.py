"""``mmode batch`` and ``mmode check`` on a Dask cluster: ``--scheduler ADDRESS`` (a
running cluster) or ``--cluster local`` (one started here, ``--jobs`` worker processes).

Each spec is one Dask task that runs :func:`mmode.batch.run.analyse_one` on a worker: the
same ``mmode analyze`` child process, the same cache keys, the same results as the
local route.  A worker that dies or a task that raises is retried (``retries``); a
task that still fails becomes that spec's failure, so every spec of the batch is in
the results.  The workers must see the specs, the cache and ``--out`` at the paths
given here (a shared file system; with ``--cluster local`` they do).
"""

from __future__ import annotations

import dataclasses
import logging
import os
import signal
import subprocess
import threading
import time
import uuid
from pathlib import Path

from mmode.version import __version__
from mmode.batch.run import (BatchOptions, SpecResult, analyse_one, default_cache_dir, share_of,
                    singular_identity)
from mmode.errors import (EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_SINGULAR, BadOption,
                     SingularNotFound)

CONNECT_TIMEOUT = 10.0  # seconds to reach --scheduler
STOP_TIMEOUT = 10.0  # seconds the workers get to stop this batch's analyses


@dataclasses.dataclass(frozen=True)
class _Batch:
    """What every task of one batch is given.  On a remote cluster (``remote``) each
    worker takes its own share of its cores and its own Singular's identity."""

    token: str  # this batch's, so that it stops its own analyses and no other's
    options: BatchOptions
    remote: bool
    share: tuple[int, str | None] | None = None  # (cores, memory limit); here only
    identity: str | None = None  # Singular's, for the cache keys; here only
    worker_cache: bool = False  # each worker's default cache folder, not options'


def _distributed():
    try:
        import distributed
    except ImportError:
        raise BadOption("--scheduler and --cluster need Dask: "
                        "pip install 'mmode[dask]'") from None
    return distributed


def run_batch_dask(specs: list[Path], options: BatchOptions,
                   on_result=lambda result, done, total: None, *,
                   scheduler: str | None = None, retries: int = 2,
                   worker_cache: bool = False) -> list[SpecResult]:
    """Analyse every spec on the Dask cluster at ``scheduler``, or on a local one of
    ``options.jobs`` single-threaded worker processes when it is None.  ``on_result``
    is called (in this thread) as each spec ends; results come back in the order of
    ``specs``.  ``worker_cache``: each worker uses its own default cache folder
    instead of ``options.cache_dir``.  The cluster started here is closed, and this
    batch's analyses on the workers are stopped, however this ends."""
    distributed = _distributed()
    import dask
    token = uuid.uuid4().hex
    if scheduler is None:  # this machine: shared out exactly as the local route does
        jobs = max(1, min(options.jobs, len(specs) or 1))
        batch = _Batch(token, options, remote=False,
                       share=share_of(jobs, options.memory_limit),
                       identity=singular_identity(options.singular_path)
                       if options.cache_dir else "")
        sent = specs
    else:  # a worker's working folder is not ours
        batch = _Batch(token, _absolute(options), remote=True, worker_cache=worker_cache)
        sent = [spec.absolute() for spec in specs]
    cluster = client = None
    futures: list = []
    logger = logging.getLogger("distributed")
    level = logger.level
    logger.setLevel(logging.CRITICAL)  # every failure is reported as a spec's, below
    try:
        # The scheduler counts a worker's death against a task; LocalCluster's
        # scheduler lives here and reads this when it starts.
        with dask.config.set({"distributed.scheduler.allowed-failures": retries}):
            if scheduler is None:
                cluster, client = _local_cluster(distributed, jobs)
            else:
                client = _connect(distributed, scheduler)
        started = time.monotonic()
        futures = [client.submit(_analyse_task, spec, index, batch, pure=False,
                                 retries=retries)
                   for index, spec in enumerate(sent)]
        index_of = {future.key: index for index, future in enumerate(futures)}
        results: list[SpecResult | None] = [None] * len(specs)
        for done, future in enumerate(distributed.as_completed(futures), 1):
            index = index_of[future.key]
            result = _outcome(distributed, future, specs[index],
                              time.monotonic() - started, retries)
            result.spec = specs[index]  # as the user named it
            results[index] = result
            on_result(result, done, len(specs))
        return results
    finally:  # Ctrl-C, SIGTERM, an error: nothing of this batch runs on
        if client is not None and any(not f.done() for f in futures):
            _stop_on_workers(client, token)
        for closing in (client, cluster):
            try:
                if closing is not None:
                    closing.close()
            except Exception:  # noqa: BLE001 - gone already; what ended the batch matters
                pass
        logger.setLevel(level)


def _local_cluster(distributed, jobs: int):
    try:
        cluster = distributed.LocalCluster(
            n_workers=jobs, threads_per_worker=1, processes=True, host="127.0.0.1",
            dashboard_address=None, memory_limit=0,  # mmode limits its processes itself
            # The scheduler's HTTP server starts even without a dashboard, on port 8787
            # unless told: a second batch on the machine got Dask's "Port 8787 is
            # already in use" warning on its stderr. Any free port, never shown.
            scheduler_kwargs={"dashboard": False, "dashboard_address": "127.0.0.1:0"},
            silence_logs=logging.CRITICAL, preload=[__name__])
    except Exception as e:  # noqa: BLE001 - Dask's, said in one line
        raise BadOption(f"--cluster local: Dask could not start a cluster here "
                        f"({type(e).__name__}: {e})") from None
    try:
        return cluster, distributed.Client(cluster)
    except BaseException:
        cluster.close()
        raise


def _absolute(options: BatchOptions) -> BatchOptions:
    def absolute(path):
        return None if path is None else Path(path).absolute()
    return dataclasses.replace(options, cache_dir=absolute(options.cache_dir),
                               out_dir=absolute(options.out_dir))


def dask_setup(worker) -> None:
    """The preload of the workers of ``--cluster local``: Ctrl-C on a terminal reaches
    every process of mmode's process group, and mmode alone should act on it (it
    stops the workers)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _connect(distributed, address: str):
    try:
        client = distributed.Client(address, timeout=CONNECT_TIMEOUT)
    except (OSError, ValueError, TypeError) as e:
        detail = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise BadOption(f"--scheduler {address}: cannot reach a Dask scheduler there "
                        f"({detail})") from None
    try:
        facts = client.run(_worker_facts, on_error="return")
        for worker, fact in sorted(facts.items()):
            if isinstance(fact, BaseException):
                raise BadOption(f"--scheduler {address}: the Dask worker {worker} cannot run "
                                f"mmode ({type(fact).__name__}: {fact})")
            if fact != __version__:
                raise BadOption(f"--scheduler {address}: the Dask worker {worker} has mmode "
                                f"{fact}, this is mmode {__version__}: give the workers the "
                                "same version")
    except BaseException:
        client.close()
        raise
    return client


def _worker_facts() -> str:
    return __version__


def _outcome(distributed, future, spec: Path, seconds: float, retries: int) -> SpecResult:
    """The spec's result, or its failure when the task did not give one."""
    if future.status == "finished":
        try:
            result = future.result()
        except Exception as e:  # noqa: BLE001 - the result could not be fetched
            return SpecResult(spec, "failed", EXIT_SINGULAR, seconds,
                              message=f"its result was lost on the way back from the Dask "
                                      f"worker ({type(e).__name__}: {e})")
        if result.status == "write-failed":  # the worker wrote it, on its own file system
            result.message += " on the Dask worker"
        return result
    if future.status == "error":
        error = future.exception()
        if isinstance(error, distributed.KilledWorker):  # the scheduler counted
            deaths = getattr(error, "allowed_failures", retries) + 1
            return SpecResult(spec, "failed", EXIT_SINGULAR, seconds,
                              message=f"the Dask worker running it died, {deaths} "
                                      f"time{'s' if deaths > 1 else ''} (see --retries)")
        tries = retries + 1  # submit(retries=) counted
        if isinstance(error, OSError):  # --out or the cache cannot be written there
            return SpecResult(spec, "bad-input", EXIT_BAD_INPUT, seconds,
                              message=f"cannot write {error.filename} on the Dask worker: "
                                      f"{error.strerror}")
        return SpecResult(spec, "internal-error", EXIT_INTERNAL, seconds,
                          message=f"its Dask task failed, {tries} time{'s' if tries > 1 else ''}"
                                  f": {type(error).__name__}: {error}")
    return SpecResult(spec, "failed", EXIT_SINGULAR, seconds,
                      message="the Dask scheduler dropped its task (the connection to it "
                              "was lost?)")


# On a worker: the analyses this worker process runs, by (batch token, spec index), so
# that a batch that stops can stop its own and no other batch's.
_RUNNING: dict[tuple[str, int], subprocess.Popen] = {}
_STOPPED: set[str] = set()
_LOCK = threading.Lock()


def _analyse_task(spec: Path, index: int, batch: _Batch) -> SpecResult:
    """One spec, on a Dask worker."""
    options, share, identity = batch.options, batch.share, batch.identity
    if batch.remote:
        from distributed import get_worker
        worker = get_worker()
        if not os.access(spec, os.R_OK):
            return SpecResult(spec, "bad-input", EXIT_BAD_INPUT, 0.0,
                              message=f"{spec}: the Dask worker {worker.address} cannot read "
                                      "it: the workers must see the specs at the paths mmode "
                                      "is given (a shared folder)")
        share = share_of(max(1, worker.state.nthreads), options.memory_limit)
        if batch.worker_cache and options.cache_dir is not None:
            options = dataclasses.replace(options, cache_dir=default_cache_dir())
        try:
            identity = singular_identity(options.singular_path) if options.cache_dir else ""
        except SingularNotFound as e:
            return SpecResult(spec, "failed", EXIT_SINGULAR, 0.0,
                              message=f"on the Dask worker {worker.address}: {e.message()}")

    def started(proc: subprocess.Popen) -> None:
        with _LOCK:
            _RUNNING[(batch.token, index)] = proc
            stopped = batch.token in _STOPPED
        if stopped:  # the batch stopped while this one was starting
            _kill(proc)

    cores, memory = share
    try:
        return analyse_one(spec, options, cores=cores, memory=memory, identity=identity,
                           on_start=started)
    finally:
        with _LOCK:
            _RUNNING.pop((batch.token, index), None)


def _stop_batch(token: str) -> int:
    """On a worker: kill the ``mmode analyze`` processes of batch ``token`` (their
    Singular processes die with them); returns how many."""
    with _LOCK:
        _STOPPED.add(token)
        procs = [proc for (t, _), proc in _RUNNING.items() if t == token]
    for proc in procs:
        _kill(proc)
    return len(procs)


def _kill(proc: subprocess.Popen) -> None:
    if proc.returncode is None:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass


def _stop_on_workers(client, token: str) -> None:
    # Cancelling a Dask task does not stop a running one: each worker kills this
    # batch's analyses itself.  Bounded, for a scheduler that is gone.
    def stop():
        try:
            client.run(_stop_batch, token, on_error="return")
        except Exception:  # noqa: BLE001 - nothing left to stop there
            pass
    thread = threading.Thread(target=stop, name="mmode-dask-stop", daemon=True)
    thread.start()
    thread.join(STOP_TIMEOUT)
