"""The run's PDDL files, problem.pddl and agents/<robot>.pddl, kept as what they are written
from (the grid and each robot's goals), rendered or written natively on demand."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import planning
from .capabilities import Units
from .capability_pddl import capability_problem_text, write_capability_problem
from .coverage import RobotFacts, problem_text, robot_facts, write_problem
from .waypoints import WaypointGrid

__all__ = ["PddlFiles", "AgentTexts"]


@dataclass
class PddlFiles:
    """What problem.pddl and agents/*.pddl say: the grid (the full problem: every robot, every
    feasible goal) and per robot its index in the grid and its goal cells (its task: its whole
    cell graph, those goals). ``agents`` is filled once the assignment is known. With
    ``units`` (a scenario with capabilities) the files are the typed problems of
    ``actmap.capability_pddl``, a robot's goal being its units (``agent_units``)."""

    grid: WaypointGrid
    name: str
    agents: dict[str, tuple[int, np.ndarray]] = field(default_factory=dict)
    written_into: Path | None = None  # the folder the run already wrote the files into
    units: Units | None = None
    agent_units: dict[str, np.ndarray] = field(default_factory=dict)

    def _typed_full(self, units: Units, path: Path | None = None) -> str:
        """The full typed problem's text; written to ``path`` instead (returns "") if given."""
        every = list(range(len(self.grid.robots)))
        feasible = np.flatnonzero(~units.unfeasible)
        if path is not None:
            write_capability_problem(path, self.grid, self.name, units, every, feasible)
            return ""
        return capability_problem_text(self.grid, self.name, units, every, feasible)

    def _typed_agent(self, units: Units, robot: str) -> str:
        index, _ = self.agents[robot]
        return capability_problem_text(
            self.grid, f"coverage-{robot}", units, [index], self.agent_units.get(robot, ())
        )

    def _full(self) -> tuple[list[RobotFacts], np.ndarray]:
        goals = np.asarray(self.grid.goals)[~np.asarray(self.grid.unfeasible, dtype=bool)]
        return [robot_facts(self.grid, k) for k in range(len(self.grid.robots))], goals

    def problem_text(self) -> str:
        if self.units is not None:
            return self._typed_full(self.units)
        return problem_text(self.grid, self.name, *self._full())

    def agent_text(self, robot: str) -> str:
        if self.units is not None:
            return self._typed_agent(self.units, robot)
        index, goals = self.agents[robot]
        return problem_text(self.grid, f"coverage-{robot}", [robot_facts(self.grid, index)], goals)

    def write(self, folder: Path) -> None:
        """problem.pddl and agents/<robot>.pddl, each written natively in blocks (unless the
        run already wrote them into this folder)."""
        if self.written_into == folder:
            return
        self.write_problem(folder)
        self.write_agents(folder)

    def write_problem(self, folder: Path, stop: planning.StopToken | None = None) -> None:
        if self.units is not None:
            self._typed_full(self.units, folder / "problem.pddl")
            return
        write_problem(folder / "problem.pddl", self.grid, self.name, *self._full(), stop=stop)

    def write_agents(self, folder: Path, stop: planning.StopToken | None = None) -> None:
        if not self.agents:
            # No robot was given goals (the run's clock ran out first): no empty agents/, which
            # would make the folder someone else's to the next run (output_dir's rules).
            return
        agents = folder / "agents"
        agents.mkdir()
        for robot, (index, goals) in self.agents.items():
            if self.units is not None:
                text = self._typed_agent(self.units, robot)
                (agents / f"{robot}.pddl").write_text(text, encoding="utf-8")
                continue
            write_problem(
                agents / f"{robot}.pddl",
                self.grid,
                f"coverage-{robot}",
                [robot_facts(self.grid, index)],
                goals,
                stop=stop,
            )


class AgentTexts(Mapping[str, str]):
    """robot -> text of agents/<robot>.pddl, rendered on access."""

    def __init__(self, files: PddlFiles) -> None:
        self._files = files

    def __getitem__(self, robot: str) -> str:
        return self._files.agent_text(robot)

    def __iter__(self) -> Iterator[str]:
        return iter(self._files.agents)

    def __len__(self) -> int:
        return len(self._files.agents)
