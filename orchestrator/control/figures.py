"""Bode magnitude plots of T, S and Y for every loop (the paper's Figure 6)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from orchestrator import ACTUATORS  # noqa: E402
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set  # noqa: E402
from orchestrator.control.cascade import CascadeDesign, design  # noqa: E402


def bode_magnitudes(cascade: CascadeDesign, set_name: str, directory: Path | str = "results") -> Path:
    """Write ``<directory>/bode_<actuator>_<set>.png``: |T|, |S|, |Y| in dB per loop; returns the path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    loops = cascade.loops
    fig, axes = plt.subplots(1, len(loops), figsize=(5 * len(loops), 4), squeeze=False)
    for ax, loop in zip(axes[0], loops):
        w_n = loop.spec.omega_n
        # Down to a decade below the slowest plant root, so interpolation bumps there show.
        roots = np.abs(np.concatenate([loop.plant.poles, loop.plant.zeros]))
        low = min(w_n * 1e-4, 0.1 * np.min(roots[roots > 0], initial=w_n))
        w = np.logspace(np.log10(low), np.log10(w_n) + 3, 1000)
        for name, G in (("T", loop.T), ("S", loop.S), ("Y", loop.Y)):
            ax.semilogx(w / (2 * np.pi), 20 * np.log10(np.abs(G(1j * w)) + 1e-300), label=name)
        ax.axvline(w_n / (2 * np.pi), color="0.6", lw=0.8, ls=":")
        ax.set_title(f"{cascade.actuator} {set_name}: {loop.spec.name} loop "
                     f"({w_n / (2 * np.pi):g} Hz)")
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("magnitude [dB]")
        ax.grid(True, which="both", lw=0.3)
        ax.legend()
    fig.tight_layout()
    path = directory / f"bode_{cascade.actuator}_{set_name}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_bode_figures(directory: Path | str = "results") -> list[Path]:
    """Figure 6 for every actuator and every Table 1 set, in ``directory``; returns the paths."""
    return [bode_magnitudes(design(a, parameter_set(a, name)), name, directory)
            for a in ACTUATORS for name in PARAMETER_SETS]
