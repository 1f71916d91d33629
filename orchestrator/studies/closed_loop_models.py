"""`make closed-loops`: the Modelica closed loops against the compiled loop, and the SSP archives in
libcosim against the all-FMU loop, for every set and scenario.

Each closed-loop FMU of ``make fmus`` (``BrakeByWire.ClosedLoop.<actuator>ClosedLoop``, run in FMPy's
Co-Simulation with one communication point per control sample: ``closed_loop_fmu.run``) and
``fastloop.run`` compute the same loop: the same sampled controllers, the same plant equations, the
same hold of the measurements over each sample. They differ in the plant's integrator: CVODE (BDF,
relative tolerance 1e-6, restarted at every sample) in the FMU, the SDIRK3 of ``physics/stiff.py`` in
the kernel. Their metrics differ by that alone (no sample instant or event order differs: the
models' holds and controllers tick at the same instants and read the same left limits).

``TOLERANCES`` are ten times the largest differences measured over Table 1's three sets, step and
ramp (``make closed-loops`` on 2026-12-22; results/closed_loop_models.csv), per actuator:

- E_usage, relative: EMB 2.3e-5, EWB 1.9e-4, EHB 6.9e-5;
- peak power, relative: EMB 2.1e-5, EWB 5.3e-3 (paper_tf step: the peak is the current spike at the
  wedge's first contact, where the two integrators place the contact within the sample differently),
  EHB 7.8e-7;
- settling time [s]: at most one sample (5e-5 s) for every actuator (EMB paper_nl step, EWB paper_tf);
- overshoot [percentage points]: EMB 3e-4, EWB 3.4e-3, EHB 0.

``ssp_runs`` runs every archive of ``make ssp`` in libcosim and compares F_cl and E_usage with
``fmu_loop.run``'s (largest difference as a fraction of the peak) within ``ssp.JACOBI_TOLERANCE``, the
tolerance tests/test_fmu_loop.py states for libcosim's one-sample Jacobi lag.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import asdict
from pathlib import Path

import pandas as pd

from orchestrator import ACTUATORS
import numpy as np

from orchestrator.fmi import ssp
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.loop import closed_loop_fmu, fastloop, fmu_loop
from orchestrator.loop.metrics import Metrics, metrics
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set
from orchestrator.physics.scenarios import SCENARIOS

SAMPLE = 5e-5
"""One control sample [s]."""
TOLERANCES = {
    "EMB": {"E_usage_J": 2.5e-4, "max_power_W": 2.5e-4, "settling_time_s": 10 * SAMPLE, "overshoot_pct": 3e-3},
    "EWB": {"E_usage_J": 2e-3, "max_power_W": 5e-2, "settling_time_s": 10 * SAMPLE, "overshoot_pct": 3.5e-2},
    "EHB": {"E_usage_J": 7e-4, "max_power_W": 1e-5, "settling_time_s": 10 * SAMPLE, "overshoot_pct": 1e-3},
}
"""Largest allowed difference of the Modelica closed loop from fastloop.run, per actuator and metric: E_usage
and peak power relative, settling time in seconds, overshoot in percentage points (ten times the measured,
see above; the overshoot's floor is 1e-3 where 0 was measured)."""
RELATIVE = ("E_usage_J", "max_power_W")
METRICS = ("E_usage_J", "max_power_W", "settling_time_s", "overshoot_pct")


def difference(name: str, modelica: float, compiled: float) -> float:
    """|modelica - compiled|, relative for E_usage and peak power; 0 when both are inf (never settled)."""
    if math.isinf(modelica) or math.isinf(compiled):
        return 0.0 if modelica == compiled else math.inf
    gap = abs(modelica - compiled)
    return gap / abs(compiled) if name in RELATIVE else gap


def compare(actuator: str, set_name: str, scenario: str, fmu_directory: Path = FMU_DIRECTORY) -> dict:
    """One row: both loops' metrics, their differences and whether each is within TOLERANCES."""
    params = parameter_set(actuator, set_name)
    modelica = metrics(closed_loop_fmu.run(actuator, params, SCENARIOS[scenario], fmu_directory=fmu_directory,
                                           set_name=set_name))
    compiled = metrics(fastloop.run(actuator, params, SCENARIOS[scenario]))
    return row(actuator, set_name, scenario, modelica, compiled)


def row(actuator: str, set_name: str, scenario: str, modelica: Metrics, compiled: Metrics) -> dict:
    """The comparison of two runs' metrics as a table row."""
    out = {"actuator": actuator, "set": set_name, "scenario": scenario}
    m, c = asdict(modelica), asdict(compiled)
    for name in METRICS:
        gap = difference(name, m[name], c[name])
        out |= {f"modelica_{name}": m[name], f"fastloop_{name}": c[name], f"difference_{name}": gap,
                f"within_{name}": gap <= TOLERANCES[actuator][name]}
    return out


def compare_all(actuators=ACTUATORS, sets=PARAMETER_SETS, scenarios=tuple(SCENARIOS),
                fmu_directory: Path = FMU_DIRECTORY) -> pd.DataFrame:
    """``compare`` for every actuator, set and scenario, printing each row as it is done."""
    rows = []
    for actuator in actuators:
        for set_name in sets:
            for scenario in scenarios:
                rows.append(compare(actuator, set_name, scenario, fmu_directory))
                r = rows[-1]
                print(f"{actuator} {set_name:8} {scenario}: " + "; ".join(
                    f"{name} {r[f'modelica_{name}']:.6g} vs {r[f'fastloop_{name}']:.6g}"
                    f"{'' if r[f'within_{name}'] else ' OUTSIDE'}" for name in METRICS), flush=True)
    return pd.DataFrame(rows)


def failures(table: pd.DataFrame) -> list[str]:
    """Each metric outside its tolerance, named."""
    return [f"{r['actuator']} {r['set']} {r['scenario']} {name}: Modelica {r[f'modelica_{name}']:.6g}, fastloop "
            f"{r[f'fastloop_{name}']:.6g} (difference {r[f'difference_{name}']:.3g}, tolerance "
            f"{TOLERANCES[r['actuator']][name]:.3g})"
            for _, r in table.iterrows() for name in METRICS if not r[f"within_{name}"]]


def ssp_runs(directory: Path = ssp.SSP_DIRECTORY, actuators=ACTUATORS, sets=PARAMETER_SETS,
             scenarios=tuple(SCENARIOS), fmu_directory: Path = FMU_DIRECTORY) -> pd.DataFrame:
    """Each ``<actuator>_<set>_<scenario>.ssp`` under ``directory`` in libcosim against ``fmu_loop.run``."""
    rows = []
    for actuator in actuators:
        for set_name in sets:
            for scenario in scenarios:
                archive = Path(directory) / f"{actuator}_{set_name}_{scenario}.ssp"
                if not archive.is_file():
                    raise FileNotFoundError(f"{archive}: no such archive; `make ssp` writes it")
                duration = SCENARIOS[scenario].duration
                cosim = ssp.run_libcosim(archive, actuator, duration)
                reference = fmu_loop.run(actuator, parameter_set(actuator, set_name), SCENARIOS[scenario],
                                         fmu_directory=fmu_directory).frame
                r = {"actuator": actuator, "set": set_name, "scenario": scenario}
                for signal in ("F_cl [N]", "E_usage [J]"):
                    values, expected = cosim[signal].to_numpy(), reference[signal].to_numpy()[:len(cosim)]
                    gap = float(np.max(np.abs(values - expected)) / np.max(np.abs(expected)))
                    name = signal.split(" ")[0]
                    r |= {f"{name}_deviation_of_peak": gap, f"within_{name}": gap < ssp.JACOBI_TOLERANCE[actuator]}
                r["libcosim_E_usage_J"] = float(cosim["E_usage [J]"].iloc[-1])
                r["fmu_loop_E_usage_J"] = float(reference["E_usage [J]"].iloc[-1])
                rows.append(r)
                print(f"{archive.name}: F_cl {r['F_cl_deviation_of_peak']:.2e}, E_usage "
                      f"{r['E_usage_deviation_of_peak']:.2e} of peak (tolerance {ssp.JACOBI_TOLERANCE[actuator]:g})",
                      flush=True)
    return pd.DataFrame(rows)


def ssp_failures(table: pd.DataFrame) -> list[str]:
    """Each libcosim run outside the Jacobi-lag tolerance, named."""
    return [f"{r['actuator']}_{r['set']}_{r['scenario']}.ssp {name}: {r[f'{name}_deviation_of_peak']:.3g} of peak "
            f"(tolerance {ssp.JACOBI_TOLERANCE[r['actuator']]:g})"
            for _, r in table.iterrows() for name in ("F_cl", "E_usage") if not r[f"within_{name}"]]


def main(argv: list[str] | None = None) -> int:
    """`make closed-loops`: the table into results/closed_loop_models.csv; exit 1 when a metric is outside."""
    parser = argparse.ArgumentParser(prog="python -m orchestrator.studies.closed_loop_models",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("--output", type=Path, default=Path("results") / "closed_loop_models.csv")
    parser.add_argument("--fmus", type=Path, default=FMU_DIRECTORY, help="the directory of make fmus")
    parser.add_argument("--ssp", type=Path, help="also run the archives of make ssp in this directory in libcosim")
    args = parser.parse_args(argv)
    if args.output.suffix != ".csv":
        parser.error(f"--output {args.output}: give a .csv file")
    if args.ssp is not None and not args.ssp.is_dir():
        parser.error(f"--ssp {args.ssp}: no such directory; `make ssp` writes results/ssp")
    args.output.parent.mkdir(parents=True, exist_ok=True)
    table = compare_all(fmu_directory=args.fmus)
    table.to_csv(args.output, index=False)
    problems = failures(table)
    print(f"wrote {args.output}: {len(table)} runs")
    if args.ssp is not None:
        runs = ssp_runs(args.ssp, fmu_directory=args.fmus)
        runs_csv = args.output.with_name("ssp_runs.csv")
        runs.to_csv(runs_csv, index=False)
        problems += ssp_failures(runs)
        print(f"wrote {runs_csv}: {len(runs)} libcosim runs")
    for problem in problems:
        print(f"outside the tolerance: {problem}", file=sys.stderr)
    print(f"{len(problems)} result(s) outside the tolerance")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
