"""The float path: trace many rays at once with numpy, with the same materials and effects as the
exact tracer, and draw the camera's picture.

Rays travel in batches (a wavefront): every ray of the batch is tested against every object,
then each material's rays get that material's effect. The tracer is assembled from
:func:`~solver.scene.effects.effects_for`: a stage for an effect the scene does not call for is
never run. ``everything=True`` runs every stage on every hit (weights zero where the material
does not want it), the way a renderer that does not look at its scene would; the benchmark
compares the two. The surface a ray starts on is excluded the exact tracer's way, by which
object it is and not by a tolerance on t: its crossing at t = 0 is dropped by algebra (a plane
or triangle is not met again, a sphere only at the other root −2(f·d)/(d·d), a box only at its
exit when the ray goes in, a cylinder's side only at −b/a), and every other object counts from
t > 0.
"""

# ruff: noqa: E741 - O and D (origins, directions), as in solver.numeric.kernels
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..numeric.kernels import box_hits, plane_hits, reflect_dirs, sphere_hits
from . import effects as fx
from .kernels import _dot, cylinder_hits, cylinder_normals, triangle_hits
from .model import Scene
from .png import to_rgb8

MATTE, MIRROR, GLASS = 0, 1, 2
_KIND = {"matte": MATTE, "mirror": MIRROR, "glass": GLASS}


def _f(value: sp.Expr) -> float:
    return float(sp.N(value, 17))


def _fv(values) -> np.ndarray:
    return np.array([_f(c) for c in values], dtype=np.float64)


@dataclass
class FloatScene:
    """The scene's numbers as float64, once: shape parameters, materials, lights."""

    shapes: list[tuple]
    material: np.ndarray  # (K,) MATTE / MIRROR / GLASS
    colour: np.ndarray  # (K, 3)
    ior: np.ndarray  # (K,)
    fresnel: list[str | None]
    light_pos: np.ndarray  # (L, 3)
    light_col: np.ndarray  # (L, 3): colour × intensity
    ambient: float
    background: np.ndarray
    max_bounces: int
    effects: tuple[str, ...]


def float_scene(scene: Scene) -> FloatScene:
    shapes = []
    for p in scene.primitives:
        e = p.shape.entity
        if p.shape.kind == "plane":
            shapes.append(("plane", _fv(e.normal), _f(e.offset)))
        elif p.shape.kind == "box":
            shapes.append(("box", _fv(e.lo), _fv(e.hi)))
        elif p.shape.kind == "sphere":
            shapes.append(("sphere", _fv(e.centre), _f(e.r2)))
        elif p.shape.kind == "cylinder":
            shapes.append(("cylinder", _fv(e.point), _fv(e.axis), _f(e.r2), e.capped))
        else:
            shapes.append(("triangle", _fv(e.a), _fv(e.b), _fv(e.c)))
    prims = scene.primitives
    return FloatScene(
        shapes=shapes,
        material=np.array([_KIND[p.material.kind] for p in prims], dtype=np.int8),
        colour=np.array([_fv(p.material.colour) for p in prims]).reshape(-1, 3),
        ior=np.array([_f(p.material.ior) if p.material.ior else 1.0 for p in prims]),
        fresnel=[p.material.fresnel for p in prims],
        light_pos=np.array([_fv(li.position) for li in scene.lights]).reshape(-1, 3),
        light_col=np.array([_fv(li.colour) * _f(li.intensity) for li in scene.lights]).reshape(
            -1, 3
        ),
        ambient=_f(scene.ambient),
        background=_fv(scene.background),
        max_bounces=scene.max_bounces,
        effects=fx.effects_for(scene),
    )


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.sqrt(_dot(v, v))[:, None]


def _ahead(t: np.ndarray) -> np.ndarray:
    return np.where(t > 0, t, np.nan)


