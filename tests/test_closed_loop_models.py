"""BrakeByWire.ClosedLoop and its FMUs: the records are current, the closed loop computes what the compiled
loop computes, the controller FMUs carry the designed coefficients, the guide is current and its FMPy
example runs, and bad input is refused naming what is wrong.

The FMUs are those of `make fmus` in fmus/ (`make test` builds them first): the closed-loop FMUs are not
among the targets the other tests build in their session directory, and building them there would cost
a minute. The full comparison (every actuator, set and scenario, and every SSP in libcosim) is
`make closed-loops` (orchestrator.studies.closed_loop_models, with the measured figures); here one case
per claim, the guide's own example.
"""
from __future__ import annotations

import re
import zipfile

import numpy as np
import pandas as pd
import pytest
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssv

from orchestrator.fmi import build, guide, records, ssp
from orchestrator.fmi.build import CLOSED_LOOP_TARGETS, CONTROLLER_TARGETS
from orchestrator.fmi.controllers import CONTROLLER_FMUS, controller_parameters
from orchestrator.fmi.plant import FMU_DIRECTORY
from orchestrator.loop import closed_loop_fmu, fastloop
from orchestrator.loop.metrics import metrics
from orchestrator.physics.parameters import PARAMETER_SETS, parameter_set
from orchestrator.physics.scenarios import SCENARIOS
from orchestrator.studies.closed_loop_models import TOLERANCES, failures, row

pytestmark = pytest.mark.skipif(not (FMU_DIRECTORY / "EMBClosedLoop.fmu").is_file(),
                                reason="fmus/EMBClosedLoop.fmu is missing: run `make fmus` (make test does)")


def test_committed_records_are_what_the_python_design_writes():
    """A change of the design, the parameters (e.g. a default of parameters.py) or the generator shows here:
    run `make records` and commit the result."""
    directory = records.CLOSED_LOOP_DIRECTORY
    stale = []
    for relative, text in records.generated_files().items():
        path = directory / relative
        committed = path.read_text() if path.is_file() else None
        if relative == "Designs/package.order" and committed is not None:   # our optimized sets may follow
            table1 = {f"{a}{records.SET_CLASS_SUFFIX[s]}" for a in ("EHB", "EMB", "EWB") for s in PARAMETER_SETS}
            committed = "".join(f"{line}\n" for line in committed.split() if line in table1)
        if committed != text:
            stale.append(relative)
    assert not stale, f"not current (run `make records`): {stale}"


def test_guide_tables_are_current():
    text = guide.GUIDE.read_text()
    assert guide.updated_guide(text) == text, "docs/using-the-fmus.md's FMU tables are not current: run `make guide`"


def test_the_guides_fmpy_example_runs_and_matches_the_compiled_loop(tmp_path, monkeypatch):
    """The guide's example, run as written from a checkout with fmus/ and results/ssp/: its step run in
    FMPy's Co-Simulation with the default settings (FMPy caps the outputs at 1000: one every 3.2 ms, the
    controller still samples at 20 kHz inside the FMU) gives fastloop.run's energy within the tolerance of
    make closed-loops."""
    (code,) = re.findall(r"```python\n(from fmpy.*?)```", guide.GUIDE.read_text(), re.DOTALL)
    root = tmp_path / "checkout"
    (root / "results" / "ssp").mkdir(parents=True)
    (root / "fmus").symlink_to(FMU_DIRECTORY.resolve())
    ssp.write_parameter_files("EMB", "paper_nl", root / "results" / "ssp")
    monkeypatch.chdir(root)
    namespace: dict = {}
    exec(compile(code, "docs/using-the-fmus.md", "exec"), namespace)
    step = namespace["step"]
    assert len(step) == 626 and step["time"][-1] == pytest.approx(2.0)
    compiled = fastloop.run("EMB", parameter_set("EMB", "initial"), SCENARIOS["step"]).frame
    energy = compiled["E_usage [J]"].iloc[-1]
    assert abs(namespace["energy"] - energy) / energy < TOLERANCES["EMB"]["E_usage_J"], (namespace["energy"], energy)
    assert namespace["ramp"]["F_ref"][-1] == pytest.approx(10e3) and namespace["ramp"]["F_ref"][100] < 10e3
    paper_nl = fastloop.run("EMB", parameter_set("EMB", "paper_nl"), SCENARIOS["step"]).frame
    optimum = namespace["optimum"]
    assert optimum["time"][-1] == pytest.approx(0.5)
    expected = np.interp(optimum["time"], paper_nl["time [s]"], paper_nl["E_usage [J]"])
    assert np.max(np.abs(optimum["E_usage"] - expected)) < 1e-3 * paper_nl["E_usage [J]"].iloc[-1], \
        "the paper_nl parameter file selects that set's design"


