"""The cost/makespan trade-off of a sweep: which runs no other run of their site beats on both
fleet cost and makespan_s (the non-dominated ones), and pareto.png drawing it per site.

A run counts when it has a valid plan and a collision-free schedule (a finite makespan_s). Run
``q`` dominates ``p`` when it costs no more, ends no later, and is strictly better in one of the
two; two runs with the same cost and makespan_s do not dominate each other, so both are marked.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["non_dominated", "pareto_column", "draw_pareto"]


def non_dominated(costs: Any, makespans: Any) -> np.ndarray:
    """Per point, whether no other point dominates it (module docstring), in O(n log n): by
    cost, then makespan, a point is non-dominated when it is the best makespan of its cost and
    beats every cheaper point's."""
    cost = np.asarray(costs, dtype=float)
    span = np.asarray(makespans, dtype=float)
    out = np.zeros(len(cost), dtype=bool)
    order = np.lexsort((span, cost))
    best = np.inf
    i = 0
    while i < len(order):
        j = i
        while j < len(order) and cost[order[j]] == cost[order[i]]:
            j += 1
        group = order[i:j]
        low = span[group[0]]  # the group's least makespan (sorted)
        if low < best:
            out[group[span[group] == low]] = True
            best = low
        i = j
    return out


def pareto_column(frame: Any) -> Any:
    """A boolean Series over ``frame``'s rows: non-dominated within its site (False for runs
    without a schedule)."""
    import pandas as pd

    feasible = (
        frame["valid"].astype(bool)
        & frame["schedule_ok"].astype(bool)
        & frame["makespan_s"].notna()
        & frame["error"].isna()
    )
    out = pd.Series(False, index=frame.index)
    for _, rows in frame[feasible].groupby("site", sort=False):
        marks = non_dominated(rows["fleet_cost"].to_numpy(), rows["makespan_s"].to_numpy())
        out.loc[rows.index[marks]] = True
    return out


def draw_pareto(frame: Any, path: Path, shift_s: float | None = None) -> None:
    """pareto.png: one panel per site, fleet cost against makespan_s, every run with a schedule
    as a grey dot, the non-dominated ones in red joined by their staircase, the shift as a
    dashed line. Needs the ``pareto`` column (:func:`pareto_column`)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    sites = list(dict.fromkeys(frame["site"]))
    cols = min(len(sites), 3) or 1
    rows = max(1, -(-len(sites) // cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.8 * cols, 3.8 * rows), squeeze=False)
    for ax, site in zip(axes.ravel(), sites):
        part = frame[(frame["site"] == site) & frame["makespan_s"].notna()]
        front = part[part["pareto"].astype(bool)].sort_values(["fleet_cost", "makespan_s"])
        ax.scatter(part["fleet_cost"], part["makespan_s"], s=14, c="0.6", label="runs")
        ax.step(
            front["fleet_cost"],
            front["makespan_s"],
            where="post",
            c="tab:red",
            lw=1,
        )
        ax.scatter(
            front["fleet_cost"], front["makespan_s"], s=30, c="tab:red", label="non-dominated"
        )
        if shift_s is not None:
            ax.axhline(shift_s, ls="--", c="tab:blue", lw=1, label="shift")
        ax.set_title(str(site))
        ax.set_xlabel("fleet cost")
        ax.set_ylabel("makespan (s)")
        ax.grid(alpha=0.3)
        if len(part) == 0:
            ax.text(0.5, 0.5, "no run with a schedule", ha="center", transform=ax.transAxes)
    for ax in axes.ravel()[len(sites) :]:
        ax.set_visible(False)
    handles, labels = axes.ravel()[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=len(labels), frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    tmp = path.with_name(path.name + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(path)
