"""Figures of the stops over time: vehicle and wheel speed, slip, clamp force and energy, ABS off and on."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from orchestrator import ACTUATORS  # noqa: E402
from orchestrator.physics.parameters import parameters  # noqa: E402
from orchestrator.control.slip import slip_target  # noqa: E402
from orchestrator.loop.stop_metrics import column  # noqa: E402

R_EFF = parameters("Vehicle")["R_eff"].value


def stop_figure(without: Mapping[str, pd.DataFrame], with_abs: Mapping[str, pd.DataFrame], road: str,
                path: Path) -> Path:
    """One column per actuator; rows: v and omega R_eff [m/s], slip [1], F_cl and F_driver [kN],
    E_usage [J]; ABS off in grey, on in colour. Written to ``path`` (PNG)."""
    actuators = [a for a in ACTUATORS if a in without or a in with_abs]
    fig, axes = plt.subplots(4, len(actuators), figsize=(4.2 * len(actuators), 9.5), sharex="col", squeeze=False)
    target = slip_target(road)
    for j, actuator in enumerate(actuators):
        for frame, style, label in ((without.get(actuator), dict(color="0.55", lw=1.2), "ABS off"),
                                    (with_abs.get(actuator), dict(color="C0", lw=1.2), "ABS on")):
            if frame is None:
                continue
            t = column(frame, "time")
            ax = axes[:, j]
            ax[0].plot(t, column(frame, "v"), **style, label=f"v, {label}")
            ax[0].plot(t, column(frame, "omega") * R_EFF, **style, ls="--", label=f"omega R, {label}")
            ax[1].plot(t, column(frame, "slip"), **style, label=label)
            ax[2].plot(t, column(frame, "F_cl") / 1e3, **style, label=f"F_cl, {label}")
            ax[3].plot(t, column(frame, "E_usage"), **style, label=label)
        driver = (with_abs.get(actuator) if actuator in with_abs else without.get(actuator))
        if driver is not None:
            axes[2, j].plot(column(driver, "time"), column(driver, "F_driver") / 1e3, color="k", lw=0.8, ls=":",
                            label="F_driver")
        axes[1, j].axhline(target, color="C3", lw=0.8, ls=":", label=f"target {target:.3f}")
        axes[0, j].set_title(f"{actuator} on {road.replace('_', ' ')}")
        axes[3, j].set_xlabel("time [s]")
    for i, label in enumerate(("speed [m/s]", "slip [1]", "clamp force [kN]", "actuator energy [J]")):
        axes[i, 0].set_ylabel(label)
        for ax in axes[i]:
            ax.grid(True, lw=0.3)
    for ax in axes[:, -1]:
        ax.legend(fontsize=7, loc="best")
    axes[1, 0].set_ylim(-0.02, 1.05)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
