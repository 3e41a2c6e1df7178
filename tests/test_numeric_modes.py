"""solve_in_mode on the notes' problems, the working of each mode, and the bench command."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import sympy as sp
import typer
from typer.testing import CliRunner

from solver.catalogue import catalogue
from solver.cli.bench import register
from solver.core import Plane, Ray, Sphere, Vec3
from solver.modes import mode_info, solve_in_mode
from solver.numeric import benchrun, study
from solver.numeric.compare import decisions, errors
from solver.numeric.study import KINDS

# A known disagreement of the new forms' conventions, left for the lead (see the report):
NOTES = [
    pytest.param(ex.id, s, id=ex.id)
    for ex in catalogue().values()
    if ex.kind in ("plane", "box", "sphere", "reflect")
    for s in [ex.solve()]
    if s.kind in KINDS
]


@pytest.mark.parametrize("name,exact", NOTES)
def test_notes_problems_in_every_mode(name, exact):
    assert solve_in_mode(exact.kind, exact.problem, "exact").result == exact.result
    flt = solve_in_mode(exact.kind, exact.problem, "float")
    assert flt.derivation.keys()[0] == "mode-float"
    assert_concludes_as_exact(flt, exact)
    assert decisions(flt) == decisions(exact)
    assert all(e <= 1e-14 * max(1.0, m) for e, m in errors(flt, exact))
    ada = solve_in_mode(exact.kind, exact.problem, "adaptive")
    assert decisions(ada) == decisions(exact)
    info = mode_info(ada)
    if info["fell_back"]:
        assert ada.derivation.keys()[1:] == exact.derivation.keys()
        assert ada.result == exact.result
    else:
        # float64's bounds, or (where they cannot decide) intervals of 106-424 bits
        assert ada.derivation.keys()[0] in ("mode-adaptive", "mode-adaptive-intervals")
        assert_concludes_as_exact(ada, exact)
        assert all(e <= info["bound"] for e, _ in errors(ada, exact))


def assert_concludes_as_exact(got, exact) -> None:
    """After its one step of values, a float or adaptive working ends with the exact working's
    own conclusion (the shape's sentences, from the same crossings' decisions)."""
    tail = [k for k in got.derivation.keys()[1:] if not k.startswith("mode-float-uncertain-")]
    assert tail == exact.derivation.keys()[len(exact.derivation.keys()) - len(tail) :]
    if exact.kind != "reflect":  # a reflection has no conclusion beyond its values
        assert tail


def test_float_values_are_sympy_floats_holding_the_double():
    ray = Ray(Vec3(1, 0, 0), Vec3(1, 1, 0))
    sol = solve_in_mode("plane", {"ray": ray, "plane": Plane(Vec3(1, 2, -1), -3, 0)}, "float")
    assert isinstance(sol.result.hit.t, sp.Float)
    assert float(sol.result.hit.t) == 2 / 3
    assert mode_info(sol) == {
        "mode": "float",
        "fell_back": False,
        "reason": None,
        "bound": None,
        "uncertain": [],
    }


def test_fallback_reason_is_the_first_step():
    """Lying in x + y + z = 0 along (0.1, 0.2, −0.3): n·v = 0 exactly, but not in doubles."""
    ray = Ray(Vec3(0, 0, 0), Vec3(sp.Rational(1, 10), sp.Rational(2, 10), sp.Rational(-3, 10)))
    sol = solve_in_mode("plane", {"ray": ray, "plane": Plane(Vec3(1, 1, 1), 0, 0)}, "adaptive")
    assert sol.result.status == "contained"
    assert sol.derivation.keys()[0] == "mode-adaptive-fallback-parallel"
    assert (
        sol.derivation.keys()[1:] == solve_in_mode("plane", sol.problem, "exact").derivation.keys()
    )


def test_an_exact_zero_computed_exactly_is_certain():
    """n·v = 0·1 + 1·0 + 0·0 is exactly 0 in doubles too (every step exact): no fallback."""
    ray = Ray(Vec3(0, 0, 0), Vec3(1, 0, 0))
    sol = solve_in_mode("plane", {"ray": ray, "plane": Plane(Vec3(0, 1, 0), 0, 0)}, "adaptive")
    assert sol.result.status == "contained"
    assert sol.derivation.keys() == ["mode-adaptive", "plane-contained"]
    assert mode_info(sol) == {"mode": "adaptive", "fell_back": False, "reason": None, "bound": 0.0}


def test_unknown_mode_and_kind():
    with pytest.raises(ValueError, match="mode"):
        solve_in_mode("plane", {}, "fast")
    with pytest.raises(ValueError, match="kind"):
        solve_in_mode("cone", {}, "float")


def test_plain_solve_never_imports_numpy():
    code = (
        "import sys, solver.api, solver.cli.bench;"
        "solver.api.solve_text('sphere', ray='(0,0,-5)+t(0,0,1)', sphere='x^2+y^2+z^2=4');"
        "print('numpy' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_bench_command_json_and_table():
    app = typer.Typer()

    @app.callback()
    def _root() -> None:
        """raysolve."""

    register(app)
    runner = CliRunner()
    got = runner.invoke(
        app, ["bench", "--problems", "100", "--rays", "2000", "--ties", "60", "--json"]
    )
    assert got.exit_code == 0, got.output
    data = json.loads(got.stdout)
    assert data["machine"]["cores"] >= 1
    rows = data["rows"]
    kinds = {r["kind"] for r in rows}
    assert kinds == {"plane", "box", "sphere", "reflect", "reflect-sphere"}
    for kind in kinds:  # every kind on every workload, mpmath's error measured, not assumed
        ties = {"near-tie"} if kind in ("plane", "box", "sphere") else set()
        assert {r["workload"] for r in rows if r["kind"] == kind} == {
            "notes",
            "hard",
            "random",
        } | ties
        mp = next(r for r in rows if r["kind"] == kind and r["mode"] == "mpmath 50d")
        assert mp["wrong_decisions"] == 0 and 0 <= mp["max_rel_error"] < 1e-40
        f32 = next(
            r
            for r in rows
            if (r["kind"], r["mode"], r["workload"]) == (kind, "f32 stable", "random")
        )
        assert f32["max_rel_error"] > 1e-9  # single precision really is single precision
    # a reflected direction is a unit vector: its error is absolute, and at most 2
    assert all(
        r["max_rel_error"] <= 2
        for r in rows
        if r["kind"].startswith("reflect") and r["max_rel_error"] is not None
    )
    adaptive = [r for r in rows if r["mode"] == "adaptive"]
    assert adaptive and all(r["wrong_decisions"] == 0 for r in adaptive)
    stable = [r for r in rows if r["mode"] == "f64 stable" and r["workload"] == "hard"]
    naive = [r for r in rows if r["mode"] == "f64 naive" and r["workload"] == "hard"]
    assert sum(r["wrong_decisions"] for r in stable) == 0
    assert sum(r["wrong_decisions"] for r in naive) >= 2
    near = {(r["kind"], r["mode"]): r for r in rows if r["workload"] == "near-tie"}
    for kind in ("plane", "box", "sphere"):  # near ties: what certainty costs, and saves
        adaptive, paid = near[(kind, "adaptive")], near[(kind, "adaptive + exact")]
        assert adaptive["wrong_decisions"] == paid["wrong_decisions"] == 0
        assert 0 < adaptive["certified"] < 1 and adaptive["certified"] == paid["certified"]
        assert adaptive["fallbacks"] == round((1 - adaptive["certified"]) * adaptive["problems"])
        assert paid["rays_per_second"] < adaptive["rays_per_second"]  # the fallbacks cost
        assert near[(kind, "exact")]["seconds_per_solve"] > 0
    assert sum(near[(k, "f64 stable")]["wrong_decisions"] for k in ("plane", "box", "sphere")) > 0
    bad = runner.invoke(app, ["bench", "--problems", "5"])
    assert bad.exit_code == 2


def test_stable_floats_make_no_wrong_decision_on_the_hard_cases():
    """The bench's 'f64 stable' rows on the hard workload, computed as the bench does: box
    cases 4 (lying in a face: once code 3323 for 2223) and 6 (an edge graze: once 3313 for
    1013) name the faces as the exact slabs do."""
    wrong = []
    for kind in KINDS:
        for p in benchrun.hard_problems(kind):
            want, _ = benchrun.codes_from_solution(solve_in_mode(kind, p, "exact"))
            b = benchrun._batch_of(kind, p)
            codes, _ = study._codes(kind, study.float_mode("stable", b), b)
            if codes[0] != want:
                wrong.append((kind, int(codes[0]), want))
    assert wrong == []


def _cli_json(*args: str) -> dict:
    from solver.cli.app import app

    got = CliRunner().invoke(app, [*args, "--json"])
    assert got.exit_code == 0, got.output
    return json.loads(got.stdout)


SCI_SPHERE = ("sphere", "--ray", "(1e-7, 2.5E6, -0.0) + t(0, -1, 0)")


def test_scientific_notation_and_negative_zero_mean_the_same_number_in_every_mode():
    """1e-7, 2.5E6 and −0.0 typed: the exact number (−0.0 is 0) in float and adaptive too."""
    sphere = ("--sphere", "x^2 + y^2 + z^2 = 4")
    exact = _cli_json(*SCI_SPHERE, *sphere)
    assert exact["roots"][0]["point"] == ["1/10000000", "sqrt(399999999999999)/10000000", "0"]
    for mode in ("float", "adaptive"):
        got = _cli_json(*SCI_SPHERE, *sphere, "--mode", mode)
        assert got["status"] == exact["status"] == "two"
        for g, e in zip(got["roots"], exact["roots"], strict=True):
            gx, gy, gz = g["point_float"]
            ex, ey, ez = e["point_float"]
            assert (gx, gz) == (ex, ez) == (1e-7, 0.0)  # the doubles nearest 1e−7 and 0
            assert abs(gy - ey) <= 1e-9  # P = O + tD cancels at 2.5e6: |Δt| ≈ ulp(2.5e6)
            assert g["point"][2] == "0.0"  # never −0.0
            assert abs(g["t_float"] - e["t_float"]) <= 2**-52 * e["t_float"]
    plane = ("plane", "--ray", "(0, -0.0, 0) + t(1e-7, 0, -0.0)", "--plane", "x = 2.5E6")
    values = {m: _cli_json(*plane, "--mode", m) for m in ("exact", "float", "adaptive")}
    assert values["exact"]["t"] == "25000000000000"
    assert {v["t_float"] for v in values.values()} == {2.5e13}
    assert values["adaptive"]["mode"]["fell_back"] is False


def test_typed_decimal_tangent_is_exact_in_adaptive_mode():
    """x = 1e-7 against r² = 1e-14 is exactly a tangent: adaptive falls back and says so."""
    sphere = ("--sphere", "x^2 + y^2 + z^2 = 1e-14")
    exact = _cli_json(*SCI_SPHERE, *sphere)
    got = _cli_json(*SCI_SPHERE, *sphere, "--mode", "adaptive")
    assert exact["status"] == got["status"] == "tangent"
    assert got["roots"] == exact["roots"]
    assert got["mode"] == {
        "mode": "adaptive",
        "fell_back": True,
        "reason": "tangent",
        "bound": None,
    }


def test_a_float_miss_is_the_floats_answer_not_the_exact_one():
    """(-3, 0.1, 0) + t(1, 0, 0) exactly touches r² = 0.01; float64 rounds 0.1² and 0.01 apart
    and finds no real root. Float mode says what float64 found (a miss), with no exact point,
    and that the tangent was within the rounding."""
    problem = {
        "ray": Ray(Vec3(-3, sp.Rational(1, 10), 0), Vec3(1, 0, 0)),
        "sphere": Sphere(Vec3(0, 0, 0), sp.Rational(1, 100)),
    }
    got = solve_in_mode("sphere", problem, "float")
    assert got.result.status == "miss" and got.result.crossings.items == ()
    keys = [s.key for s in got.derivation.steps]
    assert keys == ["mode-float", "mode-float-uncertain-tangent", "sphere-misses"]
    assert mode_info(got)["uncertain"] == ["tangent"]
    exact = solve_in_mode("sphere", problem, "exact")
    assert exact.result.status == "tangent"
    assert exact.result.crossings.items[0].point == Vec3(0, sp.Rational(1, 10), 0)
    adaptive = solve_in_mode("sphere", problem, "adaptive")
    assert mode_info(adaptive)["fell_back"] is True
    assert adaptive.result.status == "tangent"


def test_the_box_naive_kernel_is_scored_on_the_t_it_computes():
    """The reciprocal slab test returns t_in and t_out only: scored on hit or miss, touch and
    the sign of t, its t values on the notes' boxes are right (it was counted wrong on faces it
    does not compute), and it still loses the hard case of a ray lying in a face."""
    from solver.numeric import benchrun

    for workload, problems, wrong in (
        ("notes", benchrun.notes_problems("box"), 0),
        ("hard", benchrun.hard_problems("box"), 1),
    ):
        rows = benchrun.problem_rows("box", workload, problems, geometry=False)
        naive = next(r for r in rows if r.mode == "f64 naive")
        assert (naive.wrong_decisions, naive.problems) == (wrong, len(problems))