def shape_hits(
    shape: tuple, O: np.ndarray, D: np.ndarray, leaving: np.ndarray | None = None, part=None
) -> tuple[np.ndarray, np.ndarray]:
    """The nearest t > 0 on one shape for each ray (NaN when none), and the part met (a
    cylinder's; 0 otherwise). ``leaving`` marks the rays that start on this shape (``part``:
    on which part): their crossing at t = 0 is dropped by algebra, not by a tolerance."""
    kind = shape[0]
    zeros = np.zeros(len(O), dtype=np.int8)
    if kind == "cylinder":
        skip = None if leaving is None else np.where(leaving, part, 0).astype(np.int8)
        return cylinder_hits(O, D, shape[1], shape[2], shape[3], shape[4], skip)
    if kind == "plane":
        t = _ahead(plane_hits(O, D, shape[1], shape[2]))
    elif kind == "triangle":
        t = _ahead(triangle_hits(O, D, shape[1], shape[2], shape[3], 0.0))
    elif kind == "sphere":
        t0, t1 = sphere_hits(O, D, shape[1], shape[2])
        t = np.where(t0 > 0, t0, _ahead(t1))
    else:
        t_in, t_out = box_hits(O, D, shape[1], shape[2])
        t = np.where(t_in > 0, t_in, _ahead(t_out))
    if leaving is None or not leaving.any():
        return t, zeros
    m = leaving
    if kind == "sphere":
        f = O[m] - shape[1]
        other = -2 * _dot(f, D[m]) / _dot(D[m], D[m])  # the roots are 0 and −2b/a
        t[m] = _ahead(other)
    elif kind == "box":
        inward = _dot(D[m], shape_normals(shape, O[m])) < 0
        t[m] = np.where(inward, _ahead(box_hits(O[m], D[m], shape[1], shape[2])[1]), np.nan)
    else:
        t[m] = np.nan  # a straight ray meets a plane once, where it left it
    return t, zeros


def shape_normals(shape: tuple, P: np.ndarray, part: np.ndarray | None = None) -> np.ndarray:
    """Outward unit normals at points of one shape (``part``: a cylinder's part met)."""
    kind = shape[0]
    if kind == "plane":
        return np.broadcast_to(shape[1] / np.linalg.norm(shape[1]), P.shape).copy()
    if kind == "sphere":
        return _unit(P - shape[1])
    if kind == "box":
        lo, hi = shape[1], shape[2]
        dist = np.concatenate([np.abs(P - lo), np.abs(P - hi)], axis=1)  # (n, 6)
        face = dist.argmin(axis=1)
        n = np.zeros_like(P)
        n[np.arange(len(P)), face % 3] = np.where(face < 3, -1.0, 1.0)
        return n
    if kind == "cylinder":
        return cylinder_normals(P, shape[1], shape[2], shape[3], shape[4], part)
    e = np.cross(shape[2] - shape[1], shape[3] - shape[1])
    return np.broadcast_to(e / np.linalg.norm(e), P.shape).copy()


def nearest(
    fs: FloatScene,
    O: np.ndarray,
    D: np.ndarray,
    counts: fx.Counts,
    left: np.ndarray | None = None,
    left_part: np.ndarray | None = None,
):
    """(t, object, part) of the nearest hit ahead; object −1 where the ray escapes. ``left``
    is the object each ray starts on (−1: none), ``left_part`` which part of it."""
    best_t = np.full(len(O), np.inf)
    best_k = np.full(len(O), -1, dtype=np.int64)
    best_p = np.zeros(len(O), dtype=np.int8)
    for k, shape in enumerate(fs.shapes):
        counts["intersection"] += len(O)
        leaving = None if left is None else left == k
        t, part = shape_hits(shape, O, D, leaving, left_part)
        closer = t < best_t  # NaN compares False
        best_t = np.where(closer, t, best_t)
        best_k = np.where(closer, k, best_k)
        best_p = np.where(closer, part, best_p)
    return best_t, best_k, best_p


def normals_at(fs: FloatScene, P: np.ndarray, k: np.ndarray, part=None) -> np.ndarray:
    N = np.zeros_like(P)
    for idx in np.unique(k):
        m = k == idx
        N[m] = shape_normals(fs.shapes[idx], P[m], None if part is None else part[m])
    return N


def _blocked(fs: FloatScene, P: np.ndarray, Lv: np.ndarray, counts: fx.Counts, k, part):
    """True where some object meets the shadow ray P + s·Lv for 0 < s < 1; the surface the
    point is on (object ``k``, ``part``) is excluded as in :func:`shape_hits`."""
    out = np.zeros(len(P), dtype=bool)
    for idx, shape in enumerate(fs.shapes):
        counts["intersection"] += len(P)
        s, _ = shape_hits(shape, P, Lv, k == idx, part)
        out |= s < 1.0  # NaN compares False
    return out


