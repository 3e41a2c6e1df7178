"""The numba sphere kernel gives the sphere's float form's roots bit for bit, and stays optional.

Bit for bit, not "within 1 ulp": both do the same correctly rounded IEEE operations
(+, −, ×, ÷, √, copysign) in the same order, and numba compiles with ``fastmath=False``, so
nothing is reassociated or fused into an FMA. An ulp of difference would mean the compiled code
computes something else, which is what these tests are there to catch. (The sign of a zero root
where both candidates are ±0 is the one freedom: numpy's own choice there depends on the ray's
place in its block; no case here reaches it.)
"""

# ruff: noqa: E741 - O and D (origins, directions) as in the float forms
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from solver.core import Sphere, Vec3
from solver.numeric import benchcompiled, compiled, study

needs_numba = pytest.mark.skipif(
    not compiled.available(),
    reason="numba is not installed (pip install 'raysolve[fast]'): the compiled kernel is skipped",
)

HARD = {  # the sphere cases, as (origins, directions, centre, r2)
    "small far sphere": ([[-1e7, 0.095, 0]], [[1, 0, 0]], [0, 0, 0], 0.01),
    "near tangent": ([[-10, 1 - 1e-9, 0]], [[1, 0, 0]], [0, 0, 0], 1.0),
    "ground sphere": ([[0, 1, 0]], [[2**-0.5, -(2**-0.5), 0]], [0, -1e6, 0], 1e12),
    "mirror sphere": ([[0.7, 0.2, -5]], [[0, 0, 1]], [0, 0, 0], 1.0),
    "tangent from the surface": ([[1, 0, 0]], [[0, 1, 0]], [0, 0, 0], 1.0),  # 0/0 root
    "exact tangent": ([[-3, 1, 0]], [[1, 0, 0]], [0, 0, 0], 1.0),
    "miss": ([[-3, 2, 0]], [[1, 0, 0]], [0, 0, 0], 1.0),
    "from inside": ([[0.1, 0.2, 0.3]], [[-0.0, 1, 0]], [0, 0, 0], 1.0),
    "zero direction": ([[0, 0, -5]], [[0, 0, 0]], [0, 0, 0], 1.0),
    "tiny": ([[1e-8, 2e-8, -5e-8]], [[0, 0, 1e-8]], [1e-8, 2e-8, 0], 1e-18),
    "huge": ([[1e8, 2e8, -5e8]], [[0, 0, 1e8]], [1e8, 2e8, 0], 1e16),
}


def sphere_hits(O, D, centre, r2: float) -> tuple[np.ndarray, np.ndarray]:
    """The numpy roots t0 ≤ t1: the float form of the sphere whose numbers are exactly these
    doubles (a tangent's one root twice, NaN in both on a miss), as the compiled kernel gives."""
    c = Vec3(*(sp.Rational(float(x)) for x in np.asarray(centre, dtype=np.float64)))
    h = Sphere(c, sp.Rational(float(r2))).floats().hits(O, D)
    return h.t[:, 0], np.where(np.isnan(h.t[:, 1]), h.t[:, 0], h.t[:, 1])


def bits(x: np.ndarray) -> np.ndarray:
    """The float64s as integers, every NaN as one value (the payload of a NaN is not a result)."""
    return np.where(np.isnan(x), np.nan, x).view(np.int64)


def _threads_always(O, D, centre, r2):
    """The prange loop however few the rays (sphere_hits_parallel runs small ones serially)."""
    return compiled._run(compiled._parallel, O, D, centre, r2, None)


def assert_same_bits(O, D, centre, r2) -> None:
    want = sphere_hits(O, D, centre, r2)
    for hits in (compiled.sphere_hits, compiled.sphere_hits_parallel, _threads_always):
        got = hits(O, D, centre, r2)
        for g, w in zip(got, want, strict=True):
            assert g.dtype == np.float64 and g.shape == w.shape
            np.testing.assert_array_equal(bits(g), bits(w))


@needs_numba
@pytest.mark.parametrize("case", sorted(HARD))
def test_hard_cases_bit_for_bit(case):
    O, D, centre, r2 = HARD[case]
    assert_same_bits(O, D, centre, r2)


