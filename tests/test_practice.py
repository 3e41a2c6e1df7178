"""Practice sets: the reproducibility promise (pinned sets), ids and lookup, the level's forms."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
import sympy as sp

from solver import catalogue
from solver.answers import equal, read
from solver.catalogue import UnknownExercise
from solver.practice import PracticeId, key, lookup, parse_id, practice_set, problem, student_tag
from solver.practice.forms import fits
from solver.practice.ids import Draw

# The promise: these exact problems for these seeds, on every machine and every release.
# A change to a generator that alters any of them breaks the promise: don't; add a level.
PINNED = {
    ("plane", "notes", 42, None): [
        ("practice-plane-notes-s42-1", {"ray": "(1, 1, -1) + t(3, 2, -3)", "plane": "x + 2y = 24"}),
        (
            "practice-plane-notes-s42-2",
            {"ray": "(-4, -5, -1) + t(-1, -2, 3)", "plane": "2x - 2z = -30"},
        ),
        (
            "practice-plane-notes-s42-3",
            {"ray": "(2, -2, 3) + t(-1, -3, 3)", "plane": "x + y + 14 = 0"},
        ),
    ],
    ("box", "notes", 1, None): [
        (
            "practice-box-notes-s1-1",
            {
                "ray": "(6, 2.5, 3) + t(-2, 0.5, -2)",
                "box": "x = 0, x = 4, y = 0, y = 4, z = 0, z = 4",
            },
        ),
        (
            "practice-box-notes-s1-2",
            {
                "ray": "(0, 4.5, -0.5) + t(1, 0.5, 0.5)",
                "box": "x = 0, x = 5, y = 0, y = 8, z = 0, z = 6",
            },
        ),
    ],
    ("sphere", "notes", 42, None): [
        (
            "practice-sphere-notes-s42-1",
            {"ray": "(6, 2, -2) + t(-2, 1, 1)", "sphere": "x^2 + y^2 + z^2 = 20"},
        ),
        (
            "practice-sphere-notes-s42-2",
            {"ray": "(-5, 3, -8) + t(1, -1, 1)", "sphere": "x^2 + y^2 + z^2 = 29"},
        ),
    ],
    ("reflect", "notes", 2024, None): [
        (
            "practice-reflect-notes-s2024-1",
            {"direction": "(1/sqrt(3), 1/sqrt(3), 1/sqrt(3))", "mirror": "y + z = 0"},
        ),
    ],
    ("reflect-sphere", "notes", 5, None): [
        (
            "practice-reflect-sphere-notes-s5-1",
            {"ray": "(9, 3, -6) + t(-1, -1, 2)", "sphere": "x^2 + y^2 + z^2 = 36"},
        ),
    ],
    ("sphere", "hard", 7, None): [
        (
            "practice-sphere-hard-s7-1",
            {"ray": "(-3, 4, -2) + t(0, -1, 0)", "sphere": "x^2 + y^2 + z^2 = 24"},
        ),
        (
            "practice-sphere-hard-s7-2",
            {"ray": "(1, 6, 4) + t(1, -1, -1)", "sphere": "x^2 + y^2 + z^2 = 8"},
        ),
        (
            "practice-sphere-hard-s7-3",
            {"ray": "(4, -4, -2) + t(-1, 1, 1)", "sphere": "(x - 2)^2 + (y + 2)^2 + z^2 = 6"},
        ),
    ],
    ("box", "hard", 7, None): [
        (
            "practice-box-hard-s7-1",
            {
                "ray": "(11, 3, -5) + t(0, 3/2, 2/3)",
                "box": "x = 0, x = 8, y = 0, y = 8, z = 0, z = -7",
            },
        ),
    ],
    ("plane", "easy", 3, "Ada Byron"): [
        (
            "practice-plane-easy-s3-1-ada-byron",
            {"ray": "(2, 2, -3) + t(1, 1, 0)", "plane": "y = 3"},
        ),
        (
            "practice-plane-easy-s3-2-ada-byron",
            {"ray": "(-3, 5, -2) + t(1, -1, 1)", "plane": "y = 4"},
        ),
    ],
}


@pytest.mark.parametrize("key", list(PINNED), ids=lambda k: "-".join(map(str, k)))
def test_pinned_sets(key):
    kind, level, seed, student = key
    got = practice_set(kind, level, seed, len(PINNED[key]), student)
    assert [(ex.id, ex.input) for ex in got] == PINNED[key]


def test_pinned_question_and_key():
    ex = problem("sphere", "notes", 42, 1)
    assert ex.question == (
        "Find where the ray P = (6, 2, −2) + t(−2, 1, 1) intersects the sphere x² + y² + z² = 20."
    )
    assert ex.answer == {
        "status": "tangent",
        "roots": "2",
        "points": "(2, 4, 0)",
        "first": "(2, 4, 0)",
    }
    assert ex.section == "1.3" and ex.kind == "sphere"
    assert ex.title == "Practice 1: a ray and a sphere (notes)"


def test_same_set_in_a_fresh_interpreter_with_another_hash_seed():
    """Nothing depends on Python's hash() (randomised per process) or on state left behind."""
    code = (
        "from solver.practice import practice_set\n"
        "print([e.input for e in practice_set('plane', 'notes', 42, 3)])"
    )
    env = dict(os.environ, PYTHONHASHSEED="12345")
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    )
    assert out.stdout.strip() == repr([inp for _, inp in PINNED[("plane", "notes", 42, None)]])


