"""Every number the catalogue quotes in an erratum or a note, recomputed with the engine.

Each erratum (what the notes print, what is right, and why) and each note is split into
claims: a piece of its text and the numbers in it, each with the engine's value (or the notes'
printed value, where the text quotes the notes). A number is compared exactly, or, for a decimal
the text gives as approximate (``Near``), to the digits it shows. Every digit of every erratum and
note must belong to a checked claim, so a number added later without a check fails here.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import pytest
import sympy as sp
from sympy.logic.boolalg import BooleanAtom

from solver import answers, catalogue, parse
from solver.core.exact import T
from solver.core.shapes.sphere_working import quadratic
from solver.core.vector import Vec3

Fn = Callable[["Ctx"], Any]


@dataclass(frozen=True)
class Near:
    """A decimal the text gives to as many places as it shows (≈ 4.857, about 0.554)."""

    value: Any


class Ctx:
    """One exercise solved: the engine's answer parts (``e``), the notes' printed ones (``p``)."""

    def __init__(self, exercise_id: str):
        self.ex = catalogue.get(exercise_id)
        self.solution = self.ex.solve()
        self.problem = self.solution.problem

    def e(self, name: str) -> Any:
        return answers.expected(self.solution, name)

    def p(self, name: str) -> Any:
        return answers.read(name, self.ex.printed[name])

    @property
    def ray(self):
        return self.problem["ray"]

    def crossing(self, axis: int, value: Any) -> sp.Expr:
        """t where the line meets the plane x_axis = value."""
        return (value - self.ray.origin[axis]) / self.ray.direction[axis]


def face(axis: int, value: Any) -> frozenset:
    return frozenset({(axis, sp.sympify(value))})


def lo(c: Ctx, axis: int) -> Any:
    return c.problem["box"].lo[axis]


def hi(c: Ctx, axis: int) -> Any:
    return c.problem["box"].hi[axis]


def notes_quadratic(c: Ctx) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """a, b, c of the sphere's quadratic divided by their common factor, as the notes write it."""
    a, b, k = quadratic(c.ray, c.problem["sphere"])
    g = sp.gcd_list([a, b, k])
    return a / g, b / g, k / g


def discriminant(c: Ctx) -> sp.Expr:
    a, b, k = notes_quadratic(c)
    return b**2 - 4 * a * k


def two_n_dot_l(c: Ctx) -> sp.Expr:
    return 2 * c.solution.result.n_dot_l


