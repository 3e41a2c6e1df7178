"""Property tests over random and near-degenerate problems, coordinates from 1e−8 to 1e8.

The reference is exact: inputs are doubles (so exactly rationals), decisions and rational
values come from ``fractions``, roots from mpmath at 60 digits (solver.numeric.study). What is
tested is the shapes' bounded forms (``shape.bounded().hits``) and the bench's adaptive mode
built on them (``solver.numeric.floatmodes.adaptive_mode``): wherever a ray is ``certain`` its
decisions are the exact ones and every value is within its stated bound.
"""

# ruff: noqa: E741 - O, D: origins and directions, as in the shapes' forms
from __future__ import annotations

from fractions import Fraction

import numpy as np
import sympy as sp
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from solver.core import Ray, Sphere, Vec3, solve_sphere
from solver.core import bounded as cb
from solver.core import floats as cf
from solver.core.bounded import BVec
from solver.core.crossings import Event, Line
from solver.modes import mode_info, solve_in_mode
from solver.numeric import study
from solver.numeric.compare import decisions, errors
from solver.numeric.study import Batch, _exact_one

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
TOUCH, FRONT = cf.EVENTS.index(Event.TOUCH), cf.EVENTS.index(Event.FRONT)
MEETS, MISSES, ALONG = (cf.LINES.index(x) for x in (Line.MEETS, Line.MISSES, Line.ALONG))


def scaled(lo: int = -8, hi: int = 8):
    """Doubles m·10ᵉ with |m| ≤ 1 and e in [lo, hi]: from 1e−8 to 1e8 and zero."""
    mantissa = st.one_of(st.just(0.0), st.floats(0.1, 1), st.floats(-1, -0.1))
    return st.builds(lambda m, e: float(m * 10.0**e), mantissa, st.integers(lo, hi))


vec = st.tuples(scaled(), scaled(), scaled())
nonzero = vec.filter(any)


def bv(rows) -> BVec:
    """Doubles as exact inputs: a BVec with zero bounds."""
    rows = np.asarray(rows, dtype=np.float64)
    return BVec.of_arrays(rows, np.zeros_like(rows))


def shape(kind: str, obj: dict):
    """The exact shape whose numbers are exactly these doubles (as the bench builds it)."""
    return Batch(kind, np.zeros((1, 3)), np.zeros((1, 3)), obj).shape


def axis(bits: int) -> int:
    """The axis of a box part's face bits, or 3 for an edge or a corner (as the reference)."""
    axes = [i for i in range(3) if (bits >> (2 * i)) & 3]
    return axes[0] if len(axes) == 1 else 3


def entry_exit(part: np.ndarray, d) -> tuple[int, int]:
    """The entry and exit faces of a box crossing's part, as the exact reference names them:
    only the moving slabs' faces (the near face of each axis for entry, the far for exit), so
    the faces a line lies in, and at a touch the other end's faces, are left out."""
    near = sum(1 << (2 * i + int(d[i] < 0)) for i in range(3) if d[i] != 0)
    far = sum(1 << (2 * i + int(d[i] > 0)) for i in range(3) if d[i] != 0)
    touch = part[1] == 0
    return int(part[0]) & near, int(part[0] if touch else part[1]) & far


def lies_in_a_face(origins: np.ndarray, dirs: np.ndarray, lo, hi) -> np.ndarray:
    """Rays with a zero direction component whose start is exactly on that axis's face."""
    lo, hi = np.asarray(lo), np.asarray(hi)
    return ((dirs == 0) & ((origins == lo) | (origins == hi))).any(axis=1)


@st.composite
def sphere_problems(draw):
    """A sphere and a ray aimed near it: a far miss, a hit, or within 10⁻ᵏ of a tangent."""
    centre = np.array(draw(vec))
    r = abs(draw(scaled(-4, 6))) + 1e-8
    d = np.array(draw(nonzero.filter(lambda v: np.linalg.norm(v) > 1e-8)))
    unit = d / np.linalg.norm(d)
    side = np.cross(unit, (1.0, 0, 0) if abs(unit[0]) < 0.5 else (0, 1.0, 0))
    side = side / np.linalg.norm(side)
    gap = draw(st.sampled_from([0.0, 1e-12, -1e-12, 1e-6, 0.5, -0.5, 3.0]))
    back = draw(st.floats(-1e3, 1e3))
    origin = centre + side * r * (1 + gap) - d * back
    return origin[None], d[None], centre, float(r * r)


