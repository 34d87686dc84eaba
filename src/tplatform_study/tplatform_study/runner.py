"""Run a study's units: in this process, on every core of this machine, or on a Dask cluster.

Why Dask (``distributed``) for clusters: it is pure Python, installs with pip or apt
(``python3-distributed`` on Ubuntu), starts a two-worker cluster on this machine in a test
(``LocalCluster``), and maps a plain function over picklable tasks, which is all a study
needs; Ray would bring a large binary runtime and its own object store for the same job.
On one machine the standard library's process pool does it without Dask.

Each unit runs :func:`~.unit_run.run_unit` on a :class:`~.unit_run.UnitTask`; results come
back to this process, which stores them (:mod:`.store`) as they arrive, so that the
results do not depend on where or in which order the units ran.
"""
from __future__ import annotations

import concurrent.futures as cf
import ctypes
import multiprocessing
import os
import signal
from collections.abc import Callable, Generator
from dataclasses import dataclass

from tqdm import tqdm

from tplatform_study.spec import StudySpec
from tplatform_study.store import ResultStore
from tplatform_study.unit_run import UnitTask, run_unit

#: Math libraries use one thread per worker: a study is parallel over units, and a unit's
#: numbers must not depend on how many threads the machine gives its linear algebra.
SINGLE_THREAD_ENV = {'OMP_NUM_THREADS': '1', 'OPENBLAS_NUM_THREADS': '1',
                     'MKL_NUM_THREADS': '1', 'NUMBA_NUM_THREADS': '1'}


@dataclass
class StudyProgress:
    """What a run did: units run now, units loaded from an earlier run, units failed."""

    ran: int = 0
    resumed: int = 0
    failed: list[int] | None = None


def default_workers() -> int:
    """Every core this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _serial(tasks: list[UnitTask]) -> Generator[dict, None, None]:
    for task in tasks:
        yield run_unit(task)


#: prctl option: the signal a process gets when its parent ends (linux/prctl.h).
PR_SET_PDEATHSIG = 1


def _end_with_parent(parent: int) -> None:
    """Start of a pool worker: it gets SIGTERM when the study's process ends, however that
    ends (SIGKILL included), and stops at once when that process is already gone. Linux
    only (prctl); elsewhere the parent's own stop of its workers is what remains."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:
        os._exit(1)


def _stop_workers(pool: cf.ProcessPoolExecutor) -> None:
    """End a pool's workers now: queued units are cancelled, running ones terminated."""
    pool.shutdown(wait=False, cancel_futures=True)
    processes = list((getattr(pool, '_processes', None) or {}).values())
    for process in processes:
        process.terminate()
    for process in processes:
        process.join(timeout=10.0)


def _local_pool(tasks: list[UnitTask], workers: int) -> Generator[dict, None, None]:
    # spawn, not fork: a fresh interpreter per worker (no inherited threads or locks), the
    # same start as a Dask worker's
    os.environ.update({k: os.environ.get(k, v) for k, v in SINGLE_THREAD_ENV.items()})
    ctx = multiprocessing.get_context('spawn')
    pool = cf.ProcessPoolExecutor(max_workers=workers, mp_context=ctx,
                                  initializer=_end_with_parent, initargs=(os.getpid(),))
    try:
        futures = [pool.submit(run_unit, task) for task in tasks]
        for future in cf.as_completed(futures):
            yield future.result()
    except BaseException:
        # a stopped study (Ctrl-C, SIGTERM, an error, the consumer's close) leaves no worker
        # behind: the units they were running are not stored and run again on resume
        _stop_workers(pool)
        raise
    pool.shutdown(wait=True)


def _dask(tasks: list[UnitTask], address: str) -> Generator[dict, None, None]:
    try:
        from distributed import Client, as_completed  # noqa: PLC0415 - optional: clusters only
    except ImportError:
        raise RuntimeError('--scheduler needs the Dask distributed package on this machine '
                           'and on the workers (pip install distributed, or apt install '
                           'python3-distributed)') from None
    with Client(address, timeout='30s') as client:
        futures = client.map(run_unit, tasks, pure=False,
                             key=[f'tplatform-unit-{t.index}-{t.digest[:12]}' for t in tasks])
        for future in as_completed(futures):
            yield future.result()


def run_study(spec: StudySpec, out: str, *, workers: int | None = None,
              scheduler: str | None = None, progress: bool = True,
              log: Callable[[str], None] = print) -> StudyProgress:
    """Run every unit of ``spec`` not yet stored in ``out``; ``workers``: processes on this
    machine (1: this process; default every core), ``scheduler``: a Dask scheduler address
    (then the cluster's workers run the units)."""
    store = ResultStore(out, spec)
    store.open()
    plant_text = spec.plant_path.read_text()
    tasks, done = [], 0
    for index in range(int(spec['units'])):
        if store.load(index) is not None:
            done += 1
            continue
        tasks.append(UnitTask(study=dict(spec.values), plant_text=plant_text, index=index,
                              folder=str(store.unit_folder(index).resolve()),
                              digest=store.digest))
    status = StudyProgress(resumed=done, failed=[])
    if done:
        log(f'{done} of {spec["units"]} units already done in {out}: resuming')
    if not tasks:
        return status
    n = workers if workers is not None else default_workers()
    if scheduler:
        results = _dask(tasks, scheduler)
        where = f'the Dask cluster at {scheduler}'
    elif n <= 1 or len(tasks) == 1:
        results = _serial(tasks)
        where = 'this process'
    else:
        results = _local_pool(tasks, min(n, len(tasks)))
        where = f'{min(n, len(tasks))} processes'
    log(f'running {len(tasks)} units on {where}')
    bar = tqdm(total=len(tasks), desc='units', unit='unit', disable=not progress,
               dynamic_ncols=True)
    try:
        for result in results:
            store.save(result)
            status.ran += 1
            if 'error' in result:
                status.failed.append(int(result['unit']))
                log(f"unit {result['unit']} failed (see {store.unit_folder(result['unit'])}"
                    "/unit.log): " + result['error'].strip().splitlines()[-1])
            bar.update(1)
    finally:
        results.close()        # stopped early: the pool's workers end now, not at exit
        bar.close()
    return status
