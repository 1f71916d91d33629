"""What a process holds in memory, three ways, for the leak checks (Linux, glibc).

* resident set size: what the operating system sees; it moves in pages and arenas, so freed heap
  reused before new pages are mapped hides small leaks;
* the malloc heap in use (glibc's mallinfo2: small blocks plus mmapped ones): catches leaks in C
  (FMU instances, the closed-loop kernel) and in Python objects over 512 bytes;
* live Python objects tracked by the garbage collector: catches leaks of small Python objects,
  which Python's own allocator keeps outside malloc's count.
"""

from __future__ import annotations

import ctypes
import gc
import os
from dataclasses import dataclass


class _MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in
                ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks", "fordblks",
                 "keepcost")]


def resident_bytes() -> int:
    """Resident set size of this process [B]."""
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def heap_bytes_in_use() -> int:
    """Bytes allocated with malloc and not freed [B]: small blocks plus mmapped ones."""
    mallinfo2 = ctypes.CDLL("libc.so.6").mallinfo2
    mallinfo2.restype = _MallInfo2
    info = mallinfo2()
    return info.uordblks + info.hblkhd


def python_objects() -> int:
    """Live objects tracked by the garbage collector, after a full collection."""
    gc.collect()
    return len(gc.get_objects())


@dataclass(frozen=True)
class MemorySample:
    """The three measures at one moment; ``after`` is how many units of work had been done."""

    after: int
    resident_B: int
    heap_in_use_B: int
    python_objects: int


def sample(after: int) -> MemorySample:
    """Measure now."""
    return MemorySample(after, resident_bytes(), heap_bytes_in_use(), python_objects())
