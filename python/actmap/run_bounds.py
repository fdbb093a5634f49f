"""A run's lower bounds under its clock: the bound does not hold the run up.

The LP bound (``actmap.bounds``) cannot be interrupted once HiGHS runs, so it runs in a thread
the run does not wait for, under a time limit no longer than what is left of the run's own
(``MapmConfig.time_limit``, when there is one). The cheap bounds (farthest goal, load, seconds)
come out of the same call before its LP (``on_cheap``). At the end of the run the LP's result is
taken when it is ready. A small LP (at most ``WAITED_LP_PAIRS`` stops, under a second on the
shipped scenarios) is waited for up to ``SMALL_LP_WAIT`` seconds or the run's own time so far,
whichever is longer, within the run's deadline: so the same small task gets the same bound
however loaded the machine, and a small LP that is slow to solve still does not hold the run.
A larger one is waited for a short grace (the larger of ``grace``'s seconds and its share of
the run's time so far, never past the run's deadline); then the cheap bounds are reported, and
their ``method`` says the LP was left out.
"""

from __future__ import annotations

from concurrent.futures import FIRST_COMPLETED, Future, wait
from concurrent.futures import TimeoutError as FutureTimeout
from typing import Any

from .background import Background
from .bounds import Bounds, lower_bounds
from .run_clock import RunBudget

__all__ = ["RunBounds", "SMALL_LP_WAIT", "WAITED_LP_PAIRS"]

# The LP's size (distinct robot-stop pairs, its covering non-zeros) up to which the run waits for
# it: the shipped scenarios have 920 to 71,520; 35,000 solve in about 0.4 s alone.
WAITED_LP_PAIRS = 50_000
# How long the run waits at least for such a small LP (seconds; longer when the run itself took
# longer): far above what the shipped scenarios' LPs take on a loaded machine, so that their
# bound does not depend on the load.
SMALL_LP_WAIT = 5.0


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
        units: Any = None,
    ) -> None:
        left = budget.left()
        limit = lp_time_limit if left is None else min(lp_time_limit, left)
        self._budget = budget
        self._grace = grace  # (seconds, share of the run's time so far): the larger applies
        self._cheap: Future[Bounds] = Future()
        self._full: Future[Bounds] = background.detach(
            lower_bounds,
            grid,
            time_limit=limit,
            timing=timing,
            on_cheap=self._cheap.set_result,
            units=units,
        )

    def result(self, elapsed: float) -> Bounds:
        """The bounds, ``elapsed`` seconds into the run: the LP's when it is done within the
        grace (and the run's deadline), the cheap ones otherwise. An error of the bounds (which
        comes before the cheap ones) re-raises."""
        wait([self._cheap, self._full], return_when=FIRST_COMPLETED)
        if self._full.done() or not self._cheap.done():
            return self._full.result()
        left = self._budget.left()
        if self._cheap.result().stop_pairs <= WAITED_LP_PAIRS:
            # A small LP: its bound, unless it takes longer than SMALL_LP_WAIT or the run itself
            # so far (a 2,177-cell maze with 8 robots has 17,000 pairs but deep layers: its LP
            # took 30 s and held up a 2-second run), never past the deadline.
            grace = max(SMALL_LP_WAIT, elapsed)
            if left is not None:
                grace = min(grace, left)
        else:
            seconds, share = self._grace
            grace = max(seconds, share * elapsed)
            if left is not None:
                grace = min(grace, left)
        try:
            return self._full.result(timeout=grace)
        except FutureTimeout:
            return self._cheap.result()