def test_draw_uses_only_random_random():
    """Draw's choices are floor(random() · n): the one sequence Python promises per seed."""
    d = Draw(2024)
    assert [d.between(1, 6) for _ in range(8)] == [3, 5, 2, 6, 3, 5, 2, 2]


def test_students_get_their_own_variants():
    plain = [e.input for e in practice_set("sphere", "notes", 42, 3)]
    ada = [e.input for e in practice_set("sphere", "notes", 42, 3, "Ada Byron")]
    bob = [e.input for e in practice_set("sphere", "notes", 42, 3, "Bob")]
    assert plain != ada != bob != plain
    assert ada == [e.input for e in practice_set("sphere", "notes", 42, 3, "ada  BYRON!")]


def test_student_tag():
    assert student_tag("Ada Byron") == "ada-byron"
    assert student_tag("  Siobhán Ní Bhriain ") == "siobhán-ní-bhriain"
    assert student_tag("!!") == ""
    assert student_tag(None) == ""


@pytest.mark.parametrize(
    "pid",
    [
        "practice-plane-notes-s42-3",
        "practice-reflect-sphere-hard-s0-1",
        "practice-box-easy-s7-2-ada-byron",
        "practice-reflect-notes-s2024-1",
    ],
)
def test_id_round_trip_and_lookup(pid):
    parts = parse_id(pid)
    assert str(parts) == pid
    ex = lookup(pid)
    assert ex.id == pid
    assert catalogue.get(pid) == ex
    assert ex == problem(parts.kind, parts.level, parts.seed, parts.index, parts.student or None)


@pytest.mark.parametrize(
    "bad",
    [
        "practice-",
        "practice-cone-notes-s1-1",
        "practice-plane-medium-s1-1",
        "practice-plane-notes-1-1",
        "practice-plane-notes-s01-1",
        "practice-plane-notes-s1-0",
        "practice-plane-notes-s1-1-",
        "practice-plane-notes-s1-1-Ada",
        "practice-plane-notes-s1-1001",
        "practice-plane-notes-s1000000000000-1",
        "practice-plane-notes-s1-1 -ada",
    ],
)
def test_malformed_ids(bad):
    with pytest.raises(UnknownExercise):
        lookup(bad)
    with pytest.raises(UnknownExercise):
        catalogue.get(bad)


def test_lookup_rebuilds_from_nothing_but_the_id():
    from solver.practice.build import forget

    before = lookup("practice-sphere-hard-s7-3")
    forget()
    assert lookup("practice-sphere-hard-s7-3") == before


def test_key_reads_back_to_the_engine():
    for ex in practice_set("box", "hard", 3, 6):
        solution = ex.solve()
        for name, text in ex.answer.items():
            assert equal(read(name, text), key.parts(solution)[name]), (ex.id, name)


def test_forms():
    assert fits(sp.Rational(1, 2), "easy") and not fits(sp.Rational(1, 3), "easy")
    assert fits(sp.Rational(11, 3), "notes") and fits(1 / sp.sqrt(6), "notes")
    assert not fits(1 / sp.sqrt(6), "easy")
    assert not fits(sp.Rational(1, 2) - 2 * sp.sqrt(6) / 3, "notes")
    assert fits(sp.Rational(1, 2) - 2 * sp.sqrt(6) / 3, "hard")
    assert not fits(sp.sqrt(2) + sp.sqrt(3) + 1, "hard")


def test_hard_sets_have_edge_cases():
    cases = {ex.answer.get("status") for ex in practice_set("sphere", "hard", 11, 12)}
    assert {"miss", "two"} <= cases
    assert any(ex.notes for ex in practice_set("box", "hard", 11, 6))


def test_practice_id_validates():
    with pytest.raises(UnknownExercise):
        PracticeId("plane", "notes", -1, 1)
    with pytest.raises(UnknownExercise):
        PracticeId("plane", "notes", 1, 1, "Not A Tag")


@pytest.mark.parametrize("kind", ["plane", "box", "sphere", "reflect", "reflect-sphere"])
@pytest.mark.parametrize("level", ["easy", "notes", "hard"])
def test_no_problem_repeats_within_a_set(kind, level):
    for seed in (42, 7):
        inputs = [tuple(sorted(ex.input.items())) for ex in practice_set(kind, level, seed, 30)]
        assert len(set(inputs)) == len(inputs), (kind, level, seed)


def test_the_set_that_repeated_a_problem_no_longer_does():
    """reflect-sphere easy seed 42 gave problem 13 = problem 10; 13 is now the next draw of its
    own stream, and every other problem of the set is as it was."""
    from solver.practice.build import forget

    got = practice_set("reflect-sphere", "easy", 42, 20)
    assert got[9].input == {"ray": "(7, 4, 0) + t(-1, -2, 0)", "sphere": "x^2 + y^2 + z^2 = 25"}
    assert got[12].input != got[9].input
    assert got[12].input == {"ray": "(7, 3, 0) + t(-1, -1, 0)", "sphere": "x^2 + y^2 + z^2 = 16"}
    forget()  # an id on its own rebuilds the same problem (drawing the set before it)
    assert lookup("practice-reflect-sphere-easy-s42-13") == got[12]