def within(got: float, want, bound: float) -> bool:
    """|got − exact| ≤ bound, the exact value known to within half an ulp (``want``)."""
    err = abs(Fraction(float(got)) - Fraction(float(want)))
    return float(err) <= bound * (1 + 1e-9) + abs(float(want)) * 2**-53


#: b = −0.0 exactly (every product −0): the bounded form once took +√disc where the float form
#: took −√disc, and its roots came out one unit in the last place from the float form's
_SIGNED_ZERO_B = (
    np.array([[0.0, 0.0, 0.49999999]]),
    np.array([[-1.0, -1.0, 0.0]]),
    np.array([0.0, 0.0, 0.5]),
    1.0000000000000001e-16,
)


@SETTINGS
@given(sphere_problems())
@example(problem=_SIGNED_ZERO_B)
def test_adaptive_sphere_decisions_exact_and_stable_within_bound(problem):
    O, D, centre, r2 = problem
    obj = {"centre": centre, "r2": r2}
    code, want = _exact_one("sphere", O[0], D[0], obj)
    sphere = shape("sphere", obj)
    got = sphere.bounded().hits(bv(O), bv(D))
    flo = sphere.floats().hits(O, D)
    if not got.certain[0]:
        return
    if code == 0:
        assert got.line[0] == MISSES and np.isnan(got.t.v[0]).all()
        return
    assert got.line[0] == MEETS
    touch = got.event[0, 0] == TOUCH
    assert code // 10 == (1 if touch else 2)
    bound = got.t.abs_bound()[0]
    if touch:
        assert within(got.t.v[0, 0], want[0], bound[0])
        return
    t0, t1 = flo.t[0]
    first = 0 if t0 >= 0 else 1 if t1 >= 0 else 2
    assert first == code % 10
    # the float form's roots are the bounded form's values, within its bound of the exact roots
    assert (t0, t1) == tuple(got.t.v[0])
    assert within(t0, want[0], bound[0]) and within(t1, want[1], bound[1])


@SETTINGS
@given(sphere_problems())
def test_hit_points_lie_on_the_sphere_within_their_bound(problem):
    O, D, centre, r2 = problem
    got = shape("sphere", {"centre": centre, "r2": r2}).bounded().hits(bv(O), bv(D))
    if not (got.certain[0] and got.line[0] == MEETS and got.event[0, 0] != TOUCH):
        return
    for j in range(2):
        t = got.t[:, j]
        p = bv(O) + bv(D).scale(t)
        e = float(p.bounds().max())
        rel = [
            Fraction(float(x)) - Fraction(float(c))
            for x, c in zip(p.values()[0], centre, strict=True)
        ]
        residual = abs(sum(x * x for x in rel) - Fraction(r2))
        r = float(np.sqrt(r2))
        assert float(residual) <= (2 * np.sqrt(3) * (r + e) * e + 3 * e * e) * (1 + 1e-9)


@SETTINGS
@given(nonzero, nonzero)
def test_reflection_unit_and_twice_gives_the_direction_back(d, n):
    D, N = np.array([d]), np.array([n])
    N = N / np.linalg.norm(N)
    R = cf.reflect(D, N)
    assert abs(float(np.linalg.norm(R)) - 1) <= 4 * 2**-52
    back = cf.reflect(R, N)
    assert np.allclose(back, D / np.linalg.norm(D), rtol=0, atol=16 * 2**-52)


