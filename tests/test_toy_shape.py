"""docs/adding-a-shape.md held to its word: a toy shape defined here (a disc: a plane and a
radius), registered at run time with one call, goes through the shape's command (every exact
output, --check, --working, a document, a plot), a reflection off it, the solution graph and
the judge, its answer form (the practice key's sentence, the Moodle blanks) — with no table
of kinds anywhere else to add it to. What it does not reach (float and adaptive modes, which
need its float forms; practice sheets, which draw problems of the notes' kinds; scenes, which
read objects through their own readers) is said in docs/adding-a-shape.md."""

from __future__ import annotations

import json
from dataclasses import dataclass

import pytest
import sympy as sp
import typer
from typer.testing import CliRunner

from solver import api, problems, registry, words
from solver.check.graph import graph_of
from solver.check.working import Session, check_working
from solver.cli import solve as solve_cli
from solver.core.crossings import Crossings, Line
from solver.core.derivation import Working
from solver.core.entities import Ray
from solver.core.exact import T, exact, sign, unit_vec
from solver.core.fate import fate_step
from solver.core.results import Solution
from solver.core.shapes import Plane
from solver.core.vector import Vec3
from solver.core.working import Listing, Sym, eq
from solver.errors import ParseError
from solver.parse import parse_number, parse_vector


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
}


@pytest.fixture
def disc():
    """The disc registered (its one line) and its words added, then taken out again."""
    kind = registry.Kind(
        "disc", Disc, parse_disc, solve_disc, conclude, DISC, RAY, "Where a ray meets a disc"
    )
    table = words.wording()
    saved = {k: dict(v) for k, v in table.items()}
    before = dict(registry.SHAPES), dict(problems.KINDS)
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


def _app(kind) -> typer.Typer:
    app = typer.Typer()
    solve_cli._shape_command(app, kind)
    return app


def _run(kind, *args: str, input: str | None = None):
    base = ["--ray", RAY, "--disc", DISC]
    return CliRunner().invoke(_app(kind), [*base, *args], input=input)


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


def test_float_modes_need_its_float_forms(disc):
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


def test_its_answer_form_gives_the_key_and_the_moodle_blanks(disc):
    solution = api.solve_text("disc", ray=RAY, disc=DISC)
    form = problems.of("disc").answer
    assert form.sentence(solution)[0] == "shape-hits"
    asks = form.blanks(solution)
    assert [a.vector for a in asks] == [Vec3(1, 0, 0)]
