"""The exceptions several layers share: raised low (an integrator, a closed loop, the fast path's
machinery), caught high (the command line, the optimizer's workers, the results tables).

This module imports nothing of the project, so every layer may import it.
"""

from __future__ import annotations


class IntegrationError(RuntimeError):
    """A plant could not be advanced over a communication step: the implicit stages of the SDIRK
    did not converge on the step halved MAX_SPLITS times (orchestrator.physics.stiff), or an FMU's
    fmi2DoStep failed."""


class ClosedLoopFailure(RuntimeError):
    """The closed loop failed: it diverged (a non-finite signal, or a clamp force beyond the
    frame's FORCE_LIMIT), its plant's integration failed, or it ran over its wall-time budget.
    The message says which actuator, when [s] and why. A failure of the design evaluated."""


class MachineryFailure(RuntimeError):
    """The machinery, not the design, failed an evaluation (an FMU instance in a bad state, a
    worker or scheduler lost): retried, never a point's score."""
