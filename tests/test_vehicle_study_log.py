"""`make vehicle` resumes from its log: a second run computes nothing and ends the same, a log of
other code is refused saying how to start afresh, a kept stop of other parameter values is computed
again, and a stop that did not end reads back as it was written."""

from __future__ import annotations

import json
import math

import pytest

from orchestrator.physics.parameters import parameter_set
from orchestrator.physics.stop import Stop
from orchestrator.studies.optimization.log import LogMismatch, LogRecordWarning
from orchestrator.studies.vehicle import study
from orchestrator.studies.vehicle.cases import Case

SHORT = [Case("abs", a, "paper_nl", parameter_set(a, "paper_nl"), Stop(v_start=1.0, slip_control=on))
         for a, on in (("EMB", False), ("EWB", True))]
"""Two stops from 1 m/s: a fraction of a second each."""
CODE = "0123456789abcdef"


def run(tmp_path, cases=SHORT, code=CODE):
    return study.run_cases(cases, tmp_path, code=code, workers=1, progress=False)


@pytest.fixture(scope="module")
def first(tmp_path_factory):
    folder = tmp_path_factory.mktemp("vehicle")
    return folder, run(folder)


def test_a_second_run_computes_nothing_and_returns_the_same_records(first, monkeypatch):
    folder, records = first
    log = folder / "vehicle" / study.LOG_NAME
    before = log.read_bytes()
    monkeypatch.setattr(study, "worker_pool", lambda workers: pytest.fail("a kept stop was computed again"))
    assert run(folder) == records
    assert log.read_bytes() == before
    header = json.loads(before.splitlines()[0])["header"]
    assert header == study.log_header(study.fast_runner, CODE)


def test_a_log_of_other_code_is_refused_saying_how_to_start_afresh(first):
    folder, _ = first
    with pytest.raises(LogMismatch, match="fingerprint.*to start afresh, move or delete"):
        run(folder, code="fedcba9876543210")


def test_a_log_without_header_is_refused(tmp_path):
    store = tmp_path / "vehicle"
    store.mkdir()
    (store / study.LOG_NAME).write_text(json.dumps({"key": SHORT[0].key, "code": CODE}) + "\n")
    with pytest.raises(LogMismatch, match="no header"):
        run(tmp_path)


def test_a_kept_stop_of_other_parameter_values_is_computed_again(first, tmp_path):
    folder, records = first
    (tmp_path / "vehicle").mkdir()
    for name in (study.LOG_NAME, "frames"):
        source = folder / "vehicle" / name
        target = tmp_path / "vehicle" / name
        if source.is_dir():
            target.mkdir()
            for frame in source.iterdir():
                (target / frame.name).write_bytes(frame.read_bytes())
        else:
            target.write_bytes(source.read_bytes())
    changed = Case("abs", "EMB", "paper_nl", {**SHORT[0].params, "R_m": 1.1 * SHORT[0].params["R_m"]},
                   SHORT[0].stop)
    again = run(tmp_path, [changed, SHORT[1]])
    assert again[1] == records[1]
    assert again[0]["wall_s"] != records[0]["wall_s"]
    assert study.StopLog(tmp_path / "vehicle" / study.LOG_NAME).get(changed.key)["params"] == dict(changed.params)


def test_a_stop_that_did_not_end_reads_back_with_its_nans(tmp_path):
    record = {"key": "k", "stopped": False, "stopping_distance": math.nan, "peak_power": math.inf, "status": "nan?"}
    study.StopLog(tmp_path / "log.jsonl", header={"h": 1}).append(record)
    back = study.StopLog(tmp_path / "log.jsonl", header={"h": 1}).get("k")
    assert math.isnan(back["stopping_distance"]) and back["peak_power"] == math.inf and back["status"] == "nan?"


def test_an_edited_record_is_not_trusted(tmp_path):
    log = tmp_path / "log.jsonl"
    study.StopLog(log, header={"h": 1}).append({"key": "k", "energy": 1.0})
    log.write_text(log.read_text().replace('"energy": 1.0', '"energy": 0.5'))
    with pytest.warns(LogRecordWarning, match="checksum"):
        assert study.StopLog(log, header={"h": 1}).get("k") is None
