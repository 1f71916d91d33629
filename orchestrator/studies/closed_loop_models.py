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
ramp (``make closed-loops`` on 2026-12-22, results/closed_loop_models.csv), per actuator:

- E_usage, relative: EMB 2.3e-5, EWB 1.9e-4, EHB 6.9e-5. Integration error: for the EWB's paper_tf step
  the energy over the first 50 ms differs by 1.8e-4 with CVODE's relative tolerance 1e-6 (the FMU's
  default), 3.6e-6 with 1e-8 and 3.6e-8 with 1e-10;
- peak power, relative: EMB 2.1e-5, EHB 7.8e-7, EWB 5.3e-3. The EWB's is its paper_tf step, whose peak is a
  one-sample spike at t = 0.37045 s, at the force's overshoot (10086 N), where the power swings from
  +139 W to -44 W: at relative tolerance 1e-6 CVODE puts it one sample later (0.3705 s, 138.4 W against
  fastloop's 139.2 W), at 1e-8 on the same sample (139.14 W, 1.7e-4). The only sampled-data difference:
  a sharp event lands on a neighbouring sample;
- settling time [s]: EMB 5e-5 (one sample), EWB 1e-4 (two), EHB 0 (tolerance: one sample, the metric's
  resolution);
- overshoot [percentage points]: EMB 2.9e-4, EWB 3.3e-3, EHB 0 (tolerance 1e-3).

``ssp_runs`` runs every archive of ``make ssp`` in libcosim and compares F_cl and E_usage with
``fmu_loop.run``'s (largest difference as a fraction of the peak) within ``ssp.JACOBI_TOLERANCE``, the
tolerance tests/test_fmu_loop.py states for libcosim's one-sample Jacobi lag. Measured (2026-12-22,
results/ssp_runs.csv; F_cl / E_usage as fractions of peak): EHB at most 9.6e-4 / 5.7e-4, EMB 1.1e-6 / 1.7e-6,
EWB initial and paper_nl 2.8e-5 / 4.8e-5, all within; the EWB's paper_tf step 1.8e-3 / 4.4e-2 and ramp
2.9e-4 / 5.2e-3 are outside. There the lag moves the sharp power spike at the force's overshoot
(t = 0.37 s, +139 W to -44 W within a few samples) by a sample: E_usage differs by 0.069 J at t = 0.3708 s,
by 0.003 J (0.2 %) at 2 s. The tolerance is not widened for it: the Jacobi exchange of a co-simulation
master changes that design's result by more than the lag changes the others', and ``make closed-loops``
says so (exit status 1, naming the archives).
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from dataclasses import asdict
from pathlib import Path

import pandas as pd

from orchestrator import ACTUATORS
import numpy as np

from orchestrator.fmi import ssp
from orchestrator.fmi.controllers import CONTROLLER_FMUS
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.loop import closed_loop_fmu, fastloop, fmu_loop
from orchestrator.loop.metrics import Metrics, metrics
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set
from orchestrator.physics.scenarios import SCENARIOS

SAMPLE = 5e-5
"""One control sample [s]."""
TOLERANCES = {
    "EMB": {"E_usage_J": 2.5e-4, "max_power_W": 2.5e-4, "settling_time_s": 10 * SAMPLE, "overshoot_pct": 3e-3},
    "EWB": {"E_usage_J": 2e-3, "max_power_W": 5e-2, "settling_time_s": 20 * SAMPLE, "overshoot_pct": 3.5e-2},
    "EHB": {"E_usage_J": 7e-4, "max_power_W": 1e-5, "settling_time_s": SAMPLE, "overshoot_pct": 1e-3},
}
"""Largest allowed difference of the Modelica closed loop from fastloop.run, per actuator and metric: E_usage
and peak power relative, settling time in seconds, overshoot in percentage points (ten times the measured,
see above; where 0 was measured, one sample and 1e-3 percentage points)."""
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


