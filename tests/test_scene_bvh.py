"""The bounding-volume hierarchy changes which tests run, never what they find: on random scenes
(seeded) the culled tracer gives the same nearest hits, pictures, traced paths and unsure rays as
the tracer that tests every object, in float, bounded and exact arithmetic — ties included (an
object listed twice, or a box face flush with another: the one listed first wins)."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import random

import numpy as np
import pytest

from solver.core import Ray, Vec3
from solver.scene import parse_scene
from solver.scene.bvh import Hierarchy
from solver.scene.picture import camera_rays, render
from solver.scene.records import Batch
from solver.scene.trace import trace
from solver.scene.tracer import CULL_FROM, Tracer


def _object(rng: random.Random, i: int, plain: bool = False) -> list[str]:
    x, y, z = (rng.randint(-40, 40) / 10 for _ in range(3))
    s = rng.randint(2, 12) / 10
    kind = i % 5
    if kind == 0:
        shape = f'sphere = "(x - {x})^2 + (y - {y})^2 + (z - {z})^2 = {s * s:.2f}"'
    elif kind == 1:
        shape = f'box = "({x}, {y}, {z}) to ({x + s:.1f}, {y + s:.1f}, {z + 2 * s:.1f})"'
    elif kind == 2:
        corners = f'"({x}, {y}, {z})", "({x + s:.1f}, {y}, {z})", "({x}, {y + s:.1f}, {z - s:.1f})"'
        shape = f"triangle = [{corners}]"
    elif kind == 3:
        shape = (
            f'cylinder = {{ from = "({x}, {y}, {z})", to = "({x}, {y + s:.1f}, {z})", '
            f'radius = "{s / 2:.2f}" }}'
        )
    else:
        shape = f'sphere = "(x - {x})^2 + (y - {y})^2 + (z - {z})^2 = {s * s:.2f}"'
    material = rng.choice(['material = "mirror"', "", "", 'material = "glass"\nior = 1.5'])
    material = "" if plain and "glass" in material else material
    colour = f"colour = [{rng.randint(1, 9) / 10}, {rng.randint(1, 9) / 10}, {i / 100:.2f}]"
    return ["[[object]]", f'name = "o{i}"', shape, material, colour]


def random_scene(seed: int, n: int = 24, plain: bool = False) -> str:
    """``n`` objects of every kind with an extent, a floor, a few repeats listed twice (exact
    ties, told apart by their colours) and a box face flush with another box's; ``plain``: no
    glass and no light (quick in exact arithmetic)."""
    rng = random.Random(seed)
    lines = [
        'name = "random"',
        "max_bounces = 3",
        "[camera]",
        f'eye = "({rng.randint(-3, 3)}, 2, 12)"',
        'look_at = "(0, 0, 0)"',
        "[[object]]",
        'name = "floor"',
        'plane = "y = -5"',
        "colour = [0.5, 0.5, 0.5]",
    ]
    blocks = [_object(rng, i, plain) for i in range(n)]
    for j in rng.sample(range(n), 3):  # the same shape again, in another colour
        again = list(blocks[j])
        again[1] = f'name = "again{j}"'
        again[-1] = "colour = [0.05, 0.95, 0.5]"
        again[3] = ""
        blocks.append(again)
    blocks.append(["[[object]]", 'name = "left"', 'box = "(-1, -1, 0) to (0, 1, 1)"'])
    blocks.append(["[[object]]", 'name = "right"', 'box = "(0, -1, 0) to (1, 1, 1)"'])
    for b in blocks:
        lines += [line for line in b if line]
    if not plain:
        lines += ["[[light]]", 'position = "(2, 9, 9)"']
    return "\n".join(lines) + "\n"


SEEDS = range(6)
#: the quick subset's seeds; the full suite runs every one
QUICK = [pytest.param(s, marks=() if s < 2 else pytest.mark.slow) for s in SEEDS]


@pytest.mark.parametrize("seed", QUICK)
def test_float_pictures_are_the_same_culled_or_not(seed):
    scene = parse_scene(random_scene(seed))
    assert len(scene.primitives) >= CULL_FROM
    size = (40, 30)
    culled, counted = render(scene, size), None
    tracer = Tracer(scene, "float", cull=False)
    O, D = camera_rays(scene, *size)
    full = tracer.run(O, D / np.linalg.norm(D, axis=1)[:, None]).reshape(size[1], size[0], 3)
    assert np.array_equal(culled, full), counted


def _batch(tracer: Tracer, O, D) -> Batch:
    n = len(D)
    ar = tracer.ar
    return Batch(
        O,
        D,
        ar.colour((1, 1, 1), n),
        np.arange(n),
        np.full(n, -1),
        ar.no_part(n),
        np.full(n, -1),
    )


@pytest.mark.parametrize("seed", SEEDS)
def test_float_nearest_hits_and_ties_are_the_full_loops(seed):
    scene = parse_scene(random_scene(seed))
    rng = np.random.default_rng(seed)
    O = rng.uniform(-6, 6, (400, 3))
    D = rng.normal(size=(400, 3))
    D[::7, 1] = 0.0  # parallel to a pair of box faces
    D /= np.linalg.norm(D, axis=1)[:, None]
    # rays along the flush faces of "left" and "right" (x = 0): a tie between listed objects
    O[:20] = np.column_stack([np.zeros(20), rng.uniform(-0.9, 0.9, 20), np.full(20, 5.0)])
    D[:20] = [0.0, 0.0, -1.0]
    got = [
        Tracer(scene, "float", cull=c).nearest(_batch(Tracer(scene, "float"), O, D))
        for c in (True, False)
    ]
    (t1, k1, p1), (t2, k2, p2) = got
    assert np.array_equal(k1, k2) and np.array_equal(p1, p2)
    assert np.array_equal(t1, t2, equal_nan=True)
    assert (k1 >= 0).sum() > 100  # the rays do hit things
    names = [p.name for p in scene.primitives]
    left = names.index("left")
    assert set(k1[:20]) <= {left} | set(range(left))  # the one listed first of a tie


@pytest.mark.parametrize("seed", SEEDS)
def test_repeats_tie_and_the_first_listed_wins(seed):
    scene = parse_scene(random_scene(seed))
    names = [p.name for p in scene.primitives]
    tracer = Tracer(scene, "float", cull=True)
    assert tracer.bvh is not None
    for j, name in enumerate(names):
        if not name.startswith("again"):
            continue
        first = names.index(f"o{name[5:]}")
        shape = scene.primitives[first].shape
        points, _ = shape.extent()
        centre = np.mean([[float(c) for c in p] for p in points], axis=0)
        O = np.array([centre + [0.0, 0.0, 30.0]])
        D = np.array([[0.0, 0.0, -1.0]])
        t, k, _ = tracer.nearest(_batch(tracer, O, D))
        full = Tracer(scene, "float", cull=False).nearest(_batch(tracer, O, D))
        assert k[0] == full[1][0] and k[0] != j  # never the later copy


@pytest.mark.parametrize("seed", QUICK[:1] + [pytest.param(1, marks=pytest.mark.slow)])
def test_adaptive_pictures_and_unsure_rays_are_the_same(seed):
    scene = parse_scene(random_scene(seed, 14))
    rays = [scene.camera.pixel_ray(x, y, 16, 12) for y in range(0, 12, 3) for x in range(16)]
    out = []
    for cull in (True, False):
        tracer = Tracer(scene, "adaptive", cull=cull)
        O, D = tracer.ar.rays(rays)
        colours = tracer.run(O, D)
        out.append((colours, sorted(tracer.unsure)))
    assert np.array_equal(out[0][0], out[1][0])
    assert out[0][1] == out[1][1]


@pytest.mark.slow
@pytest.mark.parametrize("seed", SEEDS[:1])
def test_exact_colours_are_the_same(seed):
    scene = parse_scene(random_scene(seed, 6, plain=True))
    rays = [scene.camera.pixel_ray(x, 6, 16, 12) for x in range(2, 16, 6)]
    colours = []
    for cull in (True, False):
        tracer = Tracer(scene, "exact", cull=cull)
        assert (tracer.bvh is not None) is cull
        O, D = tracer.ar.rays(rays)
        colours.append(tracer.run(O, D))
    assert (colours[0] == colours[1]).all()


@pytest.mark.slow
def test_a_traced_path_is_the_same_in_every_mode():
    scene = parse_scene(random_scene(3, 8, plain=True))
    ray = scene.camera.pixel_ray(20, 15, 40, 30)
    for mode in ("float", "adaptive"):
        got = trace(scene, ray, mode)
        path = [(s.hit.name if s.hit else None, s.effect) for s in got.segments]
        exact = trace(scene, ray, "exact")
        assert path == [(s.hit.name if s.hit else None, s.effect) for s in exact.segments]


def test_boxes_cover_their_shapes_and_planes_have_none():
    scene = parse_scene(random_scene(1))
    tree = Hierarchy([p.shape for p in scene.primitives])
    names = [p.name for p in scene.primitives]
    assert list(tree.unbounded) == [names.index("floor")]
    assert tree.bounded == len(names) - 1
    # a ray from inside a box's widened edge, along it, reaches it; one beside it does not
    r, k, _ = tree.candidates(
        np.array([[-0.5, 0.0, 10.0], [5.0, 50.0, 10.0]]), np.array([[0.0, 0.0, -1.0]] * 2)
    )
    assert names.index("left") in set(k[r == 0])
    assert 1 not in set(r) or all(names[j] != "left" for j in k[r == 1])


def test_culling_skips_tests_but_not_hits():
    scene = parse_scene(random_scene(2, 40))
    counts = {}
    for cull in (True, False):
        tracer = Tracer(scene, "float", cull=cull)
        O, D = camera_rays(scene, 24, 18)
        tracer.run(O, D / np.linalg.norm(D, axis=1)[:, None])
        counts[cull] = tracer.counts["intersection"]
    assert counts[True] < counts[False] / 3


def test_small_scenes_are_not_culled_by_default():
    scene = parse_scene(
        'name = "two"\nray = "(0, 0, 5) + t(0, 0, -1)"\n'
        '[[object]]\nsphere = "x^2 + y^2 + z^2 = 1"\n'
        '[[object]]\nplane = "y = -2"\n'
    )
    assert Tracer(scene, "float").bvh is None
    assert Tracer(scene, "float", cull=True).bvh is not None
    exact = Tracer(scene, "exact", cull=True)
    O, D = exact.ar.rays([Ray(Vec3(0, 0, 5), Vec3(0, 0, -1))])
    assert exact.run(O, D, record=True) is not None
    assert len(exact.records[0].candidates) == 2  # a traced ray's working lists every object