@needs_numba
def test_hard_cases_values():
    """Not only equal to numpy: the roots themselves (the small far sphere is two roots)."""
    t0, t1 = compiled.sphere_hits(*HARD["small far sphere"])
    assert t0[0] == pytest.approx(1e7 - 39**0.5 / 200, rel=1e-15)
    assert t1[0] == pytest.approx(1e7 + 39**0.5 / 200, rel=1e-15)
    t0, t1 = compiled.sphere_hits(*HARD["miss"])
    assert np.isnan(t0[0]) and np.isnan(t1[0])
    t0, t1 = compiled.sphere_hits(*HARD["exact tangent"])
    assert (t0[0], t1[0]) == (3.0, 3.0)


@needs_numba
def test_random_workload_bit_for_bit():
    """The bench's random problems (coordinates over seven decades), batch by batch."""
    rng = np.random.default_rng(7)
    for b in study.random_batches("sphere", 20_000, rng):
        assert_same_bits(b.O, b.D, b.obj["centre"], b.obj["r2"])


@needs_numba
@pytest.mark.parametrize("n", [0, 1, 3, 8191, 8193, 20_000])
def test_block_edges_and_grazing_rays(n):
    """Across numpy's block boundaries, half the rays near a tangent (the cancelling ones)."""
    rng = np.random.default_rng(n)
    O = rng.normal(size=(n, 3)) * 10.0 ** rng.integers(-6, 7, size=(n, 1))
    centre = rng.normal(size=3)
    r2 = float(rng.random() + 0.01)
    tangent = centre + np.sqrt(r2) * rng.normal(size=(n, 3)) * (1 + 1e-12)
    assert_same_bits(O, tangent - O, centre, r2)


@needs_numba
def test_inputs_as_lists_and_views():
    O = np.arange(30.0).reshape(10, 3)[::2] - 10  # a strided view
    D = [[0.0, 0.0, 1.0]] * 5
    t0, _ = compiled.sphere_hits(O, D, [0, 0, 0], 25.0)
    want, _ = sphere_hits(O, D, np.zeros(3), 25.0)
    np.testing.assert_array_equal(bits(t0), bits(want))
    with pytest.raises(ValueError, match="rays"):
        compiled.sphere_hits(O, D[:2], [0, 0, 0], 1.0)


@needs_numba
def test_into_given_outputs():
    O, D = [[0, 0, -5], [0, 3, -5]], [[0, 0, 1], [0, 0, 1]]
    out = np.full(2, 7.0), np.full(2, 7.0)
    got = compiled.sphere_hits(O, D, [0, 0, 0], 4.0, out=out)
    assert got[0] is out[0] and got[1] is out[1]
    assert list(out[0][:1]) == [3.0] and list(out[1][:1]) == [7.0]
    assert np.isnan(out[0][1]) and np.isnan(out[1][1])
    with pytest.raises(ValueError, match="out must be"):
        compiled.sphere_hits(O, D, [0, 0, 0], 4.0, out=(np.empty(2), np.empty(3)))
    with pytest.raises(ValueError, match="out must be"):
        compiled.sphere_hits(O, D, [0, 0, 0], 4.0, out=(np.empty(2), np.empty(2, np.float32)))


def test_without_numba_it_says_how_to_install(monkeypatch):
    monkeypatch.setattr(compiled, "numba", None)
    assert compiled.available() is False
    assert compiled.why_not() == "numba is not installed (pip install 'raysolve[fast]')"
    with pytest.raises(RuntimeError, match=r"pip install 'raysolve\[fast\]'"):
        compiled.sphere_hits([[0, 0, -5]], [[0, 0, 1]], [0, 0, 0], 1.0)
    assert compiled.threads() == 0
    (row,) = benchcompiled.rows("sphere", [], np.zeros(0), np.zeros((0, 2)), {})
    assert (row.mode, row.rays_per_second) == ("f64 numba", None)
    assert row.note == "not installed (pip install 'raysolve[fast]')"
    assert benchcompiled.paths("sphere", None) == {}


def test_the_bench_table_shows_the_note():
    import io

    from rich.console import Console

    from solver.cli.bench import table

    row = benchcompiled.CompiledRow(
        "sphere", "f64 numba", "random", None, None, None, None, 0, note="not installed (…)"
    ).as_dict()
    out = io.StringIO()
    Console(file=out, width=200, _environ={}).print(table([row], "t"))
    assert "f64 numba" in out.getvalue() and "not installed (…)" in out.getvalue()


