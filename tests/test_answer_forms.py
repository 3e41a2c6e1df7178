"""Each kind's answer is said once, by its answer form (solver/answer_forms.py), found through
its problem entry: the answer key's parts, the one-line sentence and the Moodle blanks. Any
shape without its own form (cylinder, triangle) gets one from its crossings."""

from __future__ import annotations

import re
from decimal import Decimal
from pathlib import Path

import pytest
import sympy as sp

from solver import problems, registry
from solver.answers import equal, read
from solver.api import solve_text
from solver.check.settings import Settings
from solver.core.vector import Vec3
from solver.export.cloze import lines
from solver.practice import key

CYL = "from (0, 0, 0) to (0, 2, 0) radius 1"
TRI = "(0, 0, 0), (1, 0, 0), (0, 1, 0)"
SOLVER = Path(__file__).parent.parent / "solver"
NAME_TEST = re.compile(
    r'(==|!=) ?"(plane|box|sphere|cylinder|triangle|reflect[a-z-]*|normal)"'
    r'|in \([^)]*"(plane|box|sphere|cylinder|triangle|reflect[a-z-]*)"'
)


def test_no_kind_is_told_by_its_name_in_the_answer_modules():
    files = [*(SOLVER / "practice").glob("*.py"), SOLVER / "answers.py"]
    files += [*(SOLVER / "export").glob("*.py"), SOLVER / "answer_forms.py"]
    found = [
        f"{path.name}:{n}"
        for path in files
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if NAME_TEST.search(line)
    ]
    assert found == []


def test_every_kind_of_problem_has_an_answer_form():
    for name, problem in problems.KINDS.items():
        assert callable(problem.answer.fields), name
        assert callable(problem.answer.blanks), name
    assert problems.of("reflect-sphere").answer is registry.kind("sphere").answer.reflected


@pytest.mark.parametrize(
    "kind, texts, fields",
    [
        (
            "cylinder",
            {"ray": "(-5, 1, 0) + t(1, 0, 0)", "cylinder": CYL},
            "status roots points first",
        ),
        ("cylinder", {"ray": "(-5, 5, 0) + t(1, 0, 0)", "cylinder": CYL}, "status first"),
        (
            "triangle",
            {"ray": "(-1, 1/4, 0) + t(1, 0, 0)", "triangle": TRI},
            "status roots points first",
        ),
        ("triangle", {"ray": "(1/4, 1/4, 5) + t(1, 0, 0)", "triangle": TRI}, "status first"),
        (
            "reflect-cylinder",
            {"ray": "(-5, 1, 0) + t(1, 0, 0)", "cylinder": CYL},
            "roots points first normal reflected",
        ),
        # the line meets it behind the start: the roots are part of the answer
        (
            "reflect-cylinder",
            {"ray": "(-5, 1, 0) + t(-1, 0, 0)", "cylinder": CYL},
            "status roots points first",
        ),
        (
            "reflect-triangle",
            {"ray": "(1/4, 1/4, 5) + t(1, 0, 0)", "triangle": TRI},
            "status first",
        ),
        ("normal", {"sphere": "x^2 + y^2 + z^2 = 25", "point": "(0, 3, 4)"}, "normal unit_normal"),
    ],
)
def test_the_answer_parts_of_any_kind_read_back_to_the_engines_values(kind, texts, fields):
    solution = solve_text(kind, **texts)
    assert key.fields(solution) == tuple(fields.split())
    found = key.values(solution)
    written = key.texts(found)
    assert all(equal(read(name, written[name]), found[name]) for name in written)


def test_a_cylinders_key_is_every_crossing_and_the_first():
    solution = solve_text("cylinder", ray="(0, 1, 0) + t(1, 0, 0)", cylinder=CYL)
    assert key.texts(key.values(solution)) == {
        "status": "hit",
        "roots": "-1, 1",
        "points": "(-1, 1, 0), (1, 1, 0)",
        "first": "(1, 1, 0)",
    }


def _asked(kind: str, **texts: str) -> list[tuple[str, tuple]]:
    out = []
    for line in lines(solve_text(kind, **texts), Settings()):
        out.append(
            (line.part, tuple(b.value if b.value is not None else b.choices for b in line.blanks))
        )
    return out


def test_moodle_asks_for_each_point_of_any_shape_the_ray_reaches():
    assert _asked("cylinder", ray="(-5, 1, 0) + t(1, 0, 0)", cylinder=CYL) == [
        ("point 1", (Decimal(-1), Decimal(1), Decimal(0))),
        ("point 2", (Decimal(1), Decimal(1), Decimal(0))),
    ]
    assert _asked("cylinder", ray="(0, 1, 0) + t(1, 0, 0)", cylinder=CYL) == [
        ("point", (Decimal(1), Decimal(1), Decimal(0))),
    ]
    miss = [
        (
            "status",
            (
                (
                    "it does not meet it",
                    "it meets it",
                    "it only touches it",
                    "it starts inside it and leaves it",
                ),
            ),
        )
    ]
    assert _asked("cylinder", ray="(5, 5, 0) + t(1, 0, 0)", cylinder=CYL) == miss
    behind = miss + [("t-first", (Decimal(-6),)), ("t-second", (Decimal(-4),))]
    assert _asked("cylinder", ray="(5, 1, 0) + t(1, 0, 0)", cylinder=CYL) == behind
    assert _asked("reflect-triangle", ray="(1/4, 1/4, 5) + t(0, 0, -1)", triangle=TRI) == [
        ("hit", (Decimal("0.25"), Decimal("0.25"), Decimal(0))),
        ("reflected", (Decimal(0), Decimal(0), Decimal(1))),
    ]


def test_two_points_share_the_weight_of_the_points():
    solution = solve_text("cylinder", ray="(-5, 1, 0) + t(1, 0, 0)", cylinder=CYL)
    weights = [b.weight for line in lines(solution, Settings()) for b in line.blanks]
    assert weights == [sp.Rational(1, 6)] * 6


def test_the_first_of_a_reflection_is_its_hit():
    solution = solve_text("reflect-cylinder", ray="(-5, 1, 0) + t(1, 0, 0)", cylinder=CYL)
    assert equal(key.values(solution)["first"], Vec3(-1, 1, 0))
