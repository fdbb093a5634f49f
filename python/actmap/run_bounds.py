"""A run's lower bounds under its clock: the bound does not hold the run up.

The LP bound (``actmap.bounds``) cannot be interrupted once HiGHS runs, so it runs in a thread
the run does not wait for, under a time limit no longer than what is left of the run's own
(``MapmConfig.time_limit``, when there is one). The cheap bounds (farthest goal, load, seconds)
come out of the same call before its LP (``on_cheap``). At the end of the run the LP's result is
taken when it is ready, or within a short grace (the larger of ``grace``'s seconds and its share
of the run's time so far, never past the run's deadline); otherwise the cheap bounds are
reported, and their ``method`` says the LP was left out.
"""

from __future__ import annotations

from concurrent.futures import FIRST_COMPLETED, Future, wait
from concurrent.futures import TimeoutError as FutureTimeout
from typing import Any

from .background import Background
from .bounds import Bounds, lower_bounds
from .run_clock import RunBudget

__all__ = ["RunBounds"]


class RunBounds:
    """The bounds of a run's grid, started at once beside the stages."""

    def __init__(
        self,
        background: Background,
        grid: Any,
        timing: Any,
        budget: RunBudget,
        *,
        lp_time_limit: float = 30.0,
        grace: tuple[float, float] = (1.0, 0.25),
    ) -> None:
        left = budget.left()
        limit = lp_time_limit if left is None else min(lp_time_limit, left)
        self._budget = budget
        self._grace = grace  # (seconds, share of the run's time so far): the larger applies
        self._cheap: Future[Bounds] = Future()
        self._full: Future[Bounds] = background.detach(
            lower_bounds, grid, time_limit=limit, timing=timing, on_cheap=self._cheap.set_result
        )

    def result(self, elapsed: float) -> Bounds:
        """The bounds, ``elapsed`` seconds into the run: the LP's when it is done within the
        grace (and the run's deadline), the cheap ones otherwise. An error of the bounds (which
        comes before the cheap ones) re-raises."""
        wait([self._cheap, self._full], return_when=FIRST_COMPLETED)
        if self._full.done() or not self._cheap.done():
            return self._full.result()
        seconds, share = self._grace
        grace = max(seconds, share * elapsed)
        left = self._budget.left()
        if left is not None:
            grace = min(grace, left)
        try:
            return self._full.result(timeout=grace)
        except FutureTimeout:
            return self._cheap.result()