def shade_matte(fs, P, N, D, k, counts: fx.Counts, lit: bool, part=None) -> np.ndarray:
    """Albedo × (ambient + Σ lit lights' colour × cos θ); without lights, the albedo itself."""
    albedo = fs.colour[k]
    if not lit:
        return albedo
    nf = np.where((_dot(N, D) > 0)[:, None], -N, N)
    total = np.full((len(P), 3), fs.ambient)
    for pos, col in zip(fs.light_pos, fs.light_col, strict=True):
        Lv = pos - P
        cos = _dot(nf, Lv) / np.sqrt(_dot(Lv, Lv))
        cast = cos > 0
        counts[fx.SHADOW] += int(cast.sum())
        ok = np.zeros(len(P), dtype=bool)
        if cast.any():
            parts = np.zeros(len(P), dtype=np.int8) if part is None else part
            ok[cast] = ~_blocked(fs, P[cast], Lv[cast], counts, k[cast], parts[cast])
        counts[fx.LAMBERT] += int(ok.sum())
        total += np.where(ok, cos, 0.0)[:, None] * col
    return albedo * total


def refract_dirs(fs, D, N, k):
    """(refracted, reflected, tir, R): Snell's law, TIR and the Fresnel reflectance per ray."""
    dn = _dot(D, N)
    entering = dn < 0
    nf = np.where(entering[:, None], N, -N)
    ior = fs.ior[k]
    n1 = np.where(entering, 1.0, ior)
    n2 = np.where(entering, ior, 1.0)
    eta = n1 / n2
    cos_i = -_dot(nf, D)
    kk = 1 - eta * eta * (1 - cos_i * cos_i)
    tir = kk < 0
    cos_t = np.sqrt(np.where(tir, 0.0, kk))
    T = eta[:, None] * D + (eta * cos_i - cos_t)[:, None] * nf
    R = D - 2 * _dot(D, nf)[:, None] * nf
    refl = np.zeros(len(D))
    methods = np.array([fs.fresnel[i] or "" for i in range(len(fs.fresnel))])[k]
    m = methods == "schlick"
    if m.any():
        r0 = ((n1 - n2) / (n1 + n2)) ** 2
        cos = np.where(n1 <= n2, cos_i, cos_t)
        refl = np.where(m, r0 + (1 - r0) * (1 - cos) ** 5, refl)
    m = methods == "fresnel"
    if m.any():
        with np.errstate(invalid="ignore", divide="ignore"):
            rs = ((n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t)) ** 2
            rp = ((n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i)) ** 2
        refl = np.where(m, (rs + rp) / 2, refl)
    return _unit(T), _unit(R), tir, np.where(tir, 1.0, refl)


def trace_rays(
    fs: FloatScene, O: np.ndarray, D: np.ndarray, counts: fx.Counts, everything: bool = False
) -> np.ndarray:
    """The colour brought back along each ray (N, 3), bouncing up to max_bounces times."""
    n = len(O)
    image = np.zeros((n, 3))
    pix = np.arange(n)
    W = np.ones((n, 3))
    D = _unit(D)
    wanted = set(fx.ALL_EFFECTS) if everything else set(fs.effects)
    lit = fx.SHADOW in wanted and len(fs.light_pos) > 0
    left, left_part = np.full(n, -1), np.zeros(n, dtype=np.int8)  # the surface each starts on
    for depth in range(fs.max_bounces + 1):
        if len(O) == 0:
            break
        t, k, part = nearest(fs, O, D, counts, left, left_part)
        gone = k < 0
        np.add.at(image, pix[gone], W[gone] * fs.background)
        keep = ~gone
        O, D, W, pix, t, k, part = (x[keep] for x in (O, D, W, pix, t, k, part))
        P = O + t[:, None] * D
        N = normals_at(fs, P, k, part)
        mat = fs.material[k]
        more = depth < fs.max_bounces
        new: list[tuple] = []
        if everything:
            new = _all_stages(fs, P, N, D, W, pix, k, part, mat, image, counts, more, lit)
        else:
            m = mat == MATTE
            if m.any():
                c = shade_matte(fs, P[m], N[m], D[m], k[m], counts, lit, part[m])
                np.add.at(image, pix[m], W[m] * c)
            m = (mat == MIRROR) & more
            if m.any():
                counts[fx.REFLECTION] += int(m.sum())
                R = reflect_dirs(D[m], N[m])
                new.append((P[m], R, W[m] * fs.colour[k[m]], pix[m], k[m], part[m]))
            m = (mat == GLASS) & more
            if m.any():
                new += _glass(fs, P[m], N[m], D[m], W[m], pix[m], k[m], part[m], counts)
        if not new:
            break
        O = np.concatenate([x[0] for x in new])
        D = np.concatenate([x[1] for x in new])
        W = np.concatenate([x[2] for x in new])
        pix = np.concatenate([x[3] for x in new])
        left = np.concatenate([x[4] for x in new])
        left_part = np.concatenate([x[5] for x in new])
    return image


