"""Child process of test_interrupt.py: starts one long native call, prints "ready" when it is
about to start, and reports how it ended. Usage: interrupt_child.py solve|solve_many|ground."""

from __future__ import annotations

import sys
import time

from actmap.planning import Task, solve, solve_many
from hostile_tasks import BLOWUP_DOMAIN, TOGGLES_DOMAIN, blowup_problem, toggles_problem


def main(mode: str) -> int:
    # Limits far beyond the test's patience keep a failing test from running away.
    limits = {"time_limit": 120, "memory_limit_mb": 2000}
    task = Task.from_pddl(TOGGLES_DOMAIN, toggles_problem(40))
    print("ready", flush=True)
    start = time.monotonic()
    try:
        if mode == "solve":
            result = solve(task, **limits)
        elif mode == "solve_many":
            result = solve_many([task, task, task], **limits)
        else:
            result = Task.from_pddl(BLOWUP_DOMAIN, blowup_problem(), time_limit=120)
    except KeyboardInterrupt:
        print(f"KeyboardInterrupt after {time.monotonic() - start:.2f} s", flush=True)
        return 130
    print(f"not interrupted: {result!r:.200}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
