"""An initial state of millions of ground atoms kept as integers: 8 bytes an atom, not ~150.

A run's own problem of 500 robots holds tens of millions of ``connected`` and ``reachable``
facts; as Python tuples of names they need several gigabytes. :class:`AtomStore` numbers the
problem's objects and packs each atom of a predicate of arity ``k`` into one 64-bit integer
(``k`` object numbers of ``bits`` bits each, the first argument highest), appended to a
per-predicate ``array('q')`` while the problem is read; :meth:`AtomStore.finish` sorts each
into a numpy array and returns a :class:`CompactAtoms`, an :class:`.model.AtomSet` that
answers ``atom in s`` by a binary search. An atom that does not pack (too many objects for
its arity) is kept as a tuple beside them. A small initial state (fewer than
:data:`COMPACT_MIN_ATOMS` atoms) is returned as the plain frozenset of tuples it always was.
"""

from __future__ import annotations

from array import array
from collections.abc import Iterator

import numpy as np

from .model import Atom, AtomSet

__all__ = ["AtomStore", "CompactAtoms", "COMPACT_MIN_ATOMS"]

#: Fewer atoms than this are kept as a frozenset of tuples (as fast as it gets, and small).
COMPACT_MIN_ATOMS = 100_000
_KEY_BITS = 63


class AtomStore:
    """Collects the atoms of an initial state; ``names`` are the objects (constants and
    problem objects), ``arities`` the predicates an atom may have (``=`` included)."""

    def __init__(self, names: list[str], arities: dict[str, int]) -> None:
        self.names = names
        self.ids = {name: i for i, name in enumerate(names)}
        self.bits = max(1, (len(names) - 1).bit_length())
        self.keys: dict[str, array[int]] = {
            pred: array("q") for pred, k in arities.items() if k * self.bits <= _KEY_BITS
        }
        self.arities = arities
        self.other: set[Atom] = set()

    def add(self, atom: Atom) -> None:
        """Adds a checked atom (known predicate and arity, declared objects)."""
        keys = self.keys.get(atom[0])
        if keys is None:
            self.other.add(tuple(atom))
            return
        key = 0
        ids, bits = self.ids, self.bits
        for name in atom[1:]:
            key = (key << bits) | ids[name]
        keys.append(key)

    def finish(self) -> frozenset[Atom] | CompactAtoms:
        """The initial state; the store is empty afterwards."""
        sorted_keys = {}
        for pred, keys in self.keys.items():
            if keys:
                # Sorted, then duplicates dropped (np.unique's hashing is far slower here).
                packed = np.frombuffer(keys, dtype=np.int64).copy()
                del keys[:]
                packed.sort()
                if len(packed) > 1:
                    packed = packed[np.concatenate(([True], packed[1:] != packed[:-1]))]
                sorted_keys[pred] = packed
        self.keys = {}
        compact = CompactAtoms(
            self.names, self.ids, self.bits, self.arities, sorted_keys, self.other
        )
        if len(compact) < COMPACT_MIN_ATOMS:
            return frozenset(compact)
        return compact


class CompactAtoms(AtomSet):
    """A read-only set of ground atoms over sorted packed keys (see the module docstring)."""

    __slots__ = ("names", "ids", "bits", "arities", "sorted_keys", "other", "_len")

    def __init__(
        self,
        names: list[str],
        ids: dict[str, int],
        bits: int,
        arities: dict[str, int],
        sorted_keys: dict[str, np.ndarray],
        other: set[Atom],
    ) -> None:
        self.names, self.ids, self.bits, self.arities = names, ids, bits, arities
        self.sorted_keys, self.other = sorted_keys, frozenset(other)
        self._len = sum(len(k) for k in sorted_keys.values()) + len(self.other)

    def __contains__(self, atom: object) -> bool:
        if type(atom) is not tuple or not atom:
            return False
        keys = self.sorted_keys.get(atom[0])
        if keys is None:
            return atom in self.other
        if len(atom) - 1 != self.arities[atom[0]]:
            return False
        key = 0
        ids, bits = self.ids, self.bits
        for name in atom[1:]:
            i = ids.get(name)
            if i is None:
                return False
            key = (key << bits) | i
        at = int(keys.searchsorted(key))
        return at < len(keys) and int(keys[at]) == key

    def __iter__(self) -> Iterator[Atom]:
        names = np.array(self.names, dtype=object)
        mask = (1 << self.bits) - 1
        for pred, keys in self.sorted_keys.items():
            arity = self.arities[pred]
            for start in range(0, len(keys), 65536):
                block = keys[start : start + 65536]
                columns = [
                    names[(block >> (self.bits * (arity - 1 - k))) & mask] for k in range(arity)
                ]
                if not columns:
                    yield from ((pred,) for _ in range(len(block)))
                    continue
                for args in zip(*columns):
                    yield (pred, *args)
        yield from self.other

    def __len__(self) -> int:
        return self._len