def test_the_closed_loop_fmu_gives_the_compiled_loops_metrics():
    """One case of make closed-loops (EHB, initial set, step; one output per control sample): energy, peak
    power, settling time and overshoot within its tolerances."""
    params = parameter_set("EHB", "initial")
    modelica = metrics(closed_loop_fmu.run("EHB", params, SCENARIOS["step"]))
    compiled = metrics(fastloop.run("EHB", params, SCENARIOS["step"]))
    assert not failures(pd.DataFrame([row("EHB", "initial", "step", modelica, compiled)]))


def test_a_metric_outside_its_tolerance_is_named():
    good = metrics(fastloop.run("EHB", parameter_set("EHB", "initial"), SCENARIOS["step"]))
    bad = type(good)(**{**good.__dict__, "E_usage_J": good.E_usage_J * (1 + 2 * TOLERANCES["EHB"]["E_usage_J"])})
    (problem,) = failures(pd.DataFrame([row("EHB", "initial", "step", bad, good)]))
    assert problem.startswith("EHB initial step E_usage_J")


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_controller_fmus_default_to_the_designed_coefficients(actuator):
    """What `make fmus` hands a user: the initial set's design, not zeros."""
    fmu = FMU_DIRECTORY / f"{CONTROLLER_FMUS[actuator]}.fmu"
    defaults = {v.name: v.start for v in read_model_description(str(fmu)).modelVariables if v.causality == "parameter"}
    designed = controller_parameters(actuator, parameter_set(actuator, "initial"))
    for name, value in designed.items():
        start = defaults[name]
        assert (float(start == "true") if isinstance(start, str) and start in ("true", "false") else float(start)) \
            == pytest.approx(value, rel=1e-15, abs=0), (actuator, name)
    assert any(v != 0 for n, v in designed.items() if n.startswith("A_force"))


def test_parameter_files_carry_each_sets_design(tmp_path):
    paths = ssp.write_parameter_files("EWB", "paper_tf", tmp_path)
    assert [p.name for p in paths] == ["EWB_paper_tf_controller.ssv", "EWB_paper_tf_closed_loop.ssv"]
    controller = {p.name: p.value for p in read_ssv(str(paths[0])).parameters}
    designed = controller_parameters("EWB", parameter_set("EWB", "paper_tf"))
    assert controller.pop("compensate_friction") == "true" and designed.pop("compensate_friction") == 1.0
    assert {name: float(value) for name, value in controller.items()} == designed
    closed_loop = {p.name: p.value for p in read_ssv(str(paths[1])).parameters}
    assert float(closed_loop["design.alpha"]) == parameter_set("EWB", "paper_tf")["alpha"]


def test_every_closed_loop_and_controller_fmu_holds_both_platforms_its_sources_and_both_interfaces():
    for target in CLOSED_LOOP_TARGETS + CONTROLLER_TARGETS:
        fmu = FMU_DIRECTORY / f"{target.name}.fmu"
        with zipfile.ZipFile(fmu) as archive:
            members = set(archive.namelist())
        assert {f"binaries/linux64/{target.name}.so", f"binaries/win64/{target.name}.dll",
                f"sources/{target.name}.c", "sources/CMakeLists.txt"} <= members, target.name
        description = read_model_description(str(fmu))
        assert description.modelName == target.class_name
        assert description.modelExchange is not None and description.coSimulation is not None, target.name
    experiment = read_model_description(str(FMU_DIRECTORY / "EHBClosedLoop.fmu")).defaultExperiment
    assert (experiment.stopTime, experiment.stepSize) == ("2", "5e-05") or \
        (float(experiment.stopTime), float(experiment.stepSize)) == (2.0, 5e-5)


# ---------------------------------------------------------------------------------------------- bad input
def test_a_record_whose_matrix_disagrees_with_the_controller_order_is_refused():
    values = records.design_values("EMB", parameter_set("EMB", "initial"), "initial")
    values["A_speed"] = np.zeros((11, 11))
    with pytest.raises(ValueError, match=r"record EMBInitial: A_speed has shape \(11, 11\).*\(12, 12\)"):
        records.set_record("EMB", "initial", values)


