"""Why a robot (or the centralized search) has no plan: one record from the search to
report.json."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = ["RobotFailure", "failures_reason"]


@dataclass(frozen=True)
class RobotFailure:
    """A robot whose search found no plan (``robot`` None: the centralized search): its status
    and the limit that stopped it (``time``, ``expansions``, ``memory``; None when the task is
    unsolvable). A run's time-limit failures also say in which ``stage`` its wall clock of
    ``time_limit`` seconds ran out."""

    robot: str | None
    status: str
    limit: str | None
    stage: str | None = None
    time_limit: float | None = None

    def text(self) -> str:
        """Why there is no plan, naming the limit that stopped it (if one did)."""
        if self.stage is not None and self.limit == "time":
            return (
                f"time limit of {self.time_limit:g} s reached during {self.stage} "
                "(time_limit is the run's whole wall clock)"
            )
        return f"{self.status} ({self.limit} limit)" if self.limit else self.status

    def to_json(self) -> dict[str, Any]:
        """The failure as report.json lists it."""
        out: dict[str, Any] = {"robot": self.robot, "status": self.status, "limit": self.limit}
        if self.stage is not None:
            out |= {"stage": self.stage, "time_limit": self.time_limit}
        return out


# Stages of one search: a failure without a robot there is the centralized search's; in any
# other stage (geometry, assignment, validation, ...) it is the whole run's.
_SEARCH_STAGES = (None, "grounding", "search")


def failures_reason(failures: list[RobotFailure]) -> str:
    """A run's ``reason`` when planning failed."""
    return "planning failed: " + ", ".join(f"{_who(f)}: {f.text()}" for f in failures)


def _who(failure: RobotFailure) -> str:
    if failure.robot is not None:
        return failure.robot
    return "centralized" if failure.stage in _SEARCH_STAGES else "run"
