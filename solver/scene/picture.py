"""The camera's picture: every pixel's ray through the one tracer in float64 (numpy).

Rays travel in batches of whole rows (a wavefront): every ray of a batch is tested against
every object its bounding boxes let it meet, then each material's rays get that material's
effect (:mod:`.tracer`). ``everything=True``
computes every effect at every hit (shading with its shadow rays, reflection and refraction),
whatever the material, but follows only the rays the material sends: the way a tracer that
does not look at its scene would work; the benchmark compares the two.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..core.floats import unit, vec
from ..errors import RaysolveError
from . import effects as fx
from .model import Scene
from .png import to_rgb8
from .tracer import Tracer

#: a picture's rays travel in batches of whole rows, ``chunks`` of them (for the progress bar)
#: but of at least this many rays: each bounce's array work, and each object's, is then done
#: once for many rays instead of once for each few rows
MIN_BATCH = 16384


def camera_rays(scene: Scene, w: int, h: int, rows: slice | None = None, basis=None):
    """(origins, directions) of the camera's pixel rays, row by row from the top left;
    ``basis``: the camera's (f, r, u) in floats, if already worked out."""
    cam = scene.camera
    f, r, u = basis if basis is not None else (vec(v) for v in cam.basis())
    width = float(cam.width)
    height = width * h / w
    ys = np.arange(h)[rows] if rows is not None else np.arange(h)
    xs = np.arange(w)
    sx = width * ((2 * xs + 1) / (2 * w) - 0.5)
    sy = height * (0.5 - (2 * ys + 1) / (2 * h))
    SX, SY = np.meshgrid(sx, sy)
    D = f + SX.reshape(-1, 1) * r + SY.reshape(-1, 1) * u
    O = np.broadcast_to(vec(cam.eye), D.shape).copy()
    return O, D


def render(
    scene: Scene,
    size: tuple[int, int],
    counts: fx.Counts | None = None,
    everything: bool = False,
    progress: Callable[[int, int], None] | None = None,
    chunks: int = 16,
) -> np.ndarray:
    """The camera's picture as (h, w, 3) linear float colours."""
    if scene.camera is None:
        raise RaysolveError("the scene has no [camera], so it cannot be drawn")
    w, h = size
    counts = counts if counts is not None else fx.Counts()
    tracer = Tracer(scene, "float", counts, everything)
    out = np.zeros((h, w, 3))
    step = max(1, -(-h // chunks), -(-MIN_BATCH // w))
    basis = [vec(v) for v in scene.camera.basis()]
    for y0 in range(0, h, step):
        rows = slice(y0, min(h, y0 + step))
        O, D = camera_rays(scene, w, h, rows, basis)
        out[rows] = tracer.run(O, unit(D)).reshape(-1, w, 3)
        if progress:
            progress(rows.stop, h)
    return out


def render_rgb8(scene: Scene, size: tuple[int, int], **kw) -> np.ndarray:
    return to_rgb8(render(scene, size, **kw))
