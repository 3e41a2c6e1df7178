"""The accuracy study's table of kinds (solver/numeric/kinds): every kind has every mode, its
exact problems and its batches convert both ways exactly, and its reference, its mpmath peer
and the exact engine decide alike."""

from __future__ import annotations

import numpy as np
import pytest

from solver.modes import solve_in_mode
from solver.numeric import benchrun, study, ties
from solver.numeric.batch import Batch
from solver.numeric.kinds import STUDY_KINDS, study_kind

MODES = ("stable", "naive", "float32")


def test_the_table_is_the_study_and_the_near_tie_workload():
    assert study.KINDS == ("plane", "box", "sphere", "reflect", "reflect-sphere")
    assert all(name == k.name for name, k in STUDY_KINDS.items())
    assert ties.KINDS == ("plane", "box", "sphere")
    with pytest.raises(ValueError, match="no kind 'cylinder'"):
        study_kind("cylinder")


@pytest.mark.parametrize("kind", study.KINDS)
def test_every_kind_has_every_mode_shaped_as_its_reference(kind):
    """Each float mode and adaptive give one code a ray and values shaped as the exact
    reference's; wherever adaptive is certain its decision is the exact one."""
    rng = np.random.default_rng(3)
    for b in study.random_batches(kind, 300, rng)[:20]:
        want_c, want_v = study.exact_reference(b)
        for mode in MODES:
            codes, values = study._codes(kind, study.float_mode(mode, b), b)
            assert codes.shape == want_c.shape and codes.dtype.kind == "i", mode
            assert values.shape == want_v.shape and values.dtype == np.float64, mode
        out, certain = study.adaptive_mode(b)
        codes, values = study._codes(kind, out, b)
        assert values.shape == want_v.shape
        assert (codes[certain] == want_c[certain]).all()


@pytest.mark.parametrize("kind", study.KINDS)
def test_problems_and_batches_convert_exactly_and_every_engine_decides_alike(kind):
    """Ray i of a batch as an exact problem, and back, gives the same doubles; the exact
    engine's solution of it, the study's exact reference and mpmath at 50 digits decide alike."""
    k = study_kind(kind)
    b = study.random_batches(kind, 200, np.random.default_rng(5))[0]
    for i in range(2):
        problem = k.to_problem(b, i)
        O, D, obj = k.from_problem(problem)  # noqa: E741
        assert np.array_equal(D[0], b.D[i])
        if k.exact_shape(obj) is not None:
            assert np.array_equal(O[0], b.O[i]) and obj.keys() == b.obj.keys()
            assert k.exact_shape(obj) == b.shape
        want, values = study.exact_values(kind, b.O[i], b.D[i], b.obj)
        got, _ = benchrun.codes_from_solution(solve_in_mode(kind, problem, "exact"))
        assert got == want == study.mp_solve(kind, b.O[i], b.D[i], b.obj)[0]
        assert len(values) == len(study._codes(kind, study.float_mode("stable", b), b)[1][i])


@pytest.mark.parametrize("kind", study.KINDS)
def test_unit_values_are_the_kinds_whose_reference_is_a_unit_vector(kind):
    """The kinds whose errors are absolute are those whose exact values are unit vectors."""
    b = study.random_batches(kind, 100, np.random.default_rng(8))[0]
    _, values = study.exact_reference(b)
    rows = values[~np.isnan(values).any(axis=1)]
    unit = rows.shape[1] == 3 and np.allclose(np.linalg.norm(rows, axis=1), 1, rtol=1e-14)
    assert study_kind(kind).unit_values == unit


def test_a_batch_reads_its_shape_from_its_kind_entry():
    b = Batch("box", np.zeros((1, 3)), np.ones((1, 3)), {"lo": [0, 0, 0], "hi": [1, 2, 3]})
    assert b.study is study_kind("box")
    assert b.shape == study_kind("box").exact_shape(b.obj)
    assert Batch("reflect", np.zeros((1, 3)), np.ones((1, 3)), {"normal": [0, 0, 1]}).shape is None
