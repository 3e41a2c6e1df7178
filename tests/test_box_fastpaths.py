"""The box's exact solve in whole numbers (issue 24) gives sympy's own values, node for node:
a rational made from a pair of whole numbers, t where the line meets a face plane, the line's
point there (kept with the slab, read by the entry, the exit, the working and the graph); and
the working's lines are the ones sympy's arithmetic writes."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from solver.core import solve_box
from solver.core.entities import Ray
from solver.core.exact import T, rational, simplest, simplest_vec
from solver.core.raylines import P, coordinate, point_at
from solver.core.shapes.box import Box, t_at
from solver.core.vector import Vec3
from solver.core.working import Applied, Eq, sym


def same(found: sp.Basic, want: sp.Basic) -> None:
    assert sp.srepr(found) == sp.srepr(want)
    assert found == want and hash(found) == hash(want)


def _rational(rng: random.Random) -> sp.Rational:
    n = rng.choice([0, 1, -1, 2, -2, rng.randint(-999, 999), rng.randint(-(10**30), 10**30)])
    return sp.Rational(n, rng.choice([1, 1, 2, 3, 4, 6, rng.randint(1, 999)]))


@pytest.mark.parametrize("seed", range(3))
def test_a_rational_from_whole_numbers_is_sympys(seed: int) -> None:
    rng = random.Random(seed)
    pairs = [(0, 5), (1, 2), (-1, -2), (2, 4), (3, -6), (-7, 1), (1, 1), (-1, 1), (0, -3)]
    for _ in range(2000):
        d = rng.choice([1, -1, 2, -2, 3, rng.randint(-(10**20), 10**20) or 1])
        pairs.append((rng.randint(-(10**25), 10**25) * rng.choice([1, d]), d))
    for n, d in pairs:
        found = rational(n, d)
        same(found, sp.Rational(n, d))
        assert found.p == sp.Rational(n, d).p and found.q == sp.Rational(n, d).q
    assert rational(1, 2) is sp.S.Half and rational(0, 7) is sp.S.Zero
    assert rational(-3, -3) is sp.S.One and rational(4, -4) is sp.S.NegativeOne


@pytest.mark.parametrize("seed", range(3))
def test_t_at_a_face_plane_and_its_point_are_sympys(seed: int) -> None:
    rng = random.Random(seed)
    for _ in range(1500):
        origin = tuple(_rational(rng) for _ in range(3))
        direction = [_rational(rng) for _ in range(3)]
        if not any(direction):
            direction[0] = sp.S.One
        ray, axis, value = Ray(origin, tuple(direction)), rng.randrange(3), _rational(rng)
        found = t_at(ray.origin, ray.direction, axis, value)
        if direction[axis] == 0:
            assert found is None
            continue
        same(found, simplest((value - origin[axis]) / direction[axis]))
        want = simplest_vec(ray.origin + ray.direction * found)
        for c, w in zip(point_at(ray, found), want, strict=True):
            same(c, w)


@pytest.mark.parametrize("seed", range(2))
def test_each_slabs_points_are_the_line_at_its_t(seed: int) -> None:
    rng = random.Random(seed)
    root = sp.sqrt(2)
    for k in range(400):
        pick = (lambda: _rational(rng) + root) if k % 5 == 0 else (lambda: _rational(rng))
        lo = [rng.randint(-9, 0) for _ in range(3)]
        box = Box(tuple(lo), tuple(a + rng.randint(1, 9) for a in lo))
        ray = Ray(tuple(pick() for _ in range(3)), (rng.randint(-3, 3), -1, pick()))
        for s in box.slabs(ray):
            if s.near is None:
                assert s.at_near is s.at_far is None
                continue
            for t, point, face in ((s.t_near, s.at_near, s.near), (s.t_far, s.at_far, s.far)):
                same(t, simplest((face.value - ray.origin[s.axis]) / s.v))
                for c, w in zip(point, simplest_vec(ray.origin + ray.direction * t), strict=True):
                    same(c, w)


def test_the_entry_and_exit_points_are_the_slabs():
    h = sp.Rational(1, 2)
    ray, box = Ray((1, 3, 5), (h, 1, -1)), Box((0, 0, -3), (5, 10, 0))
    r = solve_box(ray, box).result
    assert (r.entry.t, r.exit.t) == (5, 7)
    assert r.entry.point == point_at(ray, sp.Integer(5)) == Vec3(sp.Rational(7, 2), 8, 0)
    assert r.exit.point == point_at(ray, sp.Integer(7)) == Vec3(sp.Rational(9, 2), 10, -2)
    assert [(f.name, f.value) for f in r.entry.faces] == [("z", 0)]
    assert [(f.name, f.value) for f in r.exit.faces] == [("y", 10)]
    slabs = box.slabs(ray)  # the points are the slabs' own, not worked out again
    _, entry, exit_ = box.interval(ray, slabs)
    assert entry.point is slabs[2].at_near and exit_.point is slabs[1].at_far


def test_a_face_step_writes_t_once_when_the_coordinate_is_t():
    """x = t against x = 3: 't = 3' once; 9 − t = 5 then t = 4."""
    ray, box = Ray((0, 9, 1), (1, -1, 0)), Box((3, 0, 0), (6, 5, 2))
    steps = [s for s in solve_box(ray, box).derivation if s.key.startswith("box-face-")]
    x_near, y_near = steps[0], steps[2]
    assert x_near.lines[0] == Eq((T, sp.Integer(3)))
    assert len(x_near.lines) == 2  # t = 3, then P(3) = (3, 6, 1)
    assert y_near.lines[:2] == (
        Eq((coordinate(sp.Integer(9), sp.Integer(-1)), sp.Integer(5))),
        Eq((T, sp.Integer(4))),
    )
    assert x_near.values["face"] == Eq((sym("x"), sp.Integer(3)))
    assert x_near.lines[1] == Eq((Applied(P, sp.Integer(3)), Vec3(3, 6, 1)))


@pytest.mark.parametrize("seed", range(2))
def test_a_face_point_is_on_the_box_when_its_t_is_between_entry_and_exit(seed: int) -> None:
    """The working's on/off of each face's P(t), from t_in ≤ t ≤ t_out, is Box.contains."""
    rng = random.Random(seed)
    pick = [0, 1, -1, 2, 3, -2, 5, sp.Rational(1, 2), sp.Rational(-5, 2), 1 + sp.sqrt(2)]
    seen = set()
    for _ in range(600):
        lo = [rng.choice([0, 1, -2, sp.Rational(1, 2)]) for _ in range(3)]
        box = Box(tuple(lo), tuple(a + rng.choice([1, 3, sp.sqrt(3)]) for a in lo))
        origin = tuple(rng.choice(pick + list(lo)) for _ in range(3))
        direction = [rng.choice([0, 0, 1, -1, 2, sp.Rational(-1, 2)]) for _ in range(3)]
        direction[rng.randrange(3)] = rng.choice([1, -1, 3])
        ray = Ray(origin, tuple(direction))
        solution = solve_box(ray, box)
        steps = [s for s in solution.derivation if s.key.startswith("box-face-")]
        points = [p for s in box.slabs(ray) if s.near is not None for p in (s.at_near, s.at_far)]
        assert len(steps) == len(points)
        for step, point in zip(steps, points, strict=True):
            on = step.key.startswith("box-face-on")
            assert on == box.contains(point)
            seen.add(on)
    assert seen == {True, False}
