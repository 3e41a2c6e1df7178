"""Adaptive's ladder for a traced ray: float64 error bounds, then mpmath intervals at 106, 212
and 424 bits, then exact. A far, thin glass tube or bead (Fresnel splits, several bounces) that
float64 cannot certify is answered by the interval rung, agreeing with the exact tracer where
that one finishes, and the rung that decided is reported."""

import json

import pytest
import sympy as sp
import typer
from mpmath import iv
from mpmath.libmp.libmpf import to_rational
from typer.testing import CliRunner

from solver.cli import trace as trace_cli
from solver.core import intervals as ci
from solver.scene import parse_scene, trace_ray
from solver.scene.trace import trace, trace_intervals
from solver.scene.tracer import Unsure


def glass(shape: str, x: str, radius: str, dz: str, bounces: int) -> str:
    obj = (
        f'cylinder = {{ through = "({x}, 0, 0)", axis = "(0, 1, 0)", radius = "{radius}" }}'
        if shape == "tube"
        else f'sphere = "centre ({x}, 0, 0) radius {radius}"'
    )
    return f"""
max_bounces = {bounces}
background = [0.2, 0.2, 0.3]
ray = "(0, 0, 0) + t(1, 0, {dz})"
[[object]]
name = "glass"
{obj}
material = "glass"
ior = 1.5
fresnel = "schlick"
"""


def ends(x) -> tuple[sp.Rational, sp.Rational]:
    """An interval's two ends, exactly."""
    return tuple(sp.Rational(*to_rational(e)) for e in x._mpi_)


def effects(result):
    return [(s.hit.name if s.hit else None, s.effect) for s in result.segments]


def test_intervals_enclose_the_exact_value_and_decide_signs():
    with ci.at(106):
        tenth = ci.num(sp.Rational(1, 10))
        lo, hi = ends(tenth)
        assert lo < sp.Rational(1, 10) < hi  # 1/10 is no binary fraction: a true interval
        assert ci.sign(tenth * 10 - 1) == 2  # the rounding holds 0: not decided
        assert ci.sign(ci.num(3) - ci.num(3)) == 0  # an exact zero
        assert ci.sign(ci.num(sp.sqrt(2)) - ci.num(sp.Rational(141421356237, 10**11))) == 1
        lo, hi = ends(ci.num(sp.sqrt(2)))
        assert lo**2 < 2 < hi**2
        assert 0 < float(tenth.delta.b) < 2.0**-100  # the interval itself
        # and the reported double's, the nearest to the middle: half an ulp and the interval
        assert ci.mid(tenth) == 0.1
        assert abs(sp.Rational(0.1) - sp.Rational(1, 10)) <= ci.width(tenth) < 2.0**-52 * 0.1
    assert iv.prec == 53  # the block's precision does not leak


def test_a_near_tube_float64_cannot_certify_is_certified_by_intervals_and_agrees_with_exact():
    sc = parse_scene(glass("tube", "10000", "0.0001", "0.0000000025", 1))
    with pytest.raises(Unsure) as err:
        trace_ray(sc, sc.ray, "adaptive")
    assert err.value.code == "tir"  # the Fresnel share's float64 bound is too wide
    got = trace(sc, sc.ray, "adaptive")
    assert got.rung == "interval-106" and got.fallback is None
    assert [(r, e.code) for r, e in got.ladder] == [("float64", "tir")]
    exact = trace_ray(sc, sc.ray, "exact")
    assert (
        effects(got)
        == effects(exact)
        == [
            ("glass", "fresnel-split"),
            (None, "leaves-scene"),
            ("glass", "max-bounces"),
        ]
    )
    for mine, theirs in zip(got.segments, exact.segments, strict=True):
        if theirs.hit is None:
            continue
        assert abs(mine.t - theirs.t) <= mine.point_bound + 2.0**-50 * abs(float(theirs.t))
        for a, b in zip(mine.point, theirs.point, strict=True):
            assert abs(float(a) - b) <= mine.point_bound
    for a, b in zip(got.colour, exact.colour, strict=True):
        assert abs(a - float(b)) <= 2.0**-40 * float(b)


@pytest.mark.parametrize("shape", ["tube", "bead"])
def test_a_far_thin_shape_is_answered_by_the_ladder_within_the_budget(shape):
    """r = 0.001 at 10⁸, four bounces: exact passes 20 s; the 106-bit rung certifies it."""
    sc = parse_scene(glass(shape, "100000000", "0.001", "0.000000000005", 4))
    got = trace(sc, sc.ray, "adaptive")
    assert got.rung == "interval-106" and got.fallback is None
    assert [r for r, _ in got.ladder] == ["float64"]
    first = got.segments[0]
    assert (first.hit.name, first.effect) == ("glass", "fresnel-split")
    # the tube's entry, exactly: (t − 10⁸)² + (t/(2·10¹¹))² = 10⁻⁶, the smaller root
    a, b, c = 1 + sp.Rational(1, 4 * 10**22), -(10**8), 10**16 - sp.Rational(1, 10**6)
    entry = (-b - sp.sqrt(b * b - a * c)) / a
    if shape == "tube":
        assert first.t == 99999999.99913397  # the value the issue quotes
        assert abs(first.t - entry) <= first.point_bound
    # the bound is the reported double's own rounding (float64's bounds: 1.5e-7)
    assert 2.0**-54 * 1e8 < first.point_bound < 2.0**-52 * 1e8
    assert sum(s.effect == "fresnel-split" for s in got.segments) >= 3
    assert all(0 < c < 0.3 for c in got.colour)


