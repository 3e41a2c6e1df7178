"""A picture's shadow rays stop at the first object known to block them (issue 24): the colours
are those of the tracer that asks every object (as a traced ray's record does), to the bit."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np
import pytest

from solver.scene import parse_scene
from solver.scene.picture import camera_rays
from solver.scene.tracer import Tracer

#: a floor under a stack of overlapping slabs, lit from above: each shadow ray of the floor
#: under the stack meets several of them, in both orders the file could list them
STACK = """
name = "stacked blockers"
[camera]
eye = "(0, 6, 9)"
look_at = "(0, 0, 0)"
[[object]]
plane = "y = 0"
{boxes}
[[light]]
position = "(1, 9, 2)"
[[light]]
position = "(-3, 7, -1)"
"""


def stacked(reverse: bool) -> str:
    boxes = [
        f'[[object]]\nbox = "({-2 + i / 4}, {1 + i / 2}, -2) to ({1 + i / 3}, {1.2 + i / 2}, 1)"'
        for i in range(9)
    ]
    return STACK.format(boxes="\n".join(reversed(boxes) if reverse else boxes))


@pytest.mark.parametrize("reverse", [False, True])
@pytest.mark.parametrize("mode", ["float", "exact"])
def test_stopping_at_the_first_blocker_keeps_every_colour(reverse, mode):
    scene = parse_scene(stacked(reverse))
    w, h = (24, 18) if mode == "float" else (4, 3)
    O, D = camera_rays(scene, w, h)
    if mode == "exact":  # the exact arithmetic's own rays through the same pixels
        rays = [scene.camera.pixel_ray(x, y, w, h) for y in range(h) for x in range(w)]
        O, D = Tracer(scene, "exact").ar.rays(rays)
    else:
        D = D / np.linalg.norm(D, axis=1)[:, None]
    picture, every = Tracer(scene, mode), Tracer(scene, mode)
    fast = picture.run(O, D)
    slow = every.run(O, D, record=True)  # a record names every blocker: every object asked
    assert np.array_equal(fast, slow)
    assert picture.counts["shadow-ray"] == every.counts["shadow-ray"] > 0
    assert picture.counts["intersection"] < every.counts["intersection"]