@SETTINGS
@given(vec, nonzero, vec, scaled())
def test_adaptive_plane_and_box_decisions_equal_exact(o, d, n, k):
    O, D = np.array([o]), np.array([d])
    if any(n):
        obj = {"normal": np.array(n), "offset": k}
        code, want = _exact_one("plane", o, d, obj)
        got = shape("plane", obj).bounded().hits(bv(O), bv(D))
        if got.certain[0]:
            if got.line[0] != MEETS:  # parallel, or lying in it: certain only when exact
                assert code == 0
            else:
                side = -1 if got.event[0, 0] == FRONT else 1
                assert 10 * side + int(np.sign(got.t.v[0, 0])) + 2 == code
                assert within(got.t.v[0, 0], want[0], got.t.abs_bound()[0, 0])
    lo = np.minimum(n, k)
    hi = np.maximum(n, k) + 1e-3
    obj = {"lo": lo, "hi": hi}
    code, want = _exact_one("box", o, d, obj)
    box = shape("box", obj)
    got = box.bounded().hits(bv(O), bv(D))
    flo = box.floats().hits(O, D)
    if got.certain[0]:
        assert (got.line[0] == MISSES) == (code == 0)
        if code:
            touch = np.isnan(got.t.v[0, 1])
            assert (code % 100) // 10 == (1 if touch else 2)
            assert np.sign(got.t.v[0, 0]) + 2 == code % 10
            bits_in, bits_out = entry_exit(got.part[0], d)
            assert (axis(bits_in), axis(bits_out)) == ((code // 100) % 10, code // 1000)
            bound = got.t.abs_bound()[0]
            assert within(got.t.v[0, 0], want[0], bound[0])
            assert within(got.t.v[0, 0 if touch else 1], want[1], bound[0 if touch else 1])
            assert got.line[0] == (ALONG if lies_in_a_face(O, D, lo, hi)[0] else MEETS)
    elif code == 0:  # a miss the bounded form cannot certify: the float form still decides
        assert np.isnan(flo.t[0, 0]) or not np.isnan(flo.t[0, 1])


decimal = st.builds(lambda n, k: sp.Rational(n, 10**k), st.integers(-999, 999), st.integers(0, 3))


@settings(max_examples=25, deadline=None)
@given(
    st.tuples(decimal, decimal, decimal),
    st.tuples(decimal, decimal, decimal).filter(any),
    st.tuples(decimal, decimal, decimal),
    st.integers(1, 50),
)
def test_solve_in_mode_adaptive_equals_exact_on_decimal_problems(o, d, c, r2):
    """Typed decimals (0.1 is not a double): adaptive decisions equal exact, values in bound."""
    ray, sphere = Ray(Vec3(*o), Vec3(*d)), Sphere(Vec3(*c), r2)
    exact = solve_sphere(ray, sphere)
    got = solve_in_mode("sphere", {"ray": ray, "sphere": sphere}, "adaptive")
    assert decisions(got) == decisions(exact)
    info = mode_info(got)
    if not info["fell_back"]:
        assert all(e <= info["bound"] for e, _ in errors(got, exact))


def test_batch_is_importable_for_the_bench():
    assert Batch("sphere", np.zeros((1, 3)), np.ones((1, 3)), {}).kind == "sphere"


# --- the bench's adaptive mode over whole batches: certain ⇒ the exact decision --------------


def _bounds(kind: str, b: Batch) -> np.ndarray:
    """The bound on each value adaptive_mode gives, from the bounded forms themselves: t's
    bound for a root or an entry/exit (a touch's one t twice), R's for a reflection."""
    O, D = bv(b.O), bv(b.D)
    if kind == "reflect":
        n = np.broadcast_to(b.obj["normal"], b.D.shape)
        return cb.reflect(D, bv(n))[3].bounds()
    form = b.shape.bounded()
    h = form.hits(O, D)
    e = h.t.abs_bound()
    if e.shape[1] == 2:
        e[:, 1] = np.where(np.isnan(h.t.v[:, 1]), e[:, 0], e[:, 1])
    if kind != "reflect-sphere":
        return e
    # R at the first root ahead, its t carried with its bound (not as exact)
    t = h.t.v
    col = np.where(t[:, 0] >= 0, 0, 1)
    idx = np.arange(len(t))
    tb = cb.Bounded(np.nan_to_num(t[idx, col]), e[idx, col])
    P = O + D.scale(tb)
    return cb.reflect(D, form.normals(P, None))[3].bounds()


def _certify(kind: str, O: np.ndarray, D: np.ndarray, obj: dict) -> np.ndarray:
    """Every ray adaptive_mode is certain about has the exact code, and values within bound.
    Returns the mask of certain rays."""
    b = Batch(kind, O, D, obj)
    out, certain = study.adaptive_mode(b)
    codes, values = study._codes(kind, out, b)
    bounds = _bounds(kind, b)
    if kind in ("plane", "box", "sphere"):
        h = b.shape.bounded().hits(bv(O), bv(D))
        assert np.array_equal(certain, h.certain)
    for i in np.flatnonzero(certain):
        code, want = study.exact_values(kind, O[i], D[i], obj)
        assert codes[i] == code, (kind, i, O[i], D[i])
        for j, w in enumerate(want):
            if isinstance(w, float) and np.isnan(w):
                continue
            assert within(values[i, j], w, bounds[i, j]), (kind, i, j, O[i], D[i])
    return certain


@SETTINGS
@given(st.lists(sphere_problems(), min_size=1, max_size=8))
def test_blocked_adaptive_sphere_certain_means_exact(problems):
    for O, D, centre, r2 in problems:
        # the same sphere, many rays: the problem's ray and its near neighbours
        shifts = np.array([0.0, 1e-15, -1e-15, 1e-9, -1e-9])[:, None] * (np.abs(O) + 1)
        O5, D5, obj = O + shifts, np.repeat(D, 5, axis=0), {"centre": centre, "r2": r2}
        _certify("sphere", O5, D5, obj)
        _certify("reflect-sphere", O5, D5, obj)


@SETTINGS
@given(st.lists(st.tuples(vec, nonzero), min_size=1, max_size=16), nonzero, scaled())
def test_blocked_adaptive_plane_box_reflect_certain_means_exact(rays, n, k):
    O = np.array([o for o, _ in rays], dtype=float)
    D = np.array([d for _, d in rays], dtype=float)
    n = np.array(n)
    _certify("plane", O, D, {"normal": n, "offset": k})
    lo = np.minimum(n, k)
    for hi in (np.maximum(n, k) + 1e-3, np.nextafter(lo, np.inf)):  # the thinnest box too
        _certify("box", O, D, {"lo": lo, "hi": hi})
    _certify("reflect", O, D, {"normal": n / np.linalg.norm(n)})


def test_a_ray_along_an_edge_is_certain_only_as_the_exact_crossings():
    """Exact inputs: a line along an edge runs in two faces, every step exact, so the bounded
    form certifies it; its crossings are the exact engine's (a TOUCH at each end, ALONG)."""
    lo = np.array([0.5, -2.0, 3.0])
    box = shape("box", {"lo": lo, "hi": lo + 1})
    edge = np.array([[lo[0], lo[1] - 1, lo[2]]])
    got = box.bounded().hits(bv(edge), bv([[0.0, 1, 0]]))
    assert got.certain[0] and got.line[0] == ALONG
    assert list(got.t.v[0]) == [1.0, 2.0] and list(got.event[0]) == [TOUCH, TOUCH]
    found = box.crossings(Ray(Vec3(*map(sp.Rational, edge[0])), Vec3(0, 1, 0)))
    assert found.line is Line.ALONG
    assert [box.part_code(c.part) for c in found] == list(got.part[0])
    # not exact (the start known only to within 1e−12): the bounded form falls back
    unsure = box.bounded().hits(BVec.of_arrays(edge, np.full((1, 3), 1e-12)), bv([[0.0, 1, 0]]))
    assert not unsure.certain[0] and unsure.why[0] == "slab"


FACE_O = np.array([[1.0, -1, 0.5], [1.0, -1, 3.0], [1.0, -1, 0.5], [1.0, -1, 0.5]])
FACE_D = np.array([[0.0, 1, 0], [0.0, 1, 0], [0.0, 1, 0.125], [0.0, 1, 1]])
UNIT = {"lo": np.zeros(3), "hi": np.ones(3)}


def test_blocked_adaptive_box_ray_in_a_face_plane():
    """Lying in the face x = 1 is inside that slab: a miss through another slab is certain.
    A hit is an exact tie with the face: certain when every input and step is exact (the
    faces the line lies in are then part of its crossings), a fallback when it is not."""
    unit = shape("box", UNIT)
    got = unit.bounded().hits(bv(FACE_O), bv(FACE_D))
    assert list(got.certain) == [True, True, True, True]  # z: t in [−0.5, 0.5], y: [1, 2]
    assert list(got.line) == [ALONG, MISSES, ALONG, MISSES]
    assert [list(got.t.v[i]) for i in (0, 2)] == [[1.0, 2.0], [1.0, 2.0]]
    # 1123: hit ahead (23), in and out by y
    want = [study.exact_values("box", o, d, UNIT)[0] for o, d in zip(FACE_O, FACE_D, strict=True)]
    assert want == [1123, 0, 1123, 0]
    for i in (0, 2):
        bits_in, bits_out = entry_exit(got.part[i], FACE_D[i])
        assert (axis(bits_in), axis(bits_out)) == (1, 1)
        assert got.part[i, 0] == bits_in | 0b10  # … and the face x = 1 it lies in
    inexact = unit.bounded().hits(BVec.of_arrays(FACE_O, np.full((4, 3), 1e-12)), bv(FACE_D))
    assert list(inexact.certain) == [False, True, False, True]
    assert list(inexact.why[[0, 2]]) == ["slab", "slab"]


def test_blocked_adaptive_box_ray_in_a_face_plane_has_the_exact_code():
    """The bench's adaptive mode on the rays above: certain, so its codes must be exact."""
    certain = _certify("box", FACE_O, FACE_D, UNIT)
    assert certain.all()


def test_an_exact_zero_times_an_unbounded_value_has_a_bound_not_nan():
    """0·∞ in a bound term: an exact zero adds nothing, a near zero makes the bound ∞ (a NaN
    would compare False everywhere and drop out of max(), hiding the missing bound)."""
    zero, tiny, unknown = cb.Bounded(0.0, 0.0), cb.Bounded(0.0, 1e-300), cb.Bounded(1.0, np.inf)
    assert float((zero * unknown).e) == 0.0 and float((tiny * unknown).e) == np.inf
    # the case that showed it: r = 1e−8 at 2.4e6 (doubles 4.7e−10 apart), the hit point known
    # only to within 40% of r, so the unit normal is unbounded: ∞, where it was NaN
    O, D = np.array([[0.0, 2.4e6, 10.0]]), np.array([[0.0, -1e4, 0.0]])
    form = shape("sphere", {"centre": np.array([0, 0, 10.0]), "r2": 1e-16}).bounded()
    h = form.hits(bv(O), bv(D))
    assert h.certain[0] and abs(h.t.v[0, 0] - 240) < 1e-9
    P = bv(O) + bv(D).scale(h.t[:, 0])
    n, _, nl, R, sure = cb.reflect(bv(D), form.normals(P, None))
    assert not np.isnan(n.bounds()).any() and not np.isnan(R.bounds()).any()
    assert list(np.isinf(R.bounds()[0])) == [False, True, True] and not sure[0]
    assert R.values()[0, 0] == 0 and R.bounds()[0, 0] < 1e-300  # x: exactly 0, every step


def test_blocked_adaptive_sphere_hard_decisions_fall_back():
    """A tangent and a ray starting on the sphere are exact ties: never certain."""
    O = np.array([[-5.0, 1, 0], [1.0, 0, 0], [-1e7, 0.095, 0]])
    D = np.array([[1.0, 0, 0], [-1.0, 1, 0], [1.0, 0, 0]])
    got = shape("sphere", {"centre": np.zeros(3), "r2": 1.0}).bounded().hits(bv(O), bv(D))
    assert list(got.certain[:2]) == [False, False]
    assert list(got.why[:2]) == ["tangent", "ahead"]
    # the small far sphere is certain through its own bound, not just decided
    far = shape("sphere", {"centre": np.zeros(3), "r2": 0.01}).bounded().hits(bv(O[2:]), bv(D[2:]))
    e0 = far.t.abs_bound()[0, 0]
    t0, t1 = far.t.v[0]
    assert far.certain[0] and e0 < 1e-6 and t1 - t0 > 0.06  # t ≈ 1e7: 1e-13 relative


@SETTINGS
@given(vec, scaled(-6, 8), nonzero, scaled(), st.integers(0, 2**32 - 1))
def test_reflected_rays_never_rehit_at_any_scale(centre, r, normal, offset, seed):
    """pbrt's re-intersection test, coordinates 1e−8 to 1e8: 64 rays reflected from their hit
    points with ``leaving`` set, zero re-hits.

    The sphere must be resolvable in doubles around its centre (r ≥ 1e−9·|C|): one smaller
    than the spacing of doubles at C has no representable surface to leave.
    """
    centre, r = np.array(centre), abs(r) + 1e-8
    if r < 1e-9 * np.abs(centre).max():
        return
    rng = np.random.default_rng(seed)
    far = rng.choice([1.01, 1.5, 10, 1e3, 1e6], size=(64, 1))
    O = centre + rng.normal(size=(64, 3)) * r * far
    D = centre + rng.normal(size=(64, 3)) * r * rng.choice([0.3, 0.999999], size=(64, 1)) - O
    form = shape("sphere", {"centre": centre, "r2": r * r}).floats()
    t0 = form.hits(O, D).t[:, 0]
    ok = t0 > 0
    P = O[ok] + t0[ok, None] * D[ok]
    R = cf.reflect(D[ok], form.normals(P, None))
    leaving = np.ones(len(P), bool)
    again, _ = form.hits(P, R, leaving=leaving).nearest_ahead()
    assert np.isnan(again).all()
    normal = np.array(normal)
    pf = shape("plane", {"normal": normal, "offset": offset}).floats()
    Op = rng.normal(size=(64, 3)) * (np.abs(centre).max() + r)
    Dp = rng.normal(size=(64, 3))
    t = pf.hits(Op, Dp).t[:, 0]
    hit = t > 0
    P = Op[hit] + t[hit, None] * Dp[hit]
    R = cf.reflect(Dp[hit], pf.normals(P, None))
    assert not (pf.hits(P, R, leaving=np.ones(len(P), bool)).t > 0).any()