# (exercise id, erratum field or "note") → [(a piece of the text, [(a number in it, its value)])]
CLAIMS: dict[tuple[str, str], list[tuple[str, list[tuple[str, Fn]]]]] = {
    ("box-example-1", "note"): [
        ("with v₁ < 0", [("v₁ < 0", lambda c: c.ray.direction[0] < 0)]),
        (
            "(here x = 9 > 5)",
            [("x = 9", lambda c: face(0, c.ray.origin[0])), ("5", lambda c: hi(c, 0))],
        ),
        ("meets x = 5 first and may enter there", [("x = 5", lambda c: c.e("entry_faces"))]),
        ("meets only x = 0 ahead of it", [("x = 0", lambda c: face(0, lo(c, 0)))]),
        ("below x = 0", [("x = 0", lambda c: face(0, lo(c, 0)))]),
        (
            "starts on the planes y = 0 and z = 0 (t = 0)",
            [
                ("y = 0", lambda c: face(1, c.ray.origin[1])),
                ("z = 0", lambda c: face(2, c.ray.origin[2])),
                ("t = 0", lambda c: c.crossing(1, lo(c, 1))),
            ],
        ),
        (
            "the faces ahead of it are y = 4 and z = −2: x = 5, y = 4 and z = −2",
            [
                ("x = 5, y = 4 and z = −2", lambda c: c.e("facing")),
                ("y = 4 and z = −2", lambda c: face(1, hi(c, 1)) | face(2, lo(c, 2))),
            ],
        ),
    ],
    ("box-example-2", "direction"): [
        ("v = (0.5, 1, 1)", [("(0.5, 1, 1)", lambda c: c.p("direction"))]),
        ("v = (0.5, 1, −1)", [("(0.5, 1, −1)", lambda c: c.e("direction"))]),
        (
            "P = (1, 3, 5) + t·(0.5, 1, −1)",
            [("(1, 3, 5)", lambda c: c.e("start")), ("(0.5, 1, −1)", lambda c: c.e("direction"))],
        ),
        (
            "(z = 5 − t) uses −1",
            [
                ("5 − t", lambda c: c.ray.origin[2] + c.ray.direction[2] * T),
                ("−1", lambda c: c.ray.direction[2]),
            ],
        ),
    ],
    ("box-example-2", "facing"): [
        ("x = 5 or y = 10 or z = −3", [("x = 5 or y = 10 or z = −3", lambda c: c.p("facing"))]),
        ("x = 5, y = 10 or z = 0", [("x = 5, y = 10 or z = 0", lambda c: c.e("facing"))]),
        ("starts at (1, 3, 5)", [("(1, 3, 5)", lambda c: c.e("start"))]),
        (
            "x = 0 and y = 0 are behind it (t = −2 and t = −3)",
            [
                ("x = 0", lambda c: face(0, lo(c, 0))),
                ("y = 0", lambda c: face(1, lo(c, 1))),
                ("t = −2", lambda c: c.crossing(0, lo(c, 0))),
                ("t = −3", lambda c: c.crossing(1, lo(c, 1))),
            ],
        ),
        (
            "x = 5 (t = 8) and y = 10 (t = 7) are where it may leave",
            [
                ("x = 5", lambda c: face(0, hi(c, 0))),
                ("t = 8", lambda c: c.crossing(0, hi(c, 0))),
                ("y = 10", lambda c: c.e("exit_faces")),
                ("t = 7", lambda c: c.e("exit_t")),
            ],
        ),
        (
            "(z = 5 > 0)",
            [("z = 5", lambda c: face(2, c.ray.origin[2])), ("0", lambda c: hi(c, 2))],
        ),
        (
            "the first z-face it meets is z = 0 (t = 5), where it enters",
            [("z = 0", lambda c: c.e("entry_faces")), ("t = 5", lambda c: c.e("entry_t"))],
        ),
        (
            "it meets z = −3 only at t = 8, after it has left through y = 10",
            [
                ("z = −3", lambda c: face(2, lo(c, 2))),
                ("t = 8", lambda c: c.crossing(2, lo(c, 2))),
                ("y = 10", lambda c: c.e("exit_faces")),
            ],
        ),
    ],
    ("plane-exercise-2", "note"): [
        ("(t = 0)", [("t = 0", lambda c: c.e("t"))]),
        ("its own start, (0, 0, 0)", [("(0, 0, 0)", lambda c: c.e("point"))]),
    ],
    ("sphere-exercise-i", "note"): [
        (
            "(−0·5, −0·5, −4) is at t = −1/2",
            [
                ("(−0·5, −0·5, −4)", lambda c: c.e("points")[0]),
                ("t = −1/2", lambda c: c.e("roots")[0]),
            ],
        ),
        ("meets it only at (2·5, 2·5, 2)", [("(2·5, 2·5, 2)", lambda c: c.e("first"))]),
    ],
    ("sphere-exercise-ii", "note"): [
        (
            "at t = −1/4 and t = −1/12: (0, 0, −1) and (2/3, 2/3, −1/3)",
            [
                ("t = −1/4", lambda c: c.e("roots")[0]),
                ("t = −1/12", lambda c: c.e("roots")[1]),
                ("(0, 0, −1)", lambda c: c.e("points")[0]),
                ("(2/3, 2/3, −1/3)", lambda c: c.e("points")[1]),
            ],
        ),
    ],
    ("reflect-sphere-example-2", "roots"): [
        (
            "t = 4·85 and t = 4",
            [("t = 4·85", lambda c: c.p("roots")[1]), ("t = 4", lambda c: c.p("roots")[0])],
        ),
        (
            "t = 34/7 ≈ 4.857 and t = 4",
            [
                ("t = 34/7", lambda c: c.e("roots")[1]),
                ("4.857", lambda c: Near(c.e("roots")[1])),
                ("t = 4", lambda c: c.e("roots")[0]),
            ],
        ),
        (
            "7t² − 62t + 136 = 0",
            [
                ("7t² − 62t + 136", lambda c: c.e("quadratic")),
                ("= 0", lambda c: all(c.e("quadratic").subs(T, r) == 0 for r in c.e("roots"))),
            ],
        ),
        (
            "t = (62 ± 6)/14",
            [
                ("62", lambda c: -notes_quadratic(c)[1]),
                ("14", lambda c: 2 * notes_quadratic(c)[0]),
                ("6", lambda c: sp.sqrt(discriminant(c))),
            ],
        ),
        (
            "the far root is 34/7 = 4.857…",
            [("34/7", lambda c: c.e("roots")[1]), ("4.857", lambda c: Near(c.e("roots")[1]))],
        ),
        ("4·85 cuts it short", [("4·85", lambda c: c.p("roots")[1])]),
        ("rounds to 4.86", [("4.86", lambda c: Near(c.e("roots")[1]))]),
    ],
    ("reflect-sphere-example-2", "points"): [
        (
            "P(4·85) = (−2·85, −4.55, 5.3)",
            [
                ("4·85", lambda c: c.p("roots")[1]),
                ("(−2·85, −4.55, 5.3)", lambda c: c.p("points")[1]),
            ],
        ),
        (
            "P(34/7) = (−20/7, −32/7, 37/7) ≈ (−2.857, −4.571, 5.286)",
            [
                ("34/7", lambda c: c.e("roots")[1]),
                ("(−20/7, −32/7, 37/7)", lambda c: c.e("points")[1]),
                ("(−2.857, −4.571, 5.286)", lambda c: Near(c.e("points")[1])),
            ],
        ),
        (
            "root 4·85 instead of 34/7",
            [("4·85", lambda c: c.p("roots")[1]), ("34/7", lambda c: c.e("roots")[1])],
        ),
        (
            "(5.3 is not even on the sphere: (−2.85)² + (−4.55)² + 5.3² = 56.915)",
            [
                ("56.915", lambda c: c.p("points")[1].norm2()),
                ("−2.85", lambda c: c.p("points")[1][0]),
                ("−4.55", lambda c: c.p("points")[1][1]),
                ("5.3", lambda c: c.p("points")[1][2]),
                ("is not even on the sphere", lambda c: c.p("points")[1].norm2() != 57),
            ],
        ),
    ],
    ("reflect-sphere-example-2", "start"): [
        ("starts at the point (−2, −2, 7)", [("(−2, −2, 7)", lambda c: c.p("start"))]),
        ("starts at the point (2, 10, 15)", [("(2, 10, 15)", lambda c: c.e("start"))]),
        ("P₀ = (2, 10, 15)", [("(2, 10, 15)", lambda c: c.e("start"))]),
        ("(−2, −2, 7) is where it hits", [("(−2, −2, 7)", lambda c: c.e("first"))]),
    ],
    ("reflect-sphere-example-2", "first"): [
        ("at the point (2, 10, 15) first", [("(2, 10, 15)", lambda c: c.p("first"))]),
        ("at the point (−2, −2, 7) first", [("(−2, −2, 7)", lambda c: c.e("first"))]),
        ("t = 4 is the smaller root", [("t = 4", lambda c: c.e("roots")[0])]),
        (
            "P(4) = (−2, −2, 7)",
            [("(−2, −2, 7)", lambda c: c.e("first")), ("4", lambda c: c.e("roots")[0])],
        ),
        ("(2, 10, 15) is the light source", [("(2, 10, 15)", lambda c: c.e("start"))]),
        (
            "(4 + 100 + 225 = 329 ≠ 57)",
            [
                ("225", lambda c: c.ray.origin[2] ** 2),
                ("329", lambda c: c.ray.origin.norm2()),
                ("100", lambda c: c.ray.origin[1] ** 2),
                ("57", lambda c: c.problem["sphere"].r2),
                ("4", lambda c: c.ray.origin[0] ** 2),
            ],
        ),
    ],
    ("reflect-sphere-example-2", "normal_divisor"): [
        ("n = (−2, −2, 7)/‖v‖", [("(−2, −2, 7)", lambda c: c.e("first"))]),
        (
            "n = (−2, −2, 7)/r = (−2, −2, 7)/√57",
            [("(−2, −2, 7)", lambda c: c.e("first")), ("√57", lambda c: c.e("normal_divisor"))],
        ),
        ("the radius √57", [("√57", lambda c: c.problem["sphere"].radius)]),
        ("‖v‖ = √14", [("√14", lambda c: c.ray.direction.norm())]),
        ("divide by √57", [("√57", lambda c: c.e("normal_divisor"))]),
    ],
    ("reflect-sphere-example-2", "reflected"): [
        (
            "R = (−0·379, −0·379, −0·141)",
            [("(−0·379, −0·379, −0·141)", lambda c: c.p("reflected"))],
        ),
        (
            "R = (−27/(19√14), −65/(19√14), −10/(19√14)) ≈ (−0.380, −0.914, −0.141)",
            [
                ("(−27/(19√14), −65/(19√14), −10/(19√14))", lambda c: c.e("reflected")),
                ("(−0.380, −0.914, −0.141)", lambda c: Near(c.e("reflected"))),
            ],
        ),
        (
            "R = (12/√798)(−2/√57, −2/√57, 7/√57) − (1/√14, 3/√14, 2/√14)",
            [
                ("12/√798", two_n_dot_l),
                ("(−2/√57, −2/√57, 7/√57)", lambda c: c.e("normal")),
                ("(1/√14, 3/√14, 2/√14)", lambda c: c.e("light")),
            ],
        ),
        (
            "−24/(57√14) − 3/√14 = −65/(19√14) ≈ −0.914",
            [
                ("−24/(57√14)", lambda c: two_n_dot_l(c) * c.e("normal")[1]),
                ("−65/(19√14)", lambda c: c.e("reflected")[1]),
                ("3/√14", lambda c: c.e("light")[1]),
                ("−0.914", lambda c: Near(c.e("reflected")[1])),
            ],
        ),
        (
            "−0.3798 rounds to −0.380",
            [
                ("−0.3798", lambda c: Near(c.e("reflected")[0])),
                ("−0.380", lambda c: Near(c.e("reflected")[0])),
            ],
        ),
        ("about 0.554", [("0.554", lambda c: Near(c.p("reflected").norm()))]),
    ],
}

