"""The fast closed loop: the whole fixed-rate closed loop of ``closed_loop.run`` in compiled C.

``run(actuator, params, scenario)`` takes the same inputs and returns the same ``ClosedLoopRun``
as ``closed_loop.run`` with the reference plant, within 1 % of peak (tests/test_fastloop.py),
in a fraction of the time. The plant is the actuator FMU's Model Exchange interface, loaded by
the kernel with dlopen, so the FMU stays the single model source.

Modules: ``build`` (gcc, on first use, into ``build/fastloop/``), ``plant`` (the FMU's binary,
its value references and state scales), ``kernel`` (the ctypes binding of ``c/kernel.h``),
``loop`` (``run``). C sources in ``c/``: ``fmu_me.c`` (FMI 2.0 Model Exchange calls),
``sdirk.c`` (the SDIRK3 of ``orchestrator/physics/stiff.py`` with event location), ``loop.c`` (the
sampled controllers and the master loop).
"""

from orchestrator.loop.fastloop.loop import KernelWork, run, simulate

__all__ = ["KernelWork", "run", "simulate"]
