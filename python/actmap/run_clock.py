"""A run's clock: the wall time of each stage (:class:`StageTimer`) and the one deadline and
stop tokens the whole run shares (:class:`RunBudget`)."""

from __future__ import annotations

import contextlib
import gc
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from typing import Any

from . import planning
from .planning import NO_LIMIT_PAST
from .robot_failure import RobotFailure

__all__ = ["StageTimer", "RunBudget", "gc_paused", "stopping_on_error", "timed"]


class StageTimer:
    """Wall time per stage: ``lap(key)`` charges the time since the previous lap to ``key``."""

    def __init__(self) -> None:
        self.times: dict[str, float] = {}
        self._tick = time.perf_counter()

    def lap(self, key: str) -> None:
        now = time.perf_counter()
        self.times[key] = self.times.get(key, 0.0) + now - self._tick
        self._tick = now

    def add(self, times: Mapping[str, float]) -> None:
        """Charges laps measured elsewhere (in their order); the next lap counts from now."""
        for key, seconds in times.items():
            self.times[key] = self.times.get(key, 0.0) + seconds
        self._tick = time.perf_counter()


class RunBudget:
    """The wall clock of a run (``MapmConfig.time_limit``): one deadline, counted from the
    run's start (``started``, a ``time.monotonic()`` value), shared by every stage (geometry,
    assignment, each parse, grounding, search and re-ordering in whatever thread, validation,
    the schedule and the bounds), and two stop tokens: ``stop`` ends the planning calls (on
    Ctrl-C in the main thread, or an error), ``clock`` is raised at the deadline itself and
    ends the native work that has no deadline of its own (the geometry, the schedule).
    ``lap(stage)`` after each stage remembers the first stage that ended past the deadline
    (``ran_out_in``). ``close()`` cancels the deadline's timer."""

    def __init__(
        self,
        seconds: float | None,
        stop: planning.StopToken | None = None,
        *,
        started: float | None = None,
    ) -> None:
        self.seconds = seconds
        start = time.monotonic() if started is None else started
        # A limit past ~31 years is no limit: 1e308 s overflowed the native deadlines (every
        # search 'reached' it at once) and the timer's wait.
        limited = seconds is not None and seconds < NO_LIMIT_PAST
        self.deadline = start + seconds if limited and seconds is not None else None
        self.stop = stop if stop is not None else planning.StopToken()
        self.clock = planning.StopToken()
        self.ran_out_in: str | None = None
        self._timer: threading.Timer | None = None
        if self.deadline is not None:
            wait = max(self.deadline - time.monotonic(), 0.0)
            self._timer = threading.Timer(wait, self.clock.stop)
            self._timer.daemon = True
            self._timer.start()

    def close(self) -> None:
        """Cancels the timer that raises ``clock`` at the deadline."""
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None

    def lap(self, stage: str) -> None:
        """Notes ``stage`` as the one that ran out when the deadline passed during it (the
        first such stage is kept)."""
        if self.ran_out_in is None and self.spent():
            self.ran_out_in = stage

    def left(self) -> float | None:
        """Seconds left (None: no limit); 0.0 once the deadline has passed."""
        if self.deadline is None:
            return None
        return max(self.deadline - time.monotonic(), 0.0)

    def spent(self) -> bool:
        """Whether the deadline has passed."""
        left = self.left()
        return left is not None and left <= 0.0

    def failure(self, robot: str | None, stage: str) -> RobotFailure:
        """The failure of ``robot`` (None: the centralized search, or the run) that ran out of
        this budget during ``stage``, or during an earlier stage that already overran it."""
        return RobotFailure(
            robot, "limit_reached", "time", stage=self.ran_out_in or stage, time_limit=self.seconds
        )


@contextlib.contextmanager
def gc_paused() -> Iterator[None]:
    """Pauses the cyclic garbage collector around stages that allocate many acyclic tuples
    (task facts, validator states), which it would otherwise scan again and again."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


@contextlib.contextmanager
def stopping_on_error(stop: planning.StopToken) -> Iterator[None]:
    """Ctrl-C reaches only the main thread: when the block leaves with an exception, ``stop``
    ends the native calls of the worker threads too, so that leaving their thread pool (listed
    before this in the same ``with``) does not wait for them."""
    try:
        yield
    except BaseException:
        stop.stop()
        raise


def timed(fn: Callable[..., Any], *args: Any) -> float:
    """Runs ``fn(*args)`` and returns its wall time."""
    t = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t