def _glass(fs, P, N, D, W, pix, k, part, counts) -> list[tuple]:
    T, R, tir, refl = refract_dirs(fs, D, N, k)
    W = W * fs.colour[k]
    counts[fx.TIR] += int(tir.sum())
    counts[fx.REFRACTION] += int((~tir).sum())
    split = np.array([bool(fs.fresnel[i]) for i in range(len(fs.fresnel))])[k] & ~tir
    counts[fx.FRESNEL] += int(split.sum())
    through = ~tir
    w = W[through] * (1 - refl[through])[:, None]
    out = [(P[through], T[through], w, pix[through], k[through], part[through])]
    back = tir | split
    out.append((P[back], R[back], W[back] * refl[back][:, None], pix[back], k[back], part[back]))
    return out


def _all_stages(fs, P, N, D, W, pix, k, part, mat, image, counts, more, lit) -> list[tuple]:
    """Every effect on every hit, weighted by what the material wants (for the benchmark)."""
    matte = (mat == MATTE)[:, None]
    c = shade_matte(fs, P, N, D, k, counts, lit, part)
    np.add.at(image, pix, W * c * matte)
    if not more:
        return []
    counts[fx.REFLECTION] += len(P)
    mirror = reflect_dirs(D, N)
    T, R, tir, refl = refract_dirs(fs, D, N, k)
    counts[fx.REFRACTION] += len(P)
    counts[fx.FRESNEL] += len(P)
    glass = mat == GLASS
    wm = W * fs.colour[k] * (mat == MIRROR)[:, None]
    wr = W * fs.colour[k] * (glass * refl)[:, None]
    wt = W * fs.colour[k] * (glass * (1 - refl))[:, None]
    return [(P, mirror, wm, pix, k, part), (P, R, wr, pix, k, part), (P, T, wt, pix, k, part)]


def camera_rays(scene: Scene, w: int, h: int, rows: slice | None = None):
    """(origins, directions) of the camera's pixel rays, row by row from the top left."""
    cam = scene.camera
    f, r, u = (_fv(v) for v in cam.basis())
    width = _f(cam.width)
    height = width * h / w
    ys = np.arange(h)[rows] if rows is not None else np.arange(h)
    xs = np.arange(w)
    sx = width * ((2 * xs + 1) / (2 * w) - 0.5)
    sy = height * (0.5 - (2 * ys + 1) / (2 * h))
    SX, SY = np.meshgrid(sx, sy)
    D = f + SX.reshape(-1, 1) * r + SY.reshape(-1, 1) * u
    O = np.broadcast_to(_fv(cam.eye), D.shape).copy()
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
        from ..errors import RaysolveError

        raise RaysolveError("the scene has no [camera], so it cannot be drawn")
    w, h = size
    counts = counts if counts is not None else fx.Counts()
    fs = float_scene(scene)
    out = np.zeros((h, w, 3))
    step = max(1, -(-h // chunks))
    for y0 in range(0, h, step):
        rows = slice(y0, min(h, y0 + step))
        O, D = camera_rays(scene, w, h, rows)
        out[rows] = trace_rays(fs, O, D, counts, everything).reshape(-1, w, 3)
        if progress:
            progress(rows.stop, h)
    return out


def render_rgb8(scene: Scene, size: tuple[int, int], **kw) -> np.ndarray:
    return to_rgb8(render(scene, size, **kw))
