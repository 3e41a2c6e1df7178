"""docs/adding-a-shape.md held to its word: a toy shape defined here (a disc: a plane and a
radius), registered at run time with one call, goes through every path with no table of kinds
anywhere else to add it to: the shape's command (every exact output, --check, --working, a
document, a plot), --json in every mode (its float and bounded forms, never the exact engine),
reflect, the solution graph and the judge, its answer form, practice sets from its generator
(their keys checked) and the commands that take their ids (practice, check, tutor, generate,
exercise show, export moodle), a scene holding it (traced in every mode, rendered), and the
accuracy study (raysolve bench). The one path it does not reach (raysolve solve's question
reader, whose table of shapes is its own) is said, with why, in docs/adding-a-shape.md."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import dataclasses
import json
import re
from dataclasses import dataclass
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
import typer
from typer.testing import CliRunner

from solver import api, modes, practice, problems, registry, words
from solver.answers import read
from solver.check.graph import graph_of
from solver.check.working import Session, check_working
from solver.cli import commands
from solver.cli import solve as solve_cli
from solver.core import bounded as cb
from solver.core import floats as cf
from solver.core.crossings import Crossings, Event, Line
from solver.core.derivation import Working
from solver.core.entities import Ray
from solver.core.exact import T, exact, sign, unit_vec
from solver.core.fate import fate_step
from solver.core.results import Solution
from solver.core.shapes import Plane
from solver.core.vector import Vec3
from solver.core.working import Listing, Sym, eq
from solver.errors import ParseError
from solver.modes import solve_in_mode
from solver.numeric import benchrun, study, ties
from solver.numeric import kinds as study_kinds_module
from solver.numeric.kinds import exactnum as xn
from solver.numeric.kinds import study_kind
from solver.numeric.kinds.entry import StudyKind, bv, float_inputs
from solver.parse import parse_number, parse_vector
from solver.practice import build as practice_build
from solver.practice import key, text
from solver.practice.draft import Draft, vec
from solver.scene import parse_scene, trace_pixel, trace_scene
from solver.scene.picture import render_rgb8
from solver.scene.png import to_rgb8
from solver.scene.trace import trace

LIES_IN, PARALLEL = cf.LINES.index(Line.LIES_IN), cf.LINES.index(Line.PARALLEL)


@dataclass(frozen=True)
class DiscResult:
    crossings: Crossings


@dataclass(frozen=True)
class Disc:
    """The disc of radius² ``r2`` about ``centre`` in the plane with ``normal``."""

    centre: Vec3
    normal: Vec3
    r2: sp.Expr
    kind = "disc"
    solid = False

    @property
    def plane(self) -> Plane:
        return Plane.through(self.centre, self.normal)

    def value_at(self, point: Vec3) -> sp.Expr:
        return self.plane.value_at(point)

    def crossings(self, ray: Ray) -> Crossings:
        found = self.plane.crossings(ray)
        if found.line is not Line.MEETS:
            return Crossings("disc", Line.PARALLEL)
        c = found.items[0]
        if sign((c.point - self.centre).norm2() - self.r2) > 0:
            return Crossings("disc", Line.MISSES)
        return Crossings("disc", Line.MEETS, found.items)

    def normal_at(self, point: Vec3 = None, part: tuple = ()) -> Vec3:
        return unit_vec(self.normal)

    def result(self, ray: Ray, found: Crossings | None = None) -> DiscResult:
        return DiscResult(found if found is not None else self.crossings(ray))

    def math(self):
        r2 = sp.Symbol("r") ** 2
        return Listing(
            (eq(Sym("C", True), self.centre), eq(Sym("n", True), self.normal), eq(r2, self.r2))
        )

    def outline(self, ray: Ray, found: Crossings):
        return self.plane.outline(ray, self.plane.crossings(ray))

    def extent(self):
        return (self.centre,), sp.sqrt(self.r2)

    def floats(self, dtype=None) -> DiscFloats:
        return DiscFloats(self, dtype)

    def bounded(self) -> DiscBounded:
        return DiscBounded(self)


class DiscFloats:
    """The disc in float64: its plane's form, then |P − C|² ≤ r² (a rim within the rounding
    is named 'edge'); a line in its plane is parallel to it, as exactly."""

    m = 1

    def __init__(self, disc: Disc, dtype=None):
        self.plane = disc.plane.floats(dtype)
        self.c, self.r2 = cf.vec(disc.centre, self.plane.dtype), float(disc.r2)
        self.near = True

    def hits(self, O, D, leaving=None, part=None):
        O, D = cf.rows(O), cf.rows(D)
        self.plane.near = self.near
        out = self.plane.hits(O, D, leaving, part)
        d2 = cf.dot(O + out.t[:, :1] * D - self.c, O + out.t[:, :1] * D - self.c)
        meets = out.line == cf.LINES.index(Line.MEETS)
        outside = meets & (d2 > self.r2)
        out.t[:, 0] = np.where(outside, np.nan, out.t[:, 0])
        out.event[:, 0] = np.where(outside, cf.NONE, out.event[:, 0])
        out.line[:] = np.where(outside, cf.LINES.index(Line.MISSES), out.line)
        out.line[:] = np.where(out.line == LIES_IN, PARALLEL, out.line)
        if self.near:
            rim = meets & (np.abs(d2 - self.r2) <= cf.NEAR * (d2 + self.r2))
            out.why = cf.near(out.why, rim, "edge")
        return out

    def normals(self, P, part):
        return self.plane.normals(P, part)


class DiscBounded:
    """The same in bounded floats: certain unless the sign of |P − C|² − r² is not ('part')."""

    m = 1

    def __init__(self, disc: Disc):
        self.plane = disc.plane.bounded()
        self.c, self.r2 = cb.bvec(disc.centre), cb.bounded(disc.r2)

    def hits(self, O, D, leaving=None, part=None):
        h = self.plane.hits(O, D, leaving, part)
        offset = O + D.scale(cb.Bounded(h.t.v[:, 0], h.t.e[:, 0])) - self.c
        s = cb.sign3(offset.dot(offset) - self.r2)
        meets = h.line == cf.LINES.index(Line.MEETS)
        outside, unsure = meets & (s == 1), meets & (s == 2)
        line = np.where(outside, cf.LINES.index(Line.MISSES), h.line)
        return cb.BoundedHits(
            cb.Bounded(np.where(outside[:, None], np.nan, h.t.v), h.t.e),
            np.where(outside[:, None], cf.NONE, h.event),
            h.part,
            np.where(line == LIES_IN, PARALLEL, line),
            h.certain & ~unsure,
            np.where(h.certain & unsure, "part", h.why),
        )

    def normals(self, P, part):
        return self.plane.normals(P, part)


def parse_disc(text: str) -> Disc:
    """'centre (0, 0, 0) normal (0, 0, 1) radius² 4' (no eval: the parser's own readers)."""
    try:
        _, rest = text.split("centre", 1)
        centre, rest = rest.split("normal", 1)
        normal, r2 = rest.split("radius²", 1)
    except ValueError:
        raise ParseError(
            "write a disc as 'centre (a, b, c) normal (p, q, r) radius² k'", text, 1
        ) from None
    return Disc(
        parse_vector(centre.strip()), parse_vector(normal.strip()), exact(parse_number(r2.strip()))
    )


def solve_disc(ray: Ray, disc: Disc) -> Solution:
    found = disc.crossings(ray)
    w = Working("disc", ray=ray, disc=disc)
    w.step("disc-plane", eq(Sym("n", True), disc.normal))
    result = DiscResult(found)
    conclude(w, ray, disc, result)
    return Solution("disc", {"ray": ray, "disc": disc}, result, w.done())


def conclude(w: Working, ray: Ray, disc: Disc, result: DiscResult) -> None:
    fate_step(w, ray, result.crossings)


#: the cases of a practice set of discs at each level (as docs/practice.md gives the shapes')
CASES = {
    "easy": ("inside",),
    "notes": ("inside", "rim"),
    "hard": ("inside", "rim", "outside", "behind"),
}


def draw_disc(d, level: str) -> Draft | None:
    """A disc problem built backwards from its answer: a centre C, a normal along an axis, a
    radius r, the point Q where the ray meets its plane (inside the disc, on its rim, or beyond
    it), a direction v and t; the start is P0 = Q − t·v (reversed, for the line's crossing
    behind the start)."""
    case = d.choice(CASES[level])
    axis = d.below(3)
    c = [d.between(-3, 3) for _ in range(3)]
    r = d.between(2, 4)
    q = list(c)
    q[(axis + 1) % 3] += d.sign() * {"inside": d.below(r), "rim": r}.get(case, r + 1)
    v = [d.between(-2, 2) for _ in range(3)]
    v[axis] = d.nonzero(-2, 2)
    t = Fraction(d.between(1, 4)) if level == "easy" else Fraction(d.between(1, 8), 2)
    p0 = [a - t * b for a, b in zip(q, v, strict=True)]
    if case == "behind":
        v = [-b for b in v]
    normal = [int(i == axis) for i in range(3)]
    disc = f"centre {text.vector(c)} normal {text.vector(normal)} radius² {r * r}"
    inputs = {"ray": text.ray(p0, v), "disc": disc}
    return Draft(case, inputs, {"first": vec(*q) if case in ("inside", "rim") else "none"})


# --- its entry in the accuracy study (raysolve bench): rays against a disc of doubles -------


def _study_disc(obj: dict) -> Disc:
    """The disc whose numbers are exactly these doubles."""
    return Disc(xn.vec(obj["centre"]), xn.vec(obj["normal"]), sp.Rational(float(obj["r2"])))


def _study_random(rng: np.random.Generator, per: int, spread) -> tuple:
    """A disc, and rays from anywhere towards points about it (so some meet it, some miss)."""
    centre, r = spread(3), abs(float(spread(()))) + 1e-3
    target = centre + rng.normal(size=(per, 3)) * r
    return spread((per, 3)), target, {"centre": centre, "normal": rng.normal(size=3), "r2": r * r}


def _study_floats(b, mode: str) -> tuple:
    if mode == "naive":  # the plane's textbook t, then the radius test as written
        form = b.shape.floats()
        (t,) = form.plane.naive(b.O, b.D)
        d2 = cf.dot(b.O + t[:, None] * b.D - form.c, b.O + t[:, None] * b.D - form.c)
        return (np.where(d2 <= form.r2, t, np.nan),)
    form, O, D = float_inputs(b, mode)
    return (form.hits(O, D).t[:, 0],)


def _study_bounded(b) -> tuple:
    h = b.shape.bounded().hits(bv(b.O), bv(b.D))
    return (h.t.v[:, 0],), h.certain


def _study_codes(vals: tuple, b) -> tuple:
    """0 where it misses, else 10·sign(n·v) + sign(t) + 2 (as the plane's), and t."""
    (t,) = vals
    nd = b.D @ np.asarray(b.obj["normal"], dtype=np.float64)
    code = np.where(np.isnan(t), 0, 10 * np.sign(nd) + np.sign(np.nan_to_num(t)) + 2)
    return code.astype(int), t[:, None]


def _decided(o, d, obj, num, dot) -> tuple:
    """The decision and t in the arithmetic ``num`` (Fraction, or mpmath's mpf)."""
    n, c = obj["normal"], obj["centre"]
    nd = dot(n, d)
    if nd == 0:
        return 0, [np.nan]
    t = (dot(n, c) - dot(n, o)) / nd
    off = [num(a) + t * num(v) - num(x) for a, v, x in zip(o, d, c, strict=True)]
    if sum(x * x for x in off) > num(obj["r2"]):
        return 0, [np.nan]
    return 10 * xn.sign(nd) + xn.sign(t) + 2, [t]


def _study_exact(o, d, obj) -> tuple:
    return _decided(o, d, obj, xn.fr, xn.fdot)


def _study_peer(o, d, obj) -> tuple:
    def mdot(a, b):
        return sum(mpmath.mpf(float(x)) * mpmath.mpf(float(y)) for x, y in zip(a, b, strict=True))

    code, (t,) = _decided(o, d, obj, lambda x: mpmath.mpf(float(x)), mdot)
    return code, [+t if code else t]


def _study_from(problem: dict) -> tuple:
    disc = problem["disc"]
    obj = {
        "centre": modes.floats(disc.centre)[0],
        "normal": modes.floats(disc.normal)[0],
        "r2": float(sp.N(disc.r2, 20)),
    }
    return (*xn.ray_doubles(problem), obj)


def _study_to(b, i: int) -> dict:
    return {"ray": Ray(xn.vec(b.O[i]), xn.vec(b.D[i])), "disc": _study_disc(b.obj)}


def _study_solution(r) -> tuple:
    if not r.crossings.items:
        return 0, [np.nan]
    (c,) = r.crossings.items
    return 10 * (-1 if c.event is Event.FRONT else 1) + sign(c.t) + 2, [float(sp.N(c.t, 20))]


def _study_hard() -> list[dict]:
    """A ray onto its rim: |P − C|² = r² exactly."""
    return [{"ray": Ray(Vec3(2, 0, 5), Vec3(0, 0, -1)), "disc": parse_disc(DISC)}]


STUDY = StudyKind(
    name="disc",
    exact_shape=_study_disc,
    random=_study_random,
    big_obj=None,
    floats=_study_floats,
    bounded=_study_bounded,
    codes=_study_codes,
    exact=_study_exact,
    peer=_study_peer,
    unit_values=False,
    from_problem=_study_from,
    to_problem=_study_to,
    solution_codes=_study_solution,
    hard=_study_hard,
)


DISC = "centre (0, 0, 0) normal (0, 0, 1) radius² 4"
RAY = "(1, 0, 5) + t(0, 0, -1)"
WORDS = {
    "titles": {"disc": "A ray and a disc", "reflect-disc": "A ray reflected off a disc"},
    "steps": {
        "disc-plane": "The disc lies in the plane through C with normal n:",
        "reflect-disc-normal": "The unit normal of the disc:",
        "reflect-disc-no-hit": "The ray never meets the disc, so nothing is reflected.",
    },
    "shape-nouns": {"disc": "disc"},
    "practice-questions": {"disc": "Find where the ray {ray} meets the disc {typed_disc}."},
    "practice-titles": {"disc": "a ray and a disc"},
}
COIN = """
[[object]]
name = "coin"
disc = "centre (0, 0, 0) normal (0, 0, 1) radius² 4"
material = "mirror"
"""
FLOOR = """
[[object]]
name = "floor"
plane = "z = -3"
colour = [0.9, 0.1, 0.1]
"""
SCENE = f"""
ray = "{RAY}"
max_bounces = 2
[camera]
eye = "(0, 3, 12)"
look_at = "(0, 0, 0)"
[[light]]
position = "(4, 6, 6)"
{COIN}{FLOOR}"""


@pytest.fixture
def disc():
    """The disc registered (its one line) and its words added, then taken out again."""
    kind = registry.Kind(
        "disc",
        Disc,
        parse_disc,
        solve_disc,
        conclude,
        DISC,
        RAY,
        "Where a ray meets a disc",
        practice=draw_disc,
        study=STUDY,
    )
    table = words.wording()
    saved = {k: dict(v) for k, v in table.items()}
    before = dict(registry.SHAPES), dict(problems.KINDS)
    made = dict(commands._registries)  # the app's command groups built so far (see below)
    for section, entries in WORDS.items():
        table.setdefault(section, {}).update(entries)
    problems.register_shape(kind)
    try:
        yield kind
    finally:
        registry.SHAPES.clear()
        registry.SHAPES.update(before[0])
        problems.KINDS.clear()
        problems.KINDS.update(before[1])
        table.clear()
        table.update(saved)
        practice_build.forget()
        # a command group the app built while the disc was registered (the tutor's and reflect's
        # shape options) holds it: built again without it by the next test that asks
        commands._registries.clear()
        commands._registries.update(made)


def _app(kind) -> typer.Typer:
    """The disc's command and ``reflect``, built as the raysolve app builds them."""
    app = typer.Typer()
    solve_cli._shape_command(app, kind)
    solve_cli._reflect_command(app)
    return app


def _run(kind, *args: str, input: str | None = None, ray: str = RAY):
    base = ["disc", "--ray", ray, "--disc", DISC]
    return CliRunner().invoke(_app(kind), [*base, *args], input=input)


def _raysolve(*args: str, input: str | None = None):
    """The raysolve app itself (its practice, check, tutor, export, trace and render read the
    registry when they run)."""
    from solver.cli.app import app

    return CliRunner().invoke(app, list(args), input=input)


def test_the_command_solves_it_with_every_exact_output(disc, tmp_path):
    shown = _run(disc)
    assert shown.exit_code == 0, shown.output
    assert "The disc lies in the plane through C with normal n:" in shown.output
    data = json.loads(_run(disc, "--json").output)
    assert data["kind"] == "disc"
    assert data["ray"] == "hits"
    assert [c["t"] for c in data["crossings"]] == ["5"]
    assert [c["event"] for c in data["crossings"]] == ["front"]
    for fmt in ("md", "tex", "html"):
        out = tmp_path / f"disc.{fmt}"
        done = _run(disc, "--format", fmt, "-o", str(out), "--no-diagrams")
        assert done.exit_code == 0, done.output
        assert "disc" in out.read_text(encoding="utf-8").lower()
    plotted = _run(disc, "--plot", str(tmp_path / "disc.svg"))
    assert plotted.exit_code == 0, plotted.output
    assert (tmp_path / "disc.svg").read_text(encoding="utf-8").startswith("<?xml")


#: rays and what the exact engine finds: (ray, fate, t, point)
RAYS = [
    (RAY, "hits", 5, (1, 0, 0)),  # from the front, inside the disc
    ("(1, 0, -2) + t(0, 1/2, 1)", "hits", 2, (1, 1, 0)),  # from the back
    ("(1, 0, -1) + t(0, 0, -1)", "behind", -1, (1, 0, 0)),  # the line's, behind the start
    ("(3, 0, 5) + t(0, 0, -1)", "misses", None, None),  # its plane, beyond the radius
    ("(1, 0, 5) + t(1, 0, 0)", "parallel", None, None),
]


@pytest.mark.parametrize(("ray", "fate", "t", "point"), RAYS)
def test_json_in_every_mode_gives_the_exact_values(disc, ray, fate, t, point):
    exact = api.solve_text("disc", ray=ray, disc=DISC).result.crossings
    assert exact.fate() == fate
    assert [c.t for c in exact] == ([] if t is None else [t])
    assert [c.point for c in exact] == ([] if point is None else [Vec3(*point)])
    for mode in ("exact", "float", "adaptive"):
        done = _run(disc, "--mode", mode, "--json", ray=ray)
        assert done.exit_code == 0, done.output
        data = json.loads(done.stdout)
        assert data["ray"] == fate
        assert [c["where"] for c in data["crossings"]] == [c.where.value for c in exact]
        assert [c["event"] for c in data["crossings"]] == [c.event.value for c in exact]
        if mode == "exact":
            assert [c["t"] for c in data["crossings"]] == [str(c.t) for c in exact]
            assert [c["point"] for c in data["crossings"]] == [
                [str(x) for x in c.point] for c in exact
            ]
            continue
        assert data["mode"]["mode"] == mode and data["mode"]["fell_back"] is False
        assert data["steps"][0]["key"] == f"mode-{mode}"
        for got, want in zip(data["crossings"], exact, strict=True):
            assert got["t_float"] == pytest.approx(float(want.t), abs=1e-12)
            assert got["point_float"] == pytest.approx([float(x) for x in want.point], abs=1e-12)


def test_on_its_rim_float_says_it_is_unsure_and_adaptive_asks_the_exact_engine(disc):
    rim = "(2, 0, 5) + t(0, 0, -1)"  # |P − C|² = r² exactly: it meets the disc, on its edge
    assert api.solve_text("disc", ray=rim, disc=DISC).result.crossings.first_hit.point == Vec3(
        2, 0, 0
    )
    floats = json.loads(_run(disc, "--mode", "float", "--json", ray=rim).stdout)
    assert floats["mode"]["uncertain"] == ["edge"]
    assert floats["first_hit"]["point_float"] == [2.0, 0.0, 0.0]
    adaptive = json.loads(_run(disc, "--mode", "adaptive", "--json", ray=rim).stdout)
    assert adaptive["mode"] == {
        "mode": "adaptive",
        "fell_back": True,
        "reason": "part",
        "bound": None,
    }
    assert adaptive["first_hit"]["point"] == ["2", "0", "0"]


@pytest.mark.parametrize("mode", ["float", "adaptive"])
def test_a_float_mode_never_calls_the_exact_engine(disc, mode, monkeypatch):
    def boom(*args, **kw):
        raise AssertionError("solved exactly in a float mode")

    registry.SHAPES["disc"] = dataclasses.replace(disc, solve=boom)  # the fixture restores it
    monkeypatch.setattr(Disc, "crossings", boom)
    monkeypatch.setattr(Plane, "crossings", boom)
    for kind in ("disc", "reflect-disc"):
        solution = api.solve_text(kind, mode=mode, ray=RAY, disc=DISC)
        assert solution.derivation.steps[0].key == f"mode-{mode}"
    assert [float(c) for c in solution.result.reflected] == [0.0, 0.0, 1.0]


def test_without_float_forms_a_float_mode_says_so(disc, monkeypatch):
    monkeypatch.delattr(Disc, "floats")
    monkeypatch.delattr(Disc, "bounded")
    for mode in ("float", "adaptive"):
        done = _run(disc, "--mode", mode, "--json")
        assert done.exit_code == 2
        assert json.loads(done.stdout)["error"]["message"] == (
            f"a disc has no {mode} form: solve it with --mode exact"
        )


def test_a_miss_is_read_from_its_crossings(disc):
    found = api.solve_text("disc", ray="(3, 0, 5) + t(0, 0, -1)", disc=DISC)
    assert found.result.crossings.fate() == "misses"
    assert problems.of("disc").answer.sentence(found)[0] == "shape-misses"


def test_check_and_working_judge_it(disc):
    right = _run(disc, "--check", "(1, 0, 0)")
    assert right.exit_code == 0, right.output
    assert _run(disc, "--check", "(2, 0, 0)").exit_code == 1
    data = json.loads(_run(disc, "--check", "t = 5", "--json").output)
    assert data["correct"] is True
    working = _run(disc, "--working", "-", "--json", input="t = 5\nP = (1, 0, 0)\n")
    lines = json.loads(working.output)["lines"]
    assert [line["verdict"] for line in lines] == ["follows", "follows"]
    solution = api.solve_text("disc", ray=RAY, disc=DISC)
    check = check_working(solution, "5 - t = 0\nt = 5\nP = (1, 0, 1)\n")
    assert [c.verdict for c in check.lines] == ["follows", "follows", "wrong"]


def test_its_graph_and_the_tutor_session_come_from_its_crossings(disc):
    solution = api.solve_text("disc", ray=RAY, disc=DISC)
    graph = graph_of(solution)
    assert graph.get("t") == (5,)
    assert graph.get("side") == "front"
    assert graph.get("equation") == 5 - T  # its surface function at P(t), as for any shape
    session = Session(solution)
    assert session.next_unreached().name == "P(t)"
    session.judge("t = 5")
    assert session.next_unreached().name == "points"


def test_a_reflection_off_it(disc):
    solution = problems.solve_exact(
        "reflect-disc", api.problem_of("reflect-disc", ray=RAY, disc=DISC)[1]
    )
    assert solution.result.reflected == Vec3(0, 0, 1)
    assert solution.result.crossings.fate() == "hits"
    check = check_working(solution, "n = (0, 0, 1)\nR = (0, 0, 1)\n")
    assert [c.verdict for c in check.lines] == ["follows", "follows"]


@pytest.mark.parametrize("mode", ["exact", "float", "adaptive"])
def test_the_reflect_command_takes_it_as_the_mirror_in_every_mode(disc, mode):
    ray = "(1, 0, -2) + t(0, 1/2, 1)"  # from the back: R = v/|v| turned about the normal
    done = CliRunner().invoke(
        _app(disc), ["reflect", "--ray", ray, "--disc", DISC, "--mode", mode, "--json"]
    )
    assert done.exit_code == 0, done.output
    out = json.loads(done.stdout)
    exact = api.solve_text("reflect", ray=ray, disc=DISC).result
    assert exact.reflected == Vec3(0, 1 / sp.sqrt(5), -2 / sp.sqrt(5))
    assert out["status"] == "reflected"
    if mode == "exact":
        assert out["reflected"] == [str(c) for c in exact.reflected]
    else:
        assert out["reflected_float"] == pytest.approx([float(c) for c in exact.reflected])


def test_its_answer_form_gives_the_key_and_the_moodle_blanks(disc):
    solution = api.solve_text("disc", ray=RAY, disc=DISC)
    form = problems.of("disc").answer
    assert form.sentence(solution)[0] == "shape-hits"
    asks = form.blanks(solution)
    assert [a.vector for a in asks] == [Vec3(1, 0, 0)]


# --- practice: its generator, through the registry ---------------------------------------


def _key_is_right(ex) -> None:
    """The key's parts are what the exact engine finds for the input, and what the disc's own
    geometry says: the first point is on the ray ahead, in the disc's plane, within its radius."""
    solution = api.solve_text("disc", **ex.input)
    found = solution.result.crossings
    assert ex.answer == key.texts(key.parts(solution))
    disc = solution.problem["disc"]
    ray = solution.problem["ray"]
    first = read("first", ex.answer["first"])
    if first == "none":
        assert ex.answer["status"] == "miss"
        assert found.first_hit is None
        return
    assert ex.answer["status"] == "hit"
    (t,) = read("roots", ex.answer["roots"])
    assert t > 0 and ray.origin + ray.direction * t == first
    assert disc.normal.dot(first - disc.centre) == 0
    assert (first - disc.centre).norm2() <= disc.r2
    assert found.first_hit.point == first and found.first_hit.t == t


def test_a_practice_set_of_discs_at_every_level(disc):
    assert "disc" in practice.kinds()
    cases = {}
    for level in ("easy", "notes", "hard"):
        for ex in practice.practice_set("disc", level, seed=3, count=8):
            assert ex.kind == "disc" and ex.id.startswith(f"practice-disc-{level}-s3-")
            _key_is_right(ex)
            assert practice.lookup(ex.id).input == ex.input  # the id rebuilds it
            cases.setdefault(level, set()).add(ex.answer["status"])
    assert cases["easy"] == {"hit"} and cases["hard"] == {"hit", "miss"}
    first = practice.problem("disc", "easy", 1, 1)
    assert first.input == {
        "ray": "(0, 2, -1) + t(-2, 2, -1)",
        "disc": "centre (-2, 3, -2) normal (1, 0, 0) radius² 4",
    }
    assert first.answer == {
        "status": "hit",
        "roots": "1",
        "points": "(-2, 4, -2)",
        "first": "(-2, 4, -2)",
    }
    assert first.question == (
        "Find where the ray P = (0, 2, −1) + t(−2, 2, −1) meets the disc centre (−2, 3, −2) "
        "normal (1, 0, 0) radius² 4."
    )


def test_the_practice_command_prints_a_sheet_and_its_key(disc, tmp_path):
    done = _raysolve("practice", "disc", "--count", "3", "--seed", "1", "--level", "easy", "--json")
    assert done.exit_code == 0, done.output
    sheet = json.loads(done.stdout)
    assert sheet["kind"] == "disc"
    assert [p["id"] for p in sheet["problems"]] == [f"practice-disc-easy-s1-{i}" for i in (1, 2, 3)]
    assert sheet["problems"][0]["answer"]["first"] == "(-2, 4, -2)"
    assert sheet["problems"][0]["summary"] == (
        "Answer: the ray meets the disc first at (-2, 4, -2) (t = 1)."
    )
    for p in sheet["problems"]:
        _key_is_right(practice.lookup(p["id"]))
    answers = tmp_path / "key.md"
    sheet_md = tmp_path / "sheet.md"
    args = ("practice", "disc", "--count", "2", "--seed", "1", "--level", "easy")
    done = _raysolve(*args, "-o", str(sheet_md), "--answers", str(answers), "--no-diagrams")
    assert done.exit_code == 0, done.output
    assert sheet_md.read_text(encoding="utf-8").splitlines()[3] == (
        r"   Find where the ray $\vec{P} = (0, 2, -1) + t(-2, 2, -1)$ meets the disc centre "
        "(−2, 3, −2) normal (1, 0, 0) radius² 4."
    )
    key_md = answers.read_text(encoding="utf-8")
    assert "**Answer: the ray meets the disc first at $(-2, 4, -2)$ ($t = 1$).**" in key_md


def test_its_practice_ids_go_through_check_tutor_generate_and_the_moodle_export(disc):
    pid = "practice-disc-easy-s1-1"
    assert _raysolve("check", pid, "(-2, 4, -2)").exit_code == 0
    wrong = _raysolve("check", pid, "(-2, 4, -1)")
    assert wrong.exit_code == 1 and "the z-coordinate is wrong" in wrong.output
    tutored = _raysolve("tutor", pid, "--plain", input="t = 1\nP = (-2, 4, -2)\n")
    assert tutored.exit_code == 0, tutored.output
    assert "Answer: t = 1." in tutored.output
    shown = _raysolve("exercise", "show", pid)
    assert shown.exit_code == 0 and "radius² 4." in shown.output
    # a kind with no section of the notes: its title alone, not "(§, …)"
    assert (
        shown.output.splitlines()[0]
        == "practice-disc-easy-s1-1  (Practice 1: a ray and a disc (easy))"
    )
    generated = _raysolve("generate", pid, "-f", "md", "--no-diagrams")
    assert "The ray itself meets it first at $(-2, 4, -2)$, when $t = 1$." in generated.output
    for args in ([pid], ["--practice", "disc", "--level", "easy", "--seed", "1", "--count", "1"]):
        quiz = _raysolve("export", "moodle", *args, "--solution", "text")
        assert quiz.exit_code == 0, quiz.output
        blanks = re.findall(r"\{1:NUMERICAL:=(-?\d+):0#", quiz.output)
        assert blanks == ["-2", "4", "-2"]  # the point where the ray meets it


# --- scenes: read through its registry line, traced through its forms ---------------------


def test_a_scene_with_a_disc_traced_in_every_mode(disc, tmp_path):
    sc = parse_scene(SCENE)
    assert [p.shape.kind for p in sc.primitives] == ["disc", "plane"]
    exact = api.solve_text("disc", ray=RAY, disc=DISC).result.crossings.first_hit
    traced = trace_scene(sc)
    first, back = traced.segments[0], traced.segments[1]
    assert first.hit.name == "coin" and (first.t, first.point) == (exact.t, exact.point)
    assert first.normal == Vec3(0, 0, 1) and back.direction == Vec3(0, 0, 1)
    assert back.hit is None  # straight back up, past the floor below
    for mode in ("float", "adaptive"):
        got = trace(sc, sc.ray, mode)
        assert got.fallback is None
        assert [s.hit.name if s.hit else None for s in got.segments] == ["coin", None]
        assert float(got.segments[0].t) == float(exact.t)
    path = tmp_path / "coin.toml"
    path.write_text(SCENE, encoding="utf-8")
    out = json.loads(_raysolve("trace", str(path), "--json").stdout)
    assert (out["segments"][0]["hit"], out["segments"][0]["t"]) == ("coin", "5")


def test_a_scene_with_a_disc_renders_it(disc, tmp_path):
    sc = parse_scene(SCENE)
    picture = render_rgb8(sc, (9, 9))
    centre = trace_pixel(sc, 4, 4, (9, 9))  # towards (0, 0, 0), the disc's centre
    assert centre.segments[0].hit.name == "coin"
    assert centre.segments[0].point == Vec3(0, 0, 0)
    assert (picture[4, 4] == to_rgb8(np.array([float(c) for c in centre.colour]))).all()
    floor = trace_pixel(parse_scene(SCENE.replace(COIN, "")), 4, 4, (9, 9))
    assert floor.segments[0].hit.name == "floor"  # without the disc, that pixel is the floor's
    assert floor.colour != centre.colour
    path = tmp_path / "coin.toml"
    path.write_text(SCENE, encoding="utf-8")
    done = _raysolve("render", str(path), "-o", str(tmp_path / "coin.png"), "--size", "9x9")
    assert done.exit_code == 0, done.output
    assert (tmp_path / "coin.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- the accuracy study: its entry, through the registry ----------------------------------


def test_the_study_has_it_and_its_references_and_the_engine_decide_alike(disc):
    assert "disc" in study.KINDS and "disc" not in ties.KINDS  # no near-tie workload
    assert study_kind("disc") is STUDY
    batches = study.random_batches("disc", 400, np.random.default_rng(7))
    codes = np.concatenate([study.exact_reference(b)[0] for b in batches])
    assert set(codes.tolist()) == {0, -9, -7, 11, 13}  # misses, and the line's t on both sides
    for b in batches[:8]:
        for i in range(len(b.O)):
            problem = STUDY.to_problem(b, i)
            O, D, obj = STUDY.from_problem(problem)
            assert np.array_equal(O[0], b.O[i]) and np.array_equal(D[0], b.D[i])
            assert STUDY.exact_shape(obj) == b.shape
            want, values = study.exact_values("disc", b.O[i], b.D[i], b.obj)
            got, _ = benchrun.codes_from_solution(solve_in_mode("disc", problem, "exact"))
            assert got == want == study.mp_solve("disc", b.O[i], b.D[i], b.obj)[0]
        out, certain = study.adaptive_mode(b)
        got, _ = study._codes("disc", out, b)
        assert (got[certain] == study.exact_reference(b)[0][certain]).all()


def test_the_bench_measures_it(disc):
    rows = list(
        benchrun.random_rows("disc", 200, 2000, np.random.default_rng(1), lambda: None, 2, False, 1)
    )
    by_mode = {r.mode: r for r in rows}
    assert set(by_mode) >= {
        "exact",
        "adaptive",
        "f64 stable",
        "f64 naive",
        "f32 stable",
        "mpmath 50d",
    }
    assert by_mode["adaptive"].wrong_decisions == 0 and by_mode["adaptive"].problems == 200
    assert by_mode["f64 stable"].max_rel_error < 1e-9 < by_mode["f32 stable"].max_rel_error
    hard = {r.mode: r for r in benchrun.problem_rows("disc", "hard", STUDY.hard(), False)}
    assert hard["adaptive"].fallbacks == 1 and hard["adaptive"].wrong_decisions == 0


def test_raysolve_bench_measures_it(disc, monkeypatch):
    """The command itself, on the disc alone (the study's table narrowed to its entry)."""
    monkeypatch.setattr(study_kinds_module, "study_kinds", lambda: {"disc": STUDY})
    done = _raysolve("bench", "--quick", "--json")
    assert done.exit_code == 0, done.output
    rows = json.loads(done.stdout)["rows"]
    assert {r["kind"] for r in rows} == {"disc"}
    assert {r["workload"] for r in rows} == {"notes", "random", "hard"}
    assert {r["problems"] for r in rows if r["workload"] == "notes"} == {0}  # the notes: no disc
    adaptive = {r["workload"]: r for r in rows if r["mode"] == "adaptive"}
    assert adaptive["random"]["wrong_decisions"] == adaptive["hard"]["wrong_decisions"] == 0
    assert adaptive["random"]["problems"] == 200 and adaptive["hard"]["fallbacks"] == 1