_FACES = re.compile(r"[xyz] = \S+(?:(?:,| or| and) [xyz] = \S+)*")


def _read(text: str) -> Any:
    """A number, vector, polynomial in t or list of faces written as the catalogue writes it."""
    text = re.sub(r"^t = ", "", text)
    if _FACES.fullmatch(text):
        return answers.read("facing", re.sub(r" or | and ", ", ", text).replace(",,", ","))
    if text.startswith("("):
        return parse.parse_vector(text)
    if "t" in text:
        return parse.parse_expression(text, variables=("t",))
    return parse.parse_number(text)


def _places(text: str) -> list[int]:
    return [len(m[1]) for m in re.finditer(r"[.·](\d+)", text)]


def _near(quoted: Any, value: Any, text: str) -> bool:
    """Each component of ``quoted`` is ``value``'s rounded to the places the text shows."""
    qs = list(quoted) if isinstance(quoted, Vec3) else [quoted]
    vs = list(value) if isinstance(value, Vec3) else [value]
    places = _places(text)
    assert len(places) == len(qs) == len(vs), text
    return all(
        abs(sp.N(q - v, 30)) <= sp.Rational(1, 2) / 10**d
        for q, v, d in zip(qs, vs, places, strict=True)
    )


def _texts() -> dict[tuple[str, str], str]:
    """Every erratum (printed, correct and why together) and every note of the catalogue."""
    out = {}
    for ex in catalogue.catalogue().values():
        for err in ex.errata:
            out[(ex.id, err.field)] = " | ".join((err.printed, err.correct, err.why))
        if ex.notes:
            out[(ex.id, "note")] = " | ".join(ex.notes)
    return out


