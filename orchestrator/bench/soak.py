"""Many consecutive evaluations in one process, memory sampled as they go (`make soak`)."""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from contextlib import contextmanager
from dataclasses import asdict, astuple
from pathlib import Path
from typing import Iterator

import numpy as np
from threadpoolctl import threadpool_limits


SOAK_SAMPLES = 20
"""Memory is sampled this many times, evenly, over a soak."""


@contextmanager
def private_temporary_directory() -> Iterator[Path]:
    """Every temporary file and directory this process makes meanwhile, in one fresh directory.

    Python's ``tempfile`` (which FMPy, the fast path and the FMU build use) and native code that
    reads TMPDIR put their temporaries there, whatever their names; what is left in it when the
    block ends was leaked. The directory is removed afterwards."""
    root = Path(tempfile.mkdtemp(prefix="bbw-soak-"))
    saved_tempdir, saved_environment = tempfile.tempdir, os.environ.get("TMPDIR")
    tempfile.tempdir, os.environ["TMPDIR"] = str(root), str(root)
    try:
        yield root
    finally:
        tempfile.tempdir = saved_tempdir
        if saved_environment is None:
            os.environ.pop("TMPDIR", None)
        else:
            os.environ["TMPDIR"] = saved_environment
        shutil.rmtree(root, ignore_errors=True)


def soak(actuator: str = "EHB", evaluations: int = 10_000, seed: int = 0, progress: bool = True) -> dict:
    """``evaluations`` consecutive nonlinear-objective evaluations in this one process, at random
    points of the search space, as a worker runs them (one native thread).

    Memory (:mod:`orchestrator.bench.memory`: resident size, malloc heap in use, live Python objects) is
    sampled SOAK_SAMPLES times. Growth is judged over the second half, after warm-up (caches,
    the kernel build, allocator arenas) has settled: a leak grows linearly through it, allocator
    noise does not. Also reported: FMU instances held by the fast path, and every temporary
    directory and file the soak's evaluations left behind (``private_temporary_directory``)."""
    from tqdm.auto import tqdm

    from orchestrator.loop.fastloop import loop as fastloop_loop
    from orchestrator.bench.memory import MemorySample, sample
    from orchestrator.studies.objectives import objective
    from orchestrator.studies.optimization.parallel import evaluate_point
    from orchestrator.studies.optimize import search_space

    space = search_space(actuator)
    cost = objective("nonlinear", actuator)
    rng = np.random.default_rng(seed)
    every = max(1, evaluations // SOAK_SAMPLES)
    # Preallocated, so that keeping the samples adds no Python objects to what is counted.
    table = np.zeros((evaluations // every + 1, 4), dtype=np.int64)
    taken, failed, start = 0, 0, time.perf_counter()
    instances_before = len(fastloop_loop.open_plants())
    with threadpool_limits(limits=1), private_temporary_directory() as temporary, \
            tqdm(total=evaluations, desc=f"soak {actuator}", unit="eval", disable=not progress) as bar:
        for k in range(1, evaluations + 1):
            failed += evaluate_point(cost, space.to_physical(rng.random(space.dimension))).status != "ok"
            bar.update(1)
            if k % every == 0 or k == evaluations:
                table[taken] = astuple(sample(k))
                taken += 1
        left = [entry.is_dir() for entry in temporary.iterdir()]      # counted before the directory goes
    samples = [MemorySample(*(int(v) for v in row)) for row in table[:taken]]
    half = [s for s in samples if s.after >= evaluations / 2]
    first, last = half[0], half[-1]
    done = last.after - first.after
    return {"actuator": actuator, "evaluations": evaluations, "failed": failed,
            "samples": [asdict(s) for s in samples],
            "second_half_evaluations": done,
            "second_half_resident_growth_B": last.resident_B - first.resident_B,
            "second_half_heap_growth_B": last.heap_in_use_B - first.heap_in_use_B,
            "second_half_python_object_growth": last.python_objects - first.python_objects,
            "second_half_heap_growth_B_per_eval": (last.heap_in_use_B - first.heap_in_use_B) / max(done, 1),
            "fmu_instances": len(fastloop_loop.open_plants()),
            "fmu_instances_opened": len(fastloop_loop.open_plants()) - instances_before,
            "leftover_temporary_dirs": sum(left),
            "leftover_temporary_files": len(left) - sum(left),
            "wall_s": time.perf_counter() - start}


def soak_in_worker(**settings) -> dict:
    """:func:`soak` in a worker process started as the optimizer's process back end starts them
    (spawned, native threads capped at one)."""
    from orchestrator.studies.optimization.parallel import worker_pool

    with worker_pool(1) as pool:
        return pool.submit(soak, **settings).result()


def soak_table(result: dict) -> str:
    """The soak's memory samples and verdict as readable text."""
    lines = [f"soak: {result['evaluations']} evaluations of {result['actuator']} in one worker process, "
             f"{result['failed']} failed, {result['wall_s']:.0f} s",
             f"{'after':>7} {'resident MB':>12} {'heap in use MB':>15} {'Python objects':>15}"]
    for s in result["samples"]:
        lines.append(f"{s['after']:7d} {s['resident_B'] / 2**20:12.2f} {s['heap_in_use_B'] / 2**20:15.3f} "
                     f"{s['python_objects']:15d}")
    lines.append(f"second half ({result['second_half_evaluations']} evaluations): resident "
                 f"{result['second_half_resident_growth_B'] / 2**10:+.0f} KiB, heap "
                 f"{result['second_half_heap_growth_B'] / 2**10:+.1f} KiB "
                 f"({result['second_half_heap_growth_B_per_eval']:+.2f} B per evaluation), Python objects "
                 f"{result['second_half_python_object_growth']:+d}; FMU instances opened {result['fmu_instances_opened']}, "
                 f"temporary directories left {result['leftover_temporary_dirs']}, "
                 f"temporary files left {result['leftover_temporary_files']}")
    return "\n".join(lines)
