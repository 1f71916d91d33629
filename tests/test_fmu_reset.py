"""Parameters change between runs through fmi2Reset, and reset-and-run cycles do not leak memory.

Memory is measured two ways: the resident set size (what the operating system sees), and the
bytes glibc's malloc has handed out and not got back (mallinfo2). RSS alone misses small leaks,
because freed heap pages of the test process are reused before new ones are mapped.
"""
from __future__ import annotations

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from orchestrator.bench.memory import heap_bytes_in_use, resident_bytes
from orchestrator.physics.parameters import parameter_set

CYCLES = 10_000
WARM_UP_CYCLES = 500
# Bytes over CYCLES. RSS moves in pages and arenas (Python maps 256 KiB at a time), so its bound is
# loose; the heap bound is the tight one: a leak of 2 bytes per cycle would exceed it.
LARGEST_RSS_GROWTH = 1024 * 1024
LARGEST_HEAP_GROWTH = 16 * 1024


@pytest.fixture(scope="module")
def ehb(built_fmus):
    """An instantiated EHB co-simulation slave (the stiffest actuator) and its value references."""
    fmu = built_fmus["EHB"]
    description = read_model_description(str(fmu))
    slave = FMU2Slave(guid=description.guid, unzipDirectory=extract(str(fmu)), modelIdentifier="EHB",
                      instanceName="ehb")
    slave.instantiate()
    yield slave, {v.name: v.valueReference for v in description.modelVariables}
    slave.freeInstance()


def _run(slave: FMU2Slave, references: dict[str, int], parameters: dict[str, float], steps: int) -> list[float]:
    """One run from rest: set parameters, initialize, open the build valve, step 1 ms ``steps`` times."""
    slave.setupExperiment(startTime=0.0)
    slave.setReal([references[n] for n in parameters], list(parameters.values()))
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    slave.setReal([references["u_b"]], [0.2])
    for k in range(steps):
        slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    return slave.getReal([references["P_cyl"], references["F_cl"], references["E_usage"]])


def test_reset_applies_new_parameters_like_a_fresh_instance(ehb, built_fmus):
    slave, references = ehb
    optimized = parameter_set("EHB", "paper_nl")
    slave.reset()
    first = _run(slave, references, parameter_set("EHB", "initial"), 300)
    slave.reset()
    second = _run(slave, references, optimized, 300)
    assert second != first, "the parameters set after fmi2Reset must change the run"
    fmu = built_fmus["EHB"]
    description = read_model_description(str(fmu))
    fresh = FMU2Slave(guid=description.guid, unzipDirectory=extract(str(fmu)), modelIdentifier="EHB",
                      instanceName="fresh")
    fresh.instantiate()
    try:
        assert _run(fresh, references, optimized, 300) == pytest.approx(second, rel=1e-12)
    finally:
        fresh.freeInstance()


def test_ten_thousand_reset_cycles_do_not_grow_memory(ehb):
    slave, references = ehb
    values = parameter_set("EHB", "initial")
    for _ in range(WARM_UP_CYCLES):
        slave.reset()
        _run(slave, references, values, 5)
    rss_before, heap_before = resident_bytes(), heap_bytes_in_use()
    for k in range(CYCLES):
        slave.reset()
        _run(slave, references, {**values, "K_cal": values["K_cal"] * (1 - 1e-3 * (k % 7))}, 5)
    rss_growth, heap_growth = resident_bytes() - rss_before, heap_bytes_in_use() - heap_before
    assert heap_growth <= LARGEST_HEAP_GROWTH, f"malloc heap grew by {heap_growth} bytes over {CYCLES} cycles"
    assert rss_growth <= LARGEST_RSS_GROWTH, f"resident memory grew by {rss_growth} bytes over {CYCLES} cycles"
