"""A picture's rays in big batches, its matte hits shaded together: the same picture to the bit
as small batches shaded object by object (issue 24's render work)."""

from __future__ import annotations

import random
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from solver.resources import exercises_dir
from solver.scene import Counts, load_scene, parse_scene
from solver.scene import picture as pic
from solver.scene.bvh import nearest_double
from solver.scene.shading import Shading

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from speed import scene_text  # noqa: E402


def _one_by_one(self, hits, image):
    """Each object's matte hits shaded in a batch of their own (the tracer before issue 24)."""
    for hit in hits:
        self._matte(*hit, image)


SCENES = {
    "sample": lambda: load_scene(exercises_dir() / "scenes" / "sample.toml"),  # glass, no BVH
    "60 objects": lambda: parse_scene(scene_text(60, seed=7)),  # mirrors, a BVH
}


@pytest.mark.parametrize("name", SCENES)
def test_grouped_shading_and_big_batches_draw_the_same_picture(monkeypatch, name):
    scene, size = SCENES[name](), (40, 30)
    counts = Counts()
    grouped = pic.render(scene, size, counts)
    monkeypatch.setattr(Shading, "_mattes", _one_by_one)
    monkeypatch.setattr(pic, "MIN_BATCH", 1)  # 16 batches of two rows, as before
    alone = Counts()
    apart = pic.render(scene, size, alone)
    assert np.array_equal(grouped, apart)
    assert dict(counts) == dict(alone)
    assert counts["lambert"] > 0 and counts["shadow-ray"] > 0
    if name == "sample":  # a glass's two parts of one pixel at one bounce, added in order
        assert counts["fresnel-split"] > 0


def test_nearest_double_is_floats_own_answer():
    rng = random.Random(24)
    values = [
        sp.Rational(rng.randint(-(10**40), 10**40), rng.randint(1, 10**40)) for _ in range(500)
    ]
    values += [sp.Integer(0), sp.Integer(-3), sp.Rational(1, 3), sp.sqrt(2), sp.sqrt(3) / 7]
    values += [sp.Rational(1, 10**330), sp.Rational(-1, 10**310), sp.Rational(10**400, 3), 5]
    for x in values:
        assert nearest_double(x) == float(x), x
    assert nearest_double(sp.Rational(10**400, 7)) == float("inf")