def fmpy_default_runs(actuators=ACTUATORS, fmu_directory: Path = FMU_DIRECTORY) -> pd.DataFrame:
    """Each closed-loop FMU run as a user runs it, ``simulate_fmu(fmu)`` with FMPy's defaults (Co-Simulation,
    the FMU's default experiment: Table 1's initial set and the 10 kN step; FMPy keeps at most 1000 outputs),
    its energy against ``fastloop.run``'s within TOLERANCES."""
    from fmpy import simulate_fmu

    rows = []
    for actuator in actuators:
        result = simulate_fmu(str(fmu_directory / f"{closed_loop_fmu.CLOSED_LOOP_FMUS[actuator]}.fmu"))
        energy = float(result["E_usage"][-1])
        compiled = fastloop.run(actuator, parameter_set(actuator, "initial"), SCENARIOS["step"]).frame
        expected = float(compiled["E_usage [J]"].iloc[-1])
        gap = difference("E_usage_J", energy, expected)
        rows.append({"actuator": actuator, "fmpy_default_E_usage_J": energy, "fastloop_E_usage_J": expected,
                     "difference_E_usage_J": gap, "outputs": len(result),
                     "within_E_usage_J": gap <= TOLERANCES[actuator]["E_usage_J"]})
        print(f"{actuator} FMPy defaults ({len(result)} outputs): E_usage {energy:.6g} J vs fastloop {expected:.6g} J "
              f"(relative {gap:.2e})", flush=True)
    return pd.DataFrame(rows)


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


def fmu_check(tool: Path, fmu: Path) -> tuple[int, int]:
    """(warnings, errors) that the FMI compliance checker ``tool`` (fmuCheck) reports for ``fmu``: its XML,
    a Model Exchange and a Co-Simulation run."""
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory() as directory:
        log = Path(directory) / "fmuCheck.log"
        subprocess.run([str(tool), "-o", str(Path(directory) / "out.csv"), "-e", str(log), str(fmu)],
                       check=False, capture_output=True, timeout=600)
        text = log.read_text() if log.is_file() else ""
    counts = [re.search(rf"(\d+) {kind}\(s\)", text) for kind in ("Warning", "Error")]
    if not all(counts):
        raise RuntimeError(f"{tool} gave no summary for {fmu}:\n{text[-2000:]}")
    return int(counts[0][1]), int(counts[1][1])


def main(argv: list[str] | None = None) -> int:
    """`make closed-loops`: the table into results/closed_loop_models.csv; exit 1 when a metric is outside."""
    parser = argparse.ArgumentParser(prog="python -m orchestrator.studies.closed_loop_models",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("--output", type=Path, default=Path("results") / "closed_loop_models.csv")
    parser.add_argument("--fmus", type=Path, default=FMU_DIRECTORY, help="the directory of make fmus")
    parser.add_argument("--ssp", type=Path, help="also run the archives of make ssp in this directory in libcosim")
    parser.add_argument("--fmucheck", type=Path, help="an FMI compliance checker (fmuCheck) to run on the "
                                                      "closed-loop and controller FMUs: 0 warnings, 0 errors")
    args = parser.parse_args(argv)
    if args.fmucheck is not None and not args.fmucheck.is_file():
        parser.error(f"--fmucheck {args.fmucheck}: no such program")
    if args.output.suffix != ".csv":
        parser.error(f"--output {args.output}: give a .csv file")
    if args.ssp is not None and not args.ssp.is_dir():
        parser.error(f"--ssp {args.ssp}: no such directory; `make ssp` writes results/ssp")
    args.output.parent.mkdir(parents=True, exist_ok=True)
    table = compare_all(fmu_directory=args.fmus)
    table.to_csv(args.output, index=False)
    problems = failures(table)
    print(f"wrote {args.output}: {len(table)} runs")
    defaults = fmpy_default_runs(fmu_directory=args.fmus)
    defaults.to_csv(args.output.with_name("fmpy_defaults.csv"), index=False)
    problems += [f"{r['actuator']} FMPy default run: E_usage {r['fmpy_default_E_usage_J']:.6g} J, fastloop "
                 f"{r['fastloop_E_usage_J']:.6g} J" for _, r in defaults.iterrows() if not r["within_E_usage_J"]]
    if args.ssp is not None:
        runs = ssp_runs(args.ssp, fmu_directory=args.fmus)
        runs_csv = args.output.with_name("ssp_runs.csv")
        runs.to_csv(runs_csv, index=False)
        problems += ssp_failures(runs)
        print(f"wrote {runs_csv}: {len(runs)} libcosim runs")
    if args.fmucheck is not None:
        for name in [*closed_loop_fmu.CLOSED_LOOP_FMUS.values(), *CONTROLLER_FMUS.values()]:
            warnings, errors = fmu_check(args.fmucheck, args.fmus / f"{name}.fmu")
            print(f"{name}.fmu: fmuCheck {warnings} warning(s), {errors} error(s)")
            problems += [f"{name}.fmu: fmuCheck {warnings} warning(s), {errors} error(s)"] if warnings or errors else []
    for problem in problems:
        print(f"outside the tolerance: {problem}", file=sys.stderr)
    print(f"{len(problems)} result(s) outside the tolerance")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
