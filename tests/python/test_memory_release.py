"""actmap.memory_release: the freed heap is returned on glibc (this project's platform) and
the resident set does not grow by it; the cyclic collector is paused inside the block only,
and restored as it was (also when the block raises)."""

from __future__ import annotations

import gc
import platform

import numpy as np
import pytest
from actmap.memory_release import cyclic_gc_paused, release_freed_memory


def _rss_kb() -> int:
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def test_release_returns_freed_memory_on_glibc():
    assert platform.libc_ver()[0] == "glibc", "the project's platform is Debian (glibc)"
    # 160 MB in blocks of 16 KB (below mmap's threshold: they live in the heap), one in four
    # kept: the freed ones lie between kept ones, which glibc keeps resident unless trimmed.
    blocks = [np.ones(2000, dtype=np.float64) for _ in range(10000)]
    keep = blocks[::4]
    del blocks
    before = _rss_kb()
    assert release_freed_memory() is True
    assert before - _rss_kb() > 60_000  # of the 120 MB freed, most is returned (KB)
    assert all(k.sum() == 2000.0 for k in keep)


def test_gc_paused_inside_and_restored():
    assert gc.isenabled()
    with cyclic_gc_paused():
        assert not gc.isenabled()
    assert gc.isenabled()
    with pytest.raises(RuntimeError), cyclic_gc_paused():
        raise RuntimeError("x")
    assert gc.isenabled()
    gc.disable()
    try:
        with cyclic_gc_paused():
            assert not gc.isenabled()
        assert not gc.isenabled()  # it was off before: stays off
    finally:
        gc.enable()