def test_an_unknown_set_is_refused_naming_the_sets(tmp_path):
    with pytest.raises(ValueError, match="unknown set.*'paper_xx'.*initial, paper_tf, paper_nl"):
        ssp.write_all(tmp_path, sets=["paper_xx"])
    with pytest.raises(ValueError, match="unknown parameter set 'fastest'"):
        records.set_record("EHB", "fastest", {})
    with pytest.raises(ValueError, match="unknown parameter set 'fastest'"):
        parameter_set("EHB", "fastest")


def test_a_set_outside_the_physical_domains_is_refused_before_the_fmu_runs():
    with pytest.raises(ValueError, match=r"EMB set 'mine': EMB.K_t = -0.1 N.m/A is not physical"):
        closed_loop_fmu.run("EMB", {"K_t": -0.1}, SCENARIOS["step"], set_name="mine")
    with pytest.raises(ValueError, match=r"EWB set 'ours_tf': EWB.alpha = 2 rad is not physical"):
        records.design_values("EWB", {"alpha": 2.0}, "ours_tf")


def test_an_optimization_table_without_our_sets_is_refused(tmp_path):
    table = tmp_path / "table1.csv"
    table.write_text("actuator,parameter,ours_tf\nEMB,K_t,0.1\n")
    with pytest.raises(ValueError, match=r"columns \['ours_nl'\] missing"):
        records.optimized_sets(table)
    with pytest.raises(FileNotFoundError, match="make optimize"):
        records.optimized_sets(tmp_path / "none.csv")


def test_a_hand_edited_record_of_the_wrong_order_is_refused_before_make_fmus_compiles(tmp_path):
    """The compiler would say only 'expression shape mismatch'; make fmus names the record and the field."""
    assert records.record_problems() == []
    library = tmp_path / "BrakeByWire"
    (library / "ClosedLoop" / "Designs").mkdir(parents=True)
    (library / "package.mo").write_text("package BrakeByWire\nend BrakeByWire;\n")
    committed = records.CLOSED_LOOP_DIRECTORY / "Designs" / "EHBInitial.mo"
    name, actuator, values = records.read_record(committed)
    assert (name, actuator, values["A_force"].shape, values["deadband"]) == ("EHBInitial", "EHB", (4, 4), 100.0)
    text = committed.read_text()
    rows = re.search(r"A_force=(\{\{.*\}\}),", text)[1]
    smaller = records.literal(np.asarray(values["A_force"])[:3, :3])
    (library / "ClosedLoop" / "Designs" / "EHBInitial.mo").write_text(text.replace(rows, smaller))
    (problem,) = records.record_problems(library / "ClosedLoop")
    assert "record EHBInitial: A_force has shape (3, 3)" in problem and "(4, 4)" in problem
    assert build.main(["--library", str(library), "--output", str(tmp_path / "fmus"),
                       "EHBClosedLoop=BrakeByWire.ClosedLoop.EHBClosedLoop"]) == 1
    assert not (tmp_path / "fmus").exists()


def test_our_optimized_sets_become_records(tmp_path):
    table = tmp_path / "table1.csv"
    table.write_text("actuator,parameter,ours_tf,ours_nl\nEMB,K_t,0.1,0.2\nEMB,J_m,1e-4,2e-4\n")
    sets = records.optimized_sets(table)
    assert sets["EMB"]["ours_nl"] == parameter_set("EMB", "initial") | {"K_t": 0.2, "J_m": 2e-4}
    text = records.set_record("EMB", "ours_nl", records.design_values("EMB", sets["EMB"]["ours_nl"], "ours_nl"))
    assert "record EMBOursNL " in text and "    K_t=0.2,\n" in text and "    J_m=0.0002,\n" in text


@pytest.mark.parametrize("actuator", ["EHB", "EMB", "EWB"])
def test_every_design_field_reaches_the_plant_or_the_controller(actuator):
    """A field the closed loop does not pass on would leave that value at the plant's or block's default
    whatever the set (a new parameter in parameters.py or the controller needs its binding here too)."""
    text = (records.CLOSED_LOOP_DIRECTORY / f"{actuator}ClosedLoop.mo").read_text()
    unbound = [f.name for f in records.record_fields(actuator) if f"{f.name}=design.{f.name}" not in text]
    assert not unbound, f"ClosedLoop.{actuator}ClosedLoop does not pass on design.{unbound}"
