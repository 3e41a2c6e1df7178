"""Practice levels keep to what docs/practice.md says: every registered shape has a generator
(found through the registry), each level draws its own cases and keeps the degenerate ones to
their share, the light of a mirror-sphere problem is never inside the sphere, and the ray's
coordinates stay within the documented bound."""

from __future__ import annotations

import collections

import pytest

from solver import registry
from solver.practice import KINDS, LEVELS, practice_set
from solver.practice.build import LIMIT, _set, solved
from solver.practice.ids import parse_id

SEEDS = range(9)


def _cases(kind: str, level: str) -> collections.Counter:
    found: collections.Counter = collections.Counter()
    for seed in SEEDS:
        for ex in practice_set(kind, level, seed, 5):
            found[solved(parse_id(ex.id))[0].case] += 1
    return found


def test_every_registered_shape_has_practice_found_through_the_registry():
    assert set(registry.SHAPES) <= set(KINDS)
    assert {"cylinder", "triangle", "reflect", "reflect-sphere"} <= set(KINDS)
    assert tuple(registry.practice_kinds()) == KINDS
    for kind in ("cylinder", "triangle"):
        ex = practice_set(kind, "notes", 3, 1)[0]
        assert ex.id == f"practice-{kind}-notes-s3-1" and ex.answer["status"] == "hit"


@pytest.mark.parametrize("kind", ["cylinder", "triangle"])
def test_the_new_kinds_draw_every_case_of_their_levels(kind):
    from importlib import import_module

    cases = import_module(f"solver.practice.{kind}").CASES
    for level in LEVELS:
        assert set(_cases(kind, level)) == set(cases[level]), (kind, level)


def test_hard_reflections_graze_one_time_in_nine_not_one_in_four():
    found = _cases("reflect", "hard")
    assert 0 < found["grazing"] <= sum(found.values()) / 6  # 45 problems: a few, not 11
    assert found["head-on"] and found["non-unit"] and found["given-normal"]


@pytest.mark.parametrize("level", LEVELS)
def test_the_light_is_never_inside_the_mirror_sphere(level):
    for seed in SEEDS:
        for ex in practice_set("reflect-sphere", level, seed, 5):
            problem = ex.solve().problem
            ray, sphere = problem["ray"], problem["sphere"]
            off = ray.origin - sphere.centre
            assert off.dot(off) > sphere.radius**2, ex.id


@pytest.mark.parametrize("kind", KINDS)
def test_coordinates_stay_within_the_bound(kind):
    for level in LEVELS:
        for seed in range(4):
            for ex in practice_set(kind, level, seed, 5):
                ray = ex.solve().problem.get("ray")
                if ray is not None:
                    values = list(ray.origin) + list(ray.direction)
                    assert max(abs(float(x)) for x in values) <= LIMIT, ex.id


def test_a_set_keeps_the_inputs_it_took_as_it_grows():
    """Problem n of a set costs one draw, not n: the taken inputs grow with the set."""
    practice_set("plane", "notes", 777, 12)
    problems, taken = _set("plane", "notes", 777, "")
    assert len(problems) == len(taken) == 12
