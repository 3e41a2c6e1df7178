"""catalogue.find: an id as someone typed it (any case, spaces around it) is looked up folded,
and every message names it as it was typed, said so where the error is raised (catalogue.get,
practice.lookup, practice.ids.parse_id take the typed text), not rewritten after the fact."""

from __future__ import annotations

import pytest

from solver import catalogue
from solver.practice import lookup, parse_id

FORM = (
    " is not a practice id; they look like practice-sphere-notes-s42-3 (kind, level, seed, "
    "problem number) or practice-sphere-notes-s42-3-ada-byron"
)
KNOWN = ", ".join(catalogue.catalogue())


def _said(typed: str) -> str:
    with pytest.raises(catalogue.UnknownExercise) as info:
        catalogue.find(typed)
    return str(info.value)


@pytest.mark.parametrize("typed", ["PRACTICE-Nothing", " practice-nothing ", "practice-nothing"])
def test_a_malformed_practice_id_is_named_as_typed(typed):
    assert _said(typed) == f"{typed!r}{FORM}"


def test_a_practice_id_too_long_to_read_is_named_as_typed():
    typed = "Practice-Plane-Easy-S" + "9" * 5000 + "-1"
    assert _said(typed) == f"{typed!r}: the seed or problem number is too long"


def test_an_unknown_catalogue_id_is_named_as_typed():
    assert _said("NOPE") == f"no exercise 'NOPE'; the catalogue has: {KNOWN}"
    assert _said(" Plane-Exampel ") == (
        f"no exercise ' Plane-Exampel '; did you mean plane-example? The catalogue has: {KNOWN}"
    )


def test_a_part_that_is_not_the_id_is_said_as_the_part():
    assert _said("PRACTICE-PLANE-EASY-S1-1001") == "a practice problem number is from 1 to 1000"


def test_get_lookup_and_parse_id_alone_name_the_id_they_were_given():
    with pytest.raises(catalogue.UnknownExercise, match=r"^no exercise 'Plane-Example'; "):
        catalogue.get("Plane-Example")  # get does not fold case: find does
    with pytest.raises(catalogue.UnknownExercise) as info:
        lookup("practice-nothing")
    assert str(info.value) == f"'practice-nothing'{FORM}"
    with pytest.raises(catalogue.UnknownExercise) as info:
        parse_id("practice-nothing", "Practice-Nothing")
    assert str(info.value) == f"'Practice-Nothing'{FORM}"


def test_a_typed_id_in_any_case_finds_its_exercise():
    assert catalogue.find(" Box-Exercise ").id == "box-exercise"
    assert catalogue.find("PRACTICE-PLANE-EASY-S1-1").id == "practice-plane-easy-s1-1"