def test_an_exact_tangent_is_left_to_exact_by_every_rung():
    sc = parse_scene(
        'ray = "(-1, 0.1, 0) + t(1, 0, 0)"\n[[object]]\nname = "ball"\n'
        'sphere = "x^2 + y^2 + z^2 = 0.01"\n'
    )
    got = trace(sc, sc.ray, "adaptive")
    assert got.rung == "exact"
    assert [(r, e.code) for r, e in got.ladder] == [
        ("float64", "tangent:sphere"),
        ("interval-106", "tangent:sphere"),
        ("interval-212", "tangent:sphere"),
        ("interval-424", "tangent:sphere"),
    ]


def test_the_json_names_the_rung_that_decided(tmp_path):
    app = typer.Typer()

    @app.callback()
    def _main() -> None:
        pass

    trace_cli.register(app)
    f = tmp_path / "far.toml"
    f.write_text(glass("tube", "100000000", "0.001", "0.000000000005", 4))
    res = CliRunner().invoke(app, ["trace", str(f), "--mode", "adaptive", "--json"])
    assert res.exit_code == 0
    out = json.loads(res.stdout)
    assert (out["mode"], out["rung"]) == ("adaptive", "interval-106")
    assert out["ladder"] == [
        {"rung": "float64", "segment": 0, "decision": "total internal reflection or not"}
    ]
    assert out["segments"][0]["t_float"] == 99999999.99913397


SMALL = """
max_bounces = 2
background = [0.2, 0.2, 0.3]
ray = "({ox}, {oy}, -6) + t({dx}, {dy}, 1)"
[[object]]
name = "ball"
sphere = "centre ({cx}, {cy}, 0) radius {r}"
material = "{material}"
[[object]]
name = "floor"
plane = "y = -3"
[[light]]
position = "(0, 5, -5)"
"""


@pytest.mark.parametrize("seed", range(6))
def test_the_interval_rung_takes_the_exact_path(seed):
    """Small random scenes of a ball over a floor: where the 106-bit rung certifies a ray, its
    path is the exact tracer's and its colour the exact colour (within the split bound)."""
    import random
    from fractions import Fraction

    rng = random.Random(seed)
    o, c = (rng.randint(-2, 2), rng.randint(-2, 2)), (rng.randint(-1, 1), rng.randint(-1, 1))
    aim = [Fraction(c[i] - o[i], 6) + Fraction(rng.randint(-2, 2), 37) for i in (0, 1)]
    values = {
        "ox": o[0],
        "oy": o[1],
        "dx": str(aim[0]),
        "dy": str(aim[1]),
        "cx": c[0],
        "cy": c[1],
        "r": rng.choice(["1", "3/2", "2"]),
        "material": ["mirror", "matte", "glass"][seed % 3],
    }
    sc = parse_scene(SMALL.format(**values))
    got = trace_intervals(sc, sc.ray, 106)
    exact = trace_ray(sc, sc.ray, "exact")
    assert effects(got) == effects(exact)
    assert effects(got)[0][0] == "ball"  # aimed at the ball: every case meets it
    for a, b in zip(got.colour, exact.colour, strict=True):
        assert abs(a - float(b)) <= 2.0**-40 * max(1.0, float(b))


@pytest.mark.parametrize("kind", ["cylinder", "sphere"])
def test_one_far_thin_shape_float64_cannot_decide_is_decided_by_intervals(kind):
    """Nearly tangent to a tube (or bead) of radius 10⁻³ at 10⁸: float64's bounds cannot tell
    two crossings from a touch; the 106-bit rung can, and its values are the exact ones."""
    from solver.core import Cylinder, Ray, Sphere, Vec3
    from solver.modes import mode_info, solve_in_mode
    from solver.problems import solve_exact

    shape = (
        Cylinder(Vec3(10**8, 0, 0), Vec3(0, 1, 0), sp.Rational(1, 10**6))
        if kind == "cylinder"
        else Sphere(Vec3(10**8, 0, 0), sp.Rational(1, 10**6))
    )
    ray = Ray(Vec3(0, 0, 0), Vec3(1, 0, sp.Rational(99999999, 10**19)))
    problem = {"ray": ray, kind: shape}
    got = solve_in_mode(kind, problem, "adaptive")
    info = mode_info(got)
    assert info == {
        "mode": "adaptive",
        "fell_back": False,
        "reason": None,
        "bound": info["bound"],
        "rung": "interval-106",
    }
    assert 2.0**-54 * 1e8 < info["bound"] < 2.0**-52 * 1e8  # the reported double's rounding
    assert got.derivation.steps[0].key == "mode-adaptive-intervals"
    exact = solve_exact(kind, problem)
    assert [c.event for c in got.result.crossings] == [c.event for c in exact.result.crossings]
    assert [c.part for c in got.result.crossings] == [c.part for c in exact.result.crossings]
    assert len(exact.result.crossings) == 2
    for mine, theirs in zip(got.result.crossings, exact.result.crossings, strict=True):
        assert abs(mine.t - theirs.t) <= info["bound"]


def test_farther_glass_climbs_to_the_212_bit_rung():
    """r = 0.001 at 10²⁰: float64 cannot even tell a hit from a tangent, 106 bits cannot carry the
    Fresnel split's bound; 212 bits certify the path."""
    sc = parse_scene(glass("tube", "1" + "0" * 20, "0.001", "0.000000000000000000000005", 4))
    got = trace(sc, sc.ray, "adaptive")
    assert got.rung == "interval-212" and got.fallback is None
    assert [(r, e.code) for r, e in got.ladder] == [
        ("float64", "tangent:cylinder"),
        ("interval-106", "tir"),
    ]
    assert (got.segments[0].hit.name, got.segments[0].effect) == ("glass", "fresnel-split")
