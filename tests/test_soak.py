"""Consecutive nonlinear evaluations in one process hold their memory level (the short form of
`make soak`, which runs 10,000): no growth of live Python objects or of the malloc heap once warm,
at most one FMU instance opened (none if this process already holds the EHB's), no temporary
directory or file left (the soak counts everything the process puts in its temporary directory, not
only the fast path's copies of the FMU binaries)."""

from __future__ import annotations

from orchestrator.bench import soak, soak_table

EVALUATIONS = 400
# Over the second half (200 evaluations, after 200 of warm-up). Measured here: +0 objects and a few
# KiB of heap (allocator bookkeeping); one leaked FMU instance or closed-loop result per evaluation
# is several KiB each, so 200 of them exceed this bound many times over.
LARGEST_HEAP_GROWTH_B = 64 * 1024
LARGEST_OBJECT_GROWTH = 20


def test_evaluations_in_one_process_do_not_grow_memory_or_leak_instances():
    result = soak("EHB", evaluations=EVALUATIONS, progress=False)
    assert result["second_half_python_object_growth"] <= LARGEST_OBJECT_GROWTH, result["samples"]
    assert result["second_half_heap_growth_B"] <= LARGEST_HEAP_GROWTH_B, result["samples"]
    assert result["fmu_instances_opened"] <= 1
    assert result["leftover_temporary_dirs"] == 0 and result["leftover_temporary_files"] == 0
    assert result["failed"] < EVALUATIONS / 2, "most random points of the search space must evaluate"
    assert f"{EVALUATIONS} evaluations of EHB" in soak_table(result)
