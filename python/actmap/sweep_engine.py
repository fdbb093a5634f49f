"""Where a sweep's runs execute: a local process pool (the default, one worker per core), or a
Ray cluster (``ray.init(address=...)``, one task per run). Both hand each finished run's row to
``on_row`` in the calling thread, in the order the runs finish, and report progress with an
estimate of the time left.

The pool's workers are spawned, not forked: the caller may hold threads (a Ray driver, the
background stages of an earlier run) that a fork would copy mid-step. A worker that dies (a
crash, a kill) stops the sweep with :class:`~actmap.PlanningError`; the rows already handed on
are kept, so that rerunning the sweep resumes it. Ctrl-C cancels the runs not started and
re-raises once the pool is shut down.

Each run's own parallel loops (a thread per robot) are held to its worker's share of the cores
(``ACTMAP_THREADS``, see :func:`share_of_cores`): otherwise one worker's run already takes
every core, and a second worker only makes the two runs take turns.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, TextIO

from ._errors import InputError, PlanningError
from .sweep_run import execute_run
from .sweep_runs import Run

__all__ = ["run_pool", "run_ray", "SweepProgress", "Row", "LOCAL_RAY", "share_of_cores"]

Row = dict[str, Any]
#: ``--ray`` without an address: start a local Ray instance on this machine.
LOCAL_RAY = "local"


class SweepProgress:
    """A progress line on ``stream``: runs done of the total, failures, elapsed time and an
    estimate of the time left (from the mean pace so far). Redrawn in place on a terminal, a
    line at most every ``every`` seconds otherwise."""

    def __init__(self, total: int, stream: TextIO | None = None, every: float = 5.0) -> None:
        self.total = total
        self.done = 0
        self.failed = 0
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.every = every if not self.tty else 0.2
        self.start = time.perf_counter()
        self.last = -1e9

    def __call__(self, row: Row) -> None:
        self.done += 1
        self.failed += row.get("error") is not None
        now = time.perf_counter()
        if now - self.last >= self.every or self.done == self.total:
            self.last = now
            self.stream.write(("\r" if self.tty else "") + self.line(now))
            if not self.tty or self.done == self.total:
                self.stream.write("\n")
            self.stream.flush()

    def line(self, now: float) -> str:
        elapsed = now - self.start
        left = (self.total - self.done) * elapsed / self.done if self.done else float("nan")
        return (
            f"sweep: {self.done}/{self.total} runs, {self.failed} failed, "
            f"{_clock(elapsed)} elapsed, ETA {_clock(left)}"
        )


def _clock(seconds: float) -> str:
    if seconds != seconds:  # NaN: no pace yet
        return "?"
    minutes, secs = divmod(int(round(seconds)), 60)
    hours, minutes = divmod(minutes, 60)
    return f"{hours}:{minutes:02d}:{secs:02d}" if hours else f"{minutes}:{secs:02d}"


def _usable_cores() -> int:
    """The CPUs this process may run on (its affinity mask where the platform has one)."""
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return os.cpu_count() or 1


def share_of_cores(workers: int, cores: int | None = None) -> int:
    """The threads each of ``workers`` runs side by side may use: ``cores`` (default: the CPUs
    this process may run on) shared evenly, at least one."""
    total = _usable_cores() if cores is None else cores
    return max(1, total // max(1, workers))


def _hold_threads(threads: int) -> None:
    """A worker's initialiser: the native core reads ``ACTMAP_THREADS`` at each parallel loop."""
    os.environ["ACTMAP_THREADS"] = str(threads)


def _execute_held(run: Run, threads: int) -> Row:
    """``execute_run`` with the native threads held to ``threads`` (a Ray task's CPUs)."""
    _hold_threads(threads)
    return execute_run(run)


def run_pool(
    runs: Sequence[Run], on_row: Callable[[Row], None], workers: int | None = None
) -> None:
    """Runs ``runs`` on a local pool of ``workers`` processes (default: all cores)."""
    if not runs:
        return
    count = workers if workers is not None else _usable_cores()
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        raise InputError(f"workers must be an integer >= 1, got {workers!r:.40}")
    import multiprocessing

    count = min(count, len(runs))
    pool = ProcessPoolExecutor(
        count,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_hold_threads,
        initargs=(share_of_cores(count),),
    )
    try:
        # At most two runs per worker queued, so that Ctrl-C or a kill leaves little in flight
        # and the rows arrive as they finish.
        queue = list(reversed(runs))
        pending: set[Future[Row]] = set()
        while queue or pending:
            while queue and len(pending) < 2 * count:
                pending.add(pool.submit(execute_run, queue.pop()))
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                on_row(future.result())
    except BrokenProcessPool as err:
        raise PlanningError(
            f"a sweep worker process died ({err}); the finished runs are kept: rerun to resume"
        ) from None
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def run_ray(
    runs: Sequence[Run],
    on_row: Callable[[Row], None],
    address: str | None = LOCAL_RAY,
    workers: int | None = None,
) -> None:
    """Runs ``runs`` as one Ray task each. A driver already connected (``ray.is_initialized``)
    is used as it is; otherwise ``ray.init(address=...)`` connects (``LOCAL_RAY``: starts a
    local instance with ``workers`` CPUs) and shuts down at the end."""
    try:
        import ray
    except ImportError as err:
        raise InputError(f"--ray needs Ray: pip install 'actmap[sweep]' ({err})") from None
    started = False
    if not ray.is_initialized():
        if address in (None, LOCAL_RAY):
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=address, log_to_driver=False)
        started = True
    try:
        # One CPU per task, as Ray schedules it: the run's threads are held to that one.
        task = ray.remote(num_cpus=1, max_retries=0)(_execute_held)
        refs = {task.remote(run, 1): run for run in runs}
        pending = list(refs)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                try:
                    row = ray.get(ref)
                except ray.exceptions.RayError as err:
                    # The task's worker died (the run itself catches its own errors): a row,
                    # so that the sweep goes on.
                    row = refs[ref].inputs() | {"error": f"{type(err).__name__}: {err}"[:2000]}
                on_row(row)
    except KeyboardInterrupt:
        for ref in pending:
            ray.cancel(ref, force=True)
        raise
    finally:
        if started:
            ray.shutdown()
