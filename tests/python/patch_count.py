"""An independent count of a robot's territory patches, for the tests (not actmap.territories):
the connected components of a set of (row, col) waypoint cells, two cells being neighbours when
they are 8-neighbours, by a plain depth-first search."""

from __future__ import annotations

import itertools


def patches(cells: set[tuple[int, int]]) -> int:
    """How many 8-connected patches ``cells`` fall into."""
    seen: set[tuple[int, int]] = set()
    count = 0
    for c in cells:
        if c in seen:
            continue
        count += 1
        stack = [c]
        seen.add(c)
        while stack:
            r, q = stack.pop()
            for dr, dq in itertools.product((-1, 0, 1), repeat=2):
                n = (r + dr, q + dq)
                if n in cells and n not in seen:
                    seen.add(n)
                    stack.append(n)
    return count
