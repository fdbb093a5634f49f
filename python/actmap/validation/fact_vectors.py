"""Flat init facts read by numpy: a window of text to packed keys without a Python string per
name, the fast path of :mod:`.init_stream` for the millions of facts of a run's problem.

A window of ASCII text is taken as bytes. The parentheses' running depth finds where the run
of flat facts ``(p a b) (q c)`` ends: at the first nested list, bare name between facts,
comment, variable or the ``)`` that closes the section. Inside the run, every name's start
and end are found by comparing each byte with its neighbour, the names are gathered into a
fixed-width byte-string array, and each is numbered by a binary search in the sorted object
names (predicates likewise). The facts are then grouped by predicate, their arity and
argument types checked against per-argument boolean tables, and packed as
:class:`.atom_store.AtomStore` packs them. Anything the check does not pass (an unknown name,
a wrong arity, a type mismatch, an empty list, a name longer than 255 characters, two names
of one hash) makes the run unread here: the caller then reads it fact by fact, which names
the exact error.
"""

from __future__ import annotations

from array import array

import numpy as np

__all__ = ["FactVectors"]

_OPEN, _CLOSE = ord("("), ord(")")
_LONGEST = 255  # a longer name is read the slow way


class FactVectors:
    """The sorted object and predicate names, and per predicate its argument tables and keys."""

    def __init__(
        self,
        object_names: list[str],
        predicates: list[str],
        columns: dict[str, tuple[list[np.ndarray], array[int]]],
        bits: int,
    ) -> None:
        # Objects are numbered 0.., predicates after them: one table finds every name.
        self.names = _NameTable(object_names + predicates)
        self.predicate_base = len(object_names)
        self.tables = [columns[p] for p in predicates]
        self.bits = bits
        # The window just found: piece, start, length, its bytes, '(' and ')' and spaces.
        self.last: tuple[str, int, int, np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = (
            None
        )

    @classmethod
    def build(
        cls,
        object_names: list[str],
        columns: dict[str, tuple[list[np.ndarray], array[int]]],
        bits: int,
    ) -> FactVectors | None:
        """None when a name is not ASCII or two names share a hash (an object named as a
        predicate): such a problem is read fact by fact."""
        if not all(n.isascii() for n in object_names) or not all(p.isascii() for p in columns):
            return None
        vectors = cls(object_names, list(columns), columns, bits)
        return vectors if vectors.names.usable else None

    def window(self, piece: str, start: int, end: int) -> tuple[int, bool]:
        """Where the run of flat facts from ``start`` ends within ``piece[start:end]`` (after
        its last complete fact), and whether something else ends it inside the window."""
        text = np.frombuffer(piece[start:end].encode("ascii"), dtype=np.uint8)
        opens, closes = text == _OPEN, text == _CLOSE
        depth = np.cumsum(opens.view(np.int8) - closes.view(np.int8), dtype=np.int32)
        space = (text == 32) | ((text >= 9) & (text <= 13)) | ((text >= 28) & (text <= 31))
        bad = (depth > 1) | (depth < 0) | ((depth == 0) & ~closes & ~space)
        bad |= (text == ord(";")) | (text == ord("?"))
        broken = bool(bad.any())
        limit = int(bad.argmax()) if broken else len(text)
        ends = np.flatnonzero(closes[:limit] & (depth[:limit] == 0))
        stop = int(ends[-1]) + 1 if len(ends) else 0
        self.last = (piece, start, stop, text[:stop], opens[:stop], closes[:stop], space[:stop])
        return start + stop, broken

    def keep(self, piece: str, start: int, stop: int) -> bool:
        """Checks and keeps the facts of the run ``piece[start:stop]`` just found by
        :meth:`window`; False (nothing kept) when any fact does not pass."""
        last = self.last
        if last is None or last[0] is not piece or last[1] != start or last[1] + last[2] != stop:
            return False
        _, _, _, text, opens, closes, space = last
        delimiter = space | opens | closes
        word = ~delimiter
        is_start = np.zeros(len(text), dtype=bool)
        is_start[1:] = word[1:] & delimiter[:-1]
        starts = np.flatnonzero(is_start)
        if not len(starts):
            return False
        chars = text[word]  # every name's characters, name after name
        lengths = np.diff(np.append(np.flatnonzero(is_start[word]), len(chars)))
        if int(lengths.max()) > _LONGEST:
            return False
        fact_opens = np.flatnonzero(opens)
        widths = np.bincount(np.searchsorted(fact_opens, starts) - 1, minlength=len(fact_opens))
        if widths.min() == 0:
            return False  # an empty list '()'
        words = _Words(chars, lengths)
        firsts = np.concatenate(([0], np.cumsum(widths)[:-1]))
        is_head = np.zeros(len(starts), dtype=bool)
        is_head[firsts] = True
        numbers = self.names.find(words)
        if numbers is None:
            return False
        is_predicate = numbers >= self.predicate_base
        if not (is_predicate == is_head).all():
            return False
        heads = numbers[firsts] - self.predicate_base
        groups = []
        for predicate in np.flatnonzero(np.bincount(heads)):
            fits, keys = self.tables[int(predicate)]
            rows = firsts[heads == predicate]
            if not (widths[heads == predicate] == len(fits) + 1).all():
                return False
            columns = [numbers[rows + 1 + k] for k in range(len(fits))]
            if not all(fit[column].all() for fit, column in zip(fits, columns)):
                return False
            groups.append((keys, len(rows), columns))
        for keys, count, columns in groups:
            packed = np.zeros(count, dtype=np.int64)
            for column in columns:
                packed <<= self.bits
                packed |= column
            keys.frombytes(packed.tobytes())
        return True


# Names are found by a 64-bit polynomial hash (sum of byte * P^offset, wrapping), searched in
# the sorted hashes of the names, and then compared byte by byte: a hash only proposes.
_P = 0x9E3779B97F4A7C15
_POWERS = np.array([pow(_P, j, 1 << 64) for j in range(_LONGEST + 1)], dtype=np.uint64)
_MIX = np.uint64(0xD6E8FEB86659FD93)  # odd: spreads the hash into the top bits


class _Words:
    """Names as one byte array, name after name, with their lengths and hashes."""

    def __init__(self, chars: np.ndarray, lengths: np.ndarray) -> None:
        self.chars, self.lengths = chars, lengths
        self.offsets = np.concatenate(([0], np.cumsum(lengths)[:-1])).astype(np.int64)
        self.within = np.arange(len(chars), dtype=np.int64) - np.repeat(self.offsets, lengths)
        contributions = chars.astype(np.uint64) * _POWERS[self.within]
        self.hashes = np.add.reduceat(contributions, self.offsets) if len(chars) else contributions


class _NameTable:
    """Names to their numbers: a hash table of at least four slots a name, open addressing
    (a name sits at its hash's top bits, or the next free slot), looked up for all words at
    once probe by probe. Unusable if two names share a hash."""

    def __init__(self, names: list[str]) -> None:
        encoded = [n.encode("ascii") for n in names]
        self.words = _Words(
            np.frombuffer(b"".join(encoded), dtype=np.uint8),
            np.array([len(e) for e in encoded], dtype=np.int64),
        )
        bits = max(4, (4 * len(names)).bit_length())
        self.shift = np.uint64(64 - bits)
        self.mask = (1 << bits) - 1
        slots = [-1] * (1 << bits)
        self.probes = 1
        for number, slot in enumerate(self._home(self.words.hashes).tolist()):
            probes = 1
            while slots[slot] != -1:
                slot = (slot + 1) & self.mask
                probes += 1
            slots[slot] = number
            self.probes = max(self.probes, probes)
        self.slots = np.array(slots, dtype=np.int64)
        ordered = np.sort(self.words.hashes)
        self.usable = bool(len(names)) and bool((ordered[1:] != ordered[:-1]).all())

    def _home(self, hashes: np.ndarray) -> np.ndarray:
        home: np.ndarray = ((hashes * _MIX) >> self.shift).astype(np.int64)
        return home

    def find(self, words: _Words) -> np.ndarray | None:
        """The number of every word, or None when one is no name."""
        if not self.usable:
            return None
        mine = self.words
        home = self._home(words.hashes)
        entry = np.full(len(home), -1, dtype=np.int64)
        pending = np.arange(len(home))
        for probe in range(self.probes):
            candidate = self.slots[(home[pending] + probe) & self.mask]
            hit = candidate >= 0
            hit[hit] = mine.hashes[candidate[hit]] == words.hashes[pending[hit]]
            entry[pending[hit]] = candidate[hit]
            pending = pending[~hit]
            if not len(pending):
                break
        if len(pending):
            return None
        if not (mine.lengths[entry] == words.lengths).all():
            return None
        position = np.repeat(mine.offsets[entry], words.lengths) + words.within
        if not (mine.chars[position] == words.chars).all():
            return None
        return entry
