"""Giving the memory a run no longer uses back to the system, and keeping the writing of the
output folder from paying for Python's cyclic garbage collector.

- ``release_freed_memory()``: glibc's ``malloc_trim(0)``. The native stages (the routing, the
  validator, the worker threads' per-thread arenas) free hundreds of MB that glibc keeps in
  its arenas; a later allocation in another arena (the main thread writing the files) then
  grows the process instead of reusing them. At 100 robots on 51,615 cells the process held
  1.62 GB before the output was written and 0.59 GB after the trim. A no-op where the C
  library has no ``malloc_trim`` (not glibc).
- ``cyclic_gc_paused()``: the output writing builds millions of small objects (route graphs,
  rmf requests, the report), each allocation counting towards the cyclic collector's next
  pass over every object the process holds: at 100 robots that tripled the route graphs'
  time. Reference counting still frees what the writing drops; cycles wait for the end.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import gc
from collections.abc import Iterator
from typing import Any

__all__ = ["release_freed_memory", "cyclic_gc_paused"]


def _malloc_trim() -> Any:
    name = ctypes.util.find_library("c")
    if name is None:
        return None
    try:
        return getattr(ctypes.CDLL(name), "malloc_trim", None)
    except OSError:
        return None


_TRIM = _malloc_trim()


def release_freed_memory() -> bool:
    """Returns the heap memory that is free to the system (``malloc_trim(0)``); False when
    the C library cannot (nothing done)."""
    if _TRIM is None:
        return False
    _TRIM(0)
    return True


@contextlib.contextmanager
def cyclic_gc_paused() -> Iterator[None]:
    """The cyclic garbage collector off inside the block (as it was before afterwards)."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()