def test_an_unwritable_cache_compiles_in_memory(monkeypatch):
    """numba raises RuntimeError at decoration when no cache folder is writable."""
    calls = []

    class FakeNumba:
        @staticmethod
        def njit(cache, **options):
            calls.append(cache)
            if cache:
                raise RuntimeError("cannot cache function 'f': no locator available")
            return lambda f: f

    monkeypatch.setattr(compiled, "numba", FakeNumba)
    assert compiled._jit(abs)(-2) == 2
    assert calls == [True, False]


def test_numba_only_where_the_bench_asks():
    """A plain solve, and loading the CLI (bench included), never import numba."""
    code = (
        "import sys, solver.api, solver.cli.app, solver.cli.bench, solver.numeric.benchrun;"
        "solver.api.solve_text('sphere', ray='(0,0,-5)+t(0,0,1)', sphere='x^2+y^2+z^2=4');"
        "print('numba' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


@needs_numba
def test_bench_rows_with_numba():
    rng = np.random.default_rng(3)
    batches = study.random_batches("sphere", 200, rng)
    ref = [study.exact_reference(b) for b in batches]
    ref_c = np.concatenate([c for c, _ in ref])
    ref_v = np.concatenate([v for _, v in ref])
    big = study.big_batch("sphere", 1000, rng)
    fns = benchcompiled.paths("sphere", big)
    assert set(fns) == {"f64 numba", f"f64 numba ×{compiled.threads()}"}
    rates = study.rays_per_second(fns, 1000, repeats=1)
    got = list(benchcompiled.rows("sphere", batches, ref_c, ref_v, rates))
    assert [r.mode for r in got] == list(fns)
    for r in got:
        assert r.wrong_decisions == 0 and r.max_rel_error < 1e-12 and r.problems == 200
        assert r.rays_per_second > 0 and r.note is None
    assert (
        benchcompiled.paths("box", big) == {}
        and list(benchcompiled.rows("box", [], *ref[0], {})) == []
    )


@needs_numba
def test_column_major_rays_give_the_same_bits():
    """The fast layout (np.asfortranarray) computes the same roots, bit for bit, as numpy."""
    rng = np.random.default_rng(11)
    for b in study.random_batches("sphere", 5_000, rng):
        O, D = np.asfortranarray(b.O), np.asfortranarray(b.D)
        assert O.flags.f_contiguous and not O.flags.c_contiguous
        assert_same_bits(O, D, b.obj["centre"], b.obj["r2"])
    O = rng.normal(size=(3000, 3))
    tangent = np.sqrt(2.0) * rng.normal(size=(3000, 3)) * (1 + 1e-12)
    assert_same_bits(np.asfortranarray(O), np.asfortranarray(tangent - O), [0, 0, 0], 2.0)


@needs_numba
def test_a_strided_view_is_read_as_columns():
    base = np.arange(60.0).reshape(20, 3) - 30
    view = base[::3]
    assert not (view.flags.c_contiguous or view.flags.f_contiguous)
    assert compiled._rays(view).flags.f_contiguous
    np.testing.assert_array_equal(compiled._rays(view), view)
    D = np.tile([0.0, 0.0, 1.0], (len(view), 1))
    assert_same_bits(view, D, [0, 0, 0], 100.0)


@needs_numba
def test_few_rays_skip_the_threads_and_many_use_them(monkeypatch):
    used = []
    for name in ("_serial", "_parallel"):
        loop = getattr(compiled, name)
        monkeypatch.setattr(
            compiled, name, lambda *a, loop=loop, name=name: used.append(name) or loop(*a)
        )
    small = np.zeros((10, 3)), np.tile([0.0, 0.0, 1.0], (10, 1))
    big = (
        np.zeros((compiled.PARALLEL_FROM, 3)),
        np.tile([0.0, 0.0, 1.0], (compiled.PARALLEL_FROM, 1)),
    )
    compiled.sphere_hits_parallel(*small, [0, 0, 5], 1.0)
    t0, _ = compiled.sphere_hits_parallel(*big, [0, 0, 5], 1.0)
    assert used == ["_serial", "_parallel"]
    assert np.all(t0 == 4.0)
