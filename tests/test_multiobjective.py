"""The multi-objective search: a known front (ZDT1), the same front on every back end and from the same
seed, the same front after a kill and a resume, on a real actuator."""

from __future__ import annotations

import json

import numpy as np
import pytest

from orchestrator.studies.objectives import objective
from orchestrator.studies.optimization.log import EvaluationLog
from orchestrator.studies.optimization.multiobjective import (
    MOProblem, MOSettings, hypervolume, non_dominated, search)
from orchestrator.studies.optimization.space import ParameterSpace
from orchestrator.studies.optimize import search_space
from orchestrator.studies.pareto import pareto_problem, seeded_sets

import optimization_objectives as objectives
from runs import kill_when_logged, on_every_back_end

ZDT1_SPACE = ParameterSpace(tuple(f"x{i}" for i in range(1, objectives.ZDT1_VARIABLES + 1)),
                            (0.0,) * objectives.ZDT1_VARIABLES, (1.0,) * objectives.ZDT1_VARIABLES)
ZDT1_REFERENCE = (1.1, 1.1)
ZDT1_TRUE_HYPERVOLUME = 1.1 * 1.1 - 1 / 3
"""The box [0, 1.1]^2 less the area under f2 = 1 - sqrt(f1), f1 in [0, 1] (that area is 1/3)."""
SMALL = MOSettings(seed=3, pop_size=8, generations=2)
"""The actuator runs: 24 evaluations at most."""


def zdt1() -> MOProblem:
    return MOProblem("zdt1", ZDT1_SPACE, objectives.zdt1, ("f1", "f2"), ZDT1_REFERENCE)


def small_emb_problem():
    """The EMB's four-objective problem, seeded with Table 1's sets and, standing in for our two
    optima, the geometric middle of the box (the same point twice: the population holds it once)."""
    space = search_space("EMB")
    middle = {n: (lo * hi) ** 0.5 for n, lo, hi in zip(space.names, space.lower, space.upper)}
    return (pareto_problem("EMB", space, objective("nonlinear", "EMB")),
            seeded_sets("EMB", {"ours_tf": middle, "ours_nl": middle}, space))


def fingerprint(result):
    """What must repeat: every front design (key and metrics), in order, and the hypervolume history."""
    return [(r.key, r.metrics) for r in result.front], result.history


def test_non_dominated_and_hypervolume_on_hand_made_points():
    F = np.array([[1.0, 4.0], [2.0, 2.0], [4.0, 1.0], [3.0, 3.0], [2.0, 2.0], [5.0, 5.0]])
    assert non_dominated(F).tolist() == [True, True, True, False, True, False]
    # Against (5, 5): the union of [1,5]x[4,5], [2,5]x[2,5] and [4,5]x[1,5] = 4 + 9 + 1 = 14 - 0 overlap.
    assert hypervolume(F, (5.0, 5.0)) == pytest.approx(4 * 1 + 3 * 2 + 1 * 1)
    assert hypervolume(np.array([[6.0, 0.0]]), (5.0, 5.0)) == 0.0, "a point beyond the reference adds nothing"


def test_zdt1_front_reaches_the_true_hypervolume(tmp_path):
    """NSGA-II on ZDT1 (five variables), 16 x 101 evaluations through the logged machinery, ends
    within 1 % of the true front's hypervolume (measured: 0.57 % short, 0.8717 of 0.8767)."""
    result = search(zdt1(), tmp_path / "zdt1.jsonl", MOSettings(seed=1, pop_size=16, generations=100),
                    progress=False)
    assert result.history[-1]["hypervolume"] >= 0.99 * ZDT1_TRUE_HYPERVOLUME
    assert result.history[-1]["hypervolume"] <= ZDT1_TRUE_HYPERVOLUME
    hv = [h["hypervolume"] for h in result.history]
    assert hv == sorted(hv), "the archive's hypervolume never falls"
    f1 = np.array([r.metrics["f1"] for r in result.front])
    f2 = np.array([r.metrics["f2"] for r in result.front])
    assert np.max(f2 - (1 - np.sqrt(f1))) < 0.05, "the front lies on f2 = 1 - sqrt(f1) (measured 0.011)"
    assert len(EvaluationLog(tmp_path / "zdt1.jsonl")) == result.evaluations == result.new_evaluations


def test_same_seed_same_front_on_one_two_workers_and_dask(tmp_path):
    settings = MOSettings(seed=5, pop_size=8, generations=5)
    serial, two, dask = on_every_back_end(
        lambda name, **backend: search(zdt1(), tmp_path / f"{name}.jsonl", settings, progress=False, **backend))
    assert fingerprint(serial) == fingerprint(two) == fingerprint(dask)
    other = search(zdt1(), tmp_path / "other.jsonl", MOSettings(seed=6, pop_size=8, generations=5), progress=False)
    assert fingerprint(other) != fingerprint(serial), "another seed searches elsewhere"


@pytest.fixture(scope="module")
def emb_reference(tmp_path_factory):
    problem, seeded = small_emb_problem()
    log = tmp_path_factory.mktemp("emb") / "EMB_pareto.jsonl"
    return search(problem, log, SMALL, seeded=seeded, progress=False), log


def test_a_small_actuator_run_repeats_with_its_seed(emb_reference, tmp_path):
    reference, _ = emb_reference
    problem, seeded = small_emb_problem()
    again = search(problem, tmp_path / "EMB_pareto.jsonl", SMALL, seeded=seeded, progress=False)
    assert fingerprint(again) == fingerprint(reference)
    assert reference.front, "the run found feasible designs"
    paper_nl = problem.space.to_unit(seeded["paper_nl"])
    assert any(np.array_equal(paper_nl, r.u) for r in EvaluationLog(tmp_path / "EMB_pareto.jsonl")), \
        "the paper's nonlinear set is in the initial population"


def test_a_killed_actuator_run_resumes_to_the_same_front(emb_reference, tmp_path):
    reference, _ = emb_reference
    log = tmp_path / "EMB_pareto.jsonl"
    kill_when_logged("from test_multiobjective import small_emb_problem, SMALL\n"
                     "from orchestrator.studies.optimization.multiobjective import search\n"
                     "problem, seeded = small_emb_problem()\n"
                     f"search(problem, {str(log)!r}, SMALL, seeded=seeded, progress=False)\n", log, 11)
    done_before = len(EvaluationLog(log))
    assert 10 <= done_before < reference.evaluations, "the run must be interrupted part way"
    problem, seeded = small_emb_problem()
    resumed = search(problem, log, SMALL, seeded=seeded, progress=False)
    assert fingerprint(resumed) == fingerprint(reference)
    assert resumed.new_evaluations == reference.evaluations - done_before
    keys = [json.loads(line)["key"] for line in log.read_text().splitlines()[1:]]
    assert len(keys) == len(set(keys)), "an evaluation already logged was run again"


def test_bad_settings_are_refused_before_any_evaluation(tmp_path):
    with pytest.raises(ValueError, match="unknown algorithm 'nsga9'"):
        search(zdt1(), tmp_path / "a.jsonl", MOSettings(algorithm="nsga9"), progress=False)
    with pytest.raises(ValueError, match="population of at least 4"):
        search(zdt1(), tmp_path / "b.jsonl", MOSettings(pop_size=2), progress=False)
    with pytest.raises(ValueError, match="reference point has 3 values"):
        MOProblem("z", ZDT1_SPACE, objectives.zdt1, ("f1", "f2"), (1.0, 1.0, 1.0))
    assert not (tmp_path / "a.jsonl").exists() and not (tmp_path / "b.jsonl").exists()