def test_every_erratum_and_note_has_its_numbers_checked():
    assert set(_texts()) == set(CLAIMS)


@pytest.mark.parametrize("key", list(CLAIMS), ids=lambda k: "-".join(k))
def test_every_number_quoted_is_the_engines(key):
    text = _texts()[key]
    c = Ctx(key[0])
    rest = text
    for piece, checks in sorted(CLAIMS[key], key=lambda claim: -len(claim[0])):
        assert piece in text, f"{key}: {piece!r} is not in the text"
        rest = rest.replace(piece, " ")
        left = piece
        for number, fn in sorted(checks, key=lambda check: -len(check[0])):
            assert number in piece, f"{key}: {number!r} is not in {piece!r}"
            left = left.replace(number, " ")
            want = fn(c)
            if isinstance(want, (bool, BooleanAtom)):
                assert want, f"{key}: {number!r} does not hold"
            elif isinstance(want, Near):
                assert _near(_read(number), want.value, number), f"{key}: {number} ≉ {want.value}"
            else:
                assert answers.equal(_read(number), want), f"{key}: {number} is not {want}"
        assert not re.search(r"\d", left), f"{key}: a number in {piece!r} is not checked"
    assert not re.search(r"\d", rest), f"{key}: a number is not checked: {rest!r}"


def test_the_reflect_sphere_erratum_length():
    """The notes' R is not a unit vector: its length is 0.554 (an earlier erratum said 0.57)."""
    c = Ctx("reflect-sphere-example-2")
    assert round(float(c.p("reflected").norm()), 3) == 0.554


@pytest.mark.parametrize(
    "ray, faces",
    [
        ("(-1, -1, -1) + t(1, 1, 1)", "x = 0, y = 0, z = 0"),  # below every slab: the near faces
        ("(1, 1, 1) + t(1, 1, 1)", "x = 2, y = 2, z = 2"),  # inside: only the far faces ahead
        ("(3, 1, -1) + t(-1, 1, 1)", "x = 2, y = 2, z = 0"),  # beyond x = 2 coming back: x = 2
        ("(3, 1, 1) + t(1, 0, -1)", "z = 0"),  # beyond x = 2 going away: no x-face; v_y = 0
        ("(0, 2, 1) + t(1, -1, 0)", "x = 2, y = 0"),  # on x = 0 and y = 2 at t = 0: not ahead
    ],
)
def test_the_faces_a_ray_can_cross_depend_on_where_it_starts(ray, faces):
    """The notes' rule as the catalogue states it (box-example-1's note, box-example-2's
    erratum): per axis, the first face plane crossed after the start, not the sign of v alone."""
    from solver.api import solve_text

    solution = solve_text("box", ray=ray, box="(0, 0, 0) to (2, 2, 2)")
    assert answers.expected(solution, "facing") == answers.read("facing", faces)
