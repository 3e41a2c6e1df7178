"""The one tracer: rays through a scene's primitives, in the arithmetic the mode chooses.

``trace`` runs it exactly (with the working), ``render`` vectorised in float64, the certified
path in bounded floats: the loop below is the same for all three (:mod:`.arith` holds what
differs). Rays travel in batches, one bounce at a time: every ray against every primitive
(:meth:`Tracer.nearest`), then each hit object's material does what it does — matte: shade,
with a shadow ray to each light in front of it; mirror: reflect; glass: refract, and with
``fresnel`` split. The tracer is assembled from the effects the scene calls for
(:func:`~solver.scene.effects.effects_for`): the others have no handler.

A scene of ``CULL_FROM`` objects or more tests a ray only against the objects whose bounding
box (:mod:`.bvh`, widened for rounding, walked by the whole batch) it reaches, still in the
order listed; an exact trace that keeps its working asks every object, as it lists them all.

Rules decided here once, for every arithmetic:
- nearest: the first crossing with t > 0. The surface a ray starts on meets it at t = 0, which
  is not ahead (the shapes drop that crossing by algebra in floats, never by a tolerance). On a
  tie — two surfaces at the same t — the primitive listed first in the scene is taken; in
  bounded floats a tie that is not exact cannot be told apart, and the ray is unsure.
- a light exactly at the hit point has no direction there: it does not light the point.
- a ray that grazes glass (n·v = 0) carries on unchanged.
- a path whose weight is below ``MIN_WEIGHT`` in every channel is not followed (it cannot
  change a pixel by a level); a traced ray is followed for at most ``MAX_SEGMENTS`` segments.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from typing import Any

import numpy as np

from . import effects as fx
from .arith import ARITHMETICS, put
from .bvh import Hierarchy
from .model import Scene
from .records import Batch, Segment, Unsure, by_object
from .shading import Shading, _col

MIN_WEIGHT = 2.0**-10
MAX_SEGMENTS = 256
#: from this many objects a scene's rays are tested only against the boxes they reach
CULL_FROM = 8


class Tracer(Shading):
    """A scene in one arithmetic ('exact', 'float' or 'adaptive'), holding handlers only for
    the materials it has."""

    def __init__(
        self,
        scene: Scene,
        mode: str = "exact",
        counts: fx.Counts | None = None,
        everything: bool = False,
        cull: bool | None = None,
        arithmetic=None,
    ):
        """``cull``: test rays only against the objects whose boxes they reach (None: when the
        scene has ``CULL_FROM`` objects or more); ``arithmetic``: another one for ``mode``
        (adaptive's interval rungs, :mod:`.interval`)."""
        self.scene = scene
        self.mode = mode
        self.ar = arithmetic if arithmetic is not None else ARITHMETICS[mode]()
        self.forms = [self.ar.form(p.shape) for p in scene.primitives]
        self.effects = fx.effects_for(scene)
        self.counts = counts if counts is not None else fx.Counts()
        self.everything = everything
        kinds = scene.material_kinds()
        self.handlers = {
            k: getattr(self, f"_{k}") for k in ("matte", "mirror", "glass") if k in kinds
        }
        self.lit = fx.SHADOW in self.effects or (everything and bool(scene.lights))
        self.records: list[Segment] | None = None
        self.unsure: list[tuple[int, str]] = []
        self._black = tuple(self.ar.colour((0, 0, 0), 1)[0])
        if cull is None:
            cull = len(self.forms) >= CULL_FROM
        tree = Hierarchy([p.shape for p in scene.primitives]) if cull else None
        self.bvh = tree if tree is not None and tree.bounded else None

    # --- the loop -----------------------------------------------------------------------

    def run(self, O, D, record: bool = False) -> np.ndarray:
        """The colour (n, 3) brought back along each ray O + tD; ``record`` keeps every
        segment in ``records`` (depth first, as a reader follows a split)."""
        ar = self.ar
        n = len(D)
        self.records = [] if record else None
        self.unsure = []
        self.near: list[tuple[int, str]] = []  # float: decisions within the rounding
        ar.explain = record
        image = ar.colour((0, 0, 0), n)
        one, none = ar.colour((1, 1, 1), n), np.full(n, -1)
        b = Batch(O, D, one, np.arange(n), none, ar.no_part(n), none.copy())
        for depth in range(self.scene.max_bounces + 1):
            if len(b) == 0:
                break
            b.depth = depth
            self._open(b)
            t, k, part = self.nearest(b)
            gone = k < 0
            if gone.any():
                bg = ar.colour(self.scene.background, int(gone.sum()))
                np.add.at(image, b.pix[gone], b.W[gone] * bg)
                if record:
                    for i in b.seg[gone]:
                        self._set(i, effect="leaves-scene", colour=tuple(bg[0]))
            children: list[Batch] = []
            mattes: list[tuple] = []  # a picture's matte hits, shaded together after the loop
            for obj, rays in by_object(k, ~gone):
                children += self._hit(b[rays], t[rays], obj, part[rays], image, mattes)
            self._mattes(mattes, image)
            b = self._join(children)
            if record and len(self.records) >= MAX_SEGMENTS:
                break
        if self.records is not None:
            self.records = _depth_first(self.records)
        return ar.tidy(image)

    def nearest(self, b: Batch):
        """(t, object, part) of each ray's nearest hit ahead; object −1 where it escapes. Each
        object's answers are compared, and kept, for the rays that reach its box alone."""
        ar = self.ar
        n = len(b)
        best_t, best_k, best_p = ar.none(n), np.full(n, -1), ar.no_part(n)
        unsure, why = np.zeros(n, bool), np.full(n, "", dtype=object)
        everyone = np.arange(n)
        for k, rays, entry in self.tests(b.O, b.D):
            if rays is not None and self.mode == "float":
                rays = rays[~(entry > best_t[rays])]  # its box is beyond the nearest hit so far
                if not len(rays):
                    continue
            t, part, extra = self.ahead(k, b.O, b.D, b.left, b.part, rays)
            rays = everyone if rays is None else rays
            if self.mode == "adaptive":
                new = extra[0] & ~unsure[rays]
                kind = self.scene.primitives[k].shape.kind
                why[rays[new]] = [f"{w}:{kind}" for w in extra[1][new]]
                unsure[rays] |= extra[0]
            elif self.mode == "float" and self.records is not None:
                self._near(b.seg[rays], extra, k, t, best_t[rays])
            elif extra is not None and self.records is not None:
                for i, found in zip(b.seg, extra, strict=True):
                    self.records[i].candidates.append((self.scene.primitives[k], found))
            so_far = best_t[rays]
            tie = ar.unsure(t, so_far) & ~unsure[rays]
            if tie.any():
                why[rays[tie]] = "nearest"
                unsure[rays[tie]] = True
            closer = ar.less(t, so_far)
            if closer.any():
                won = rays[closer]
                best_t, best_k[won] = put(won, t[closer], best_t), k
                best_p = put(won, part[closer], best_p)
        self._give_up(b, unsure, why)
        return best_t, np.where(unsure, -2, best_k), best_p

    def tests(self, O, D, tmax=None):
        """(object, rays, entry t) in the order the scene lists the objects, for each object a
        ray of the batch can meet: ``rays`` the indices of the rays that reach its box (with
        each one's t there), or None for every ray (a scene not culled, an unbounded object,
        an exact trace keeping its working). ``tmax``: only rays that reach a box before it."""
        Of = Df = None
        if self.bvh is not None and not (self.records is not None and self.ar.working):
            Of, Df = self.ar.approx(O), self.ar.approx(D)
        if Of is None or not (np.isfinite(Of).all() and np.isfinite(Df).all()):
            for k in range(len(self.forms)):  # (rays beyond float64's range: every object)
                yield k, None, None
            return
        r, k, e = self.bvh.candidates(Of, Df, tmax)
        order = np.lexsort((r, k))
        r, k, e = r[order], k[order], e[order]
        objects, starts = np.unique(k, return_index=True)
        ends = np.append(starts[1:], len(k)) if len(k) else starts
        found = {int(o): (a, z) for o, a, z in zip(objects, starts, ends, strict=True)}
        for obj in sorted({*found, *(int(u) for u in self.bvh.unbounded)}):
            if obj in found:
                a, z = found[obj]
                yield obj, r[a:z], e[a:z]
            else:
                yield obj, None, None

    def ahead(self, k: int, O, D, starts, part, rays=None):
        """The arithmetic's ``ahead`` for object ``k`` (t, part, extra): for every ray, or for
        the ``rays`` given (indices, ascending), in their order; ``starts``: the object each ray
        starts on."""
        ar, form = self.ar, self.forms[k]
        if rays is None:
            self.counts["intersection"] += len(D)
            return ar.ahead(form, O, D, starts == k, part)
        self.counts["intersection"] += len(rays)
        t, p, extra = ar.ahead(form, O[rays], D[rays], starts[rays] == k, part[rays])
        return t, p, (extra if self.mode == "adaptive" else None)

    # --- one object's hits ----------------------------------------------------------------

    def _hit(self, b: Batch, t, k: int, part, image, mattes: list) -> list[Batch]:
        if k < 0:  # -2: unsure rays, already given up
            return []
        ar, prim = self.ar, self.scene.primitives[k]
        P = ar.points(b.O, b.D, t)
        N = ar.normals(self.forms[k], P, part)
        if self.records is not None:
            for j, i in enumerate(b.seg):
                self._set(
                    i,
                    hit=prim,
                    t=ar.plain(t[j]),
                    point=ar.plain(P[j]),
                    normal=ar.plain(N[j]),
                    part=part[j],
                    point_bound=_bound(P, j),
                )
        if self.everything:
            self._every_effect(b, P, N, prim.material.kind)
        if prim.material.kind == "matte" and self.records is None:
            mattes.append((b, P, N, k, part))
            return []
        return self.handlers[prim.material.kind](b, P, N, k, part, image)

    def _children(self, b: Batch, P, directions, weights, k: int, part, keep=None) -> Batch:
        m = np.ones(len(b), bool) if keep is None else keep
        heavy = _heavy(weights) & m
        kids = Batch(
            P[heavy],
            directions[heavy],
            weights[heavy],
            b.pix[heavy],
            np.full(int(heavy.sum()), k),
            part[heavy],
            np.full(int(heavy.sum()), -1),
        )
        kids.parents = b.seg[heavy]  # type: ignore[attr-defined]
        return kids

    def _bounces_left(self, b: Batch) -> bool:
        if b.depth < self.scene.max_bounces:
            return True
        if self.records is not None:
            for i in b.seg:
                self._set(i, effect="max-bounces")
        return False

    def _mirror(self, b: Batch, P, N, k: int, part, image) -> list[Batch]:
        if not self._bounces_left(b):
            return []
        ar, mat = self.ar, self.scene.primitives[k].material
        R, sure, sols = ar.reflect(b.D, N)
        self._unsure(b, ~sure, "mirror")
        self.counts[fx.REFLECTION] += len(b)
        if self.records is not None:
            for j, i in enumerate(b.seg):
                self._set(i, effect="reflection")
                if sols is not None:
                    self._note(i, reflect=sols[j])
        W = b.W * ar.colour(mat.colour, len(b))
        return [self._children(b, P, R, W, k, part, keep=sure)]

    def _glass(self, b: Batch, P, N, k: int, part, image) -> list[Batch]:
        if not self._bounces_left(b):
            return []
        ar, mat = self.ar, self.scene.primitives[k].material
        side = ar.sign(ar.dot(N, b.D))
        self._unsure(b, side == 2, "glass-side")
        graze = side == 0
        out: list[Batch] = []
        if graze.any():
            if self.records is not None:
                for i in b.seg[graze]:
                    self._set(i, effect="graze")
            out.append(self._children(b, P, b.D, b.W, k, part, keep=graze))
        go = (side != 0) & (side != 2)
        if not go.any():
            return out
        g = b[go]
        T, R, tir, refl, sure, sols = ar.refract(g.D, N[go], mat.ior, mat.fresnel)
        self._unsure(g, ~sure, "tir")
        W = g.W * ar.colour(mat.colour, len(g))
        self.counts[fx.TIR] += int(tir.sum())
        self.counts[fx.REFRACTION] += int((~tir).sum())
        split = (~tir) & bool(mat.fresnel)
        self.counts[fx.FRESNEL] += int(split.sum())
        if self.records is not None:
            for j, i in enumerate(g.seg):
                effect = (
                    "total-internal-reflection"
                    if tir[j]
                    else "fresnel-split"
                    if split[j]
                    else "refraction"
                )
                self._set(i, effect=effect, fresnel=(refl[j], 1 - refl[j]) if split[j] else None)
                if sols is not None:
                    self._note(i, refract=sols[j][0], fresnel=sols[j][1])
        through = ~tir & sure
        back = (tir | split) & sure
        keep_r = _col(refl)
        out.append(self._children(g, P[go], R, W * keep_r, k, part[go], keep=back))
        out.append(self._children(g, P[go], T, W * (1 - keep_r), k, part[go], keep=through))
        return out

    # --- records ---------------------------------------------------------------------------

    def _open(self, b: Batch) -> None:
        if self.records is None:
            return
        parents = getattr(b, "parents", np.full(len(b), -1))
        for j in range(len(b)):
            seg = Segment(
                len(self.records),
                None if parents[j] < 0 else int(parents[j]),
                b.depth,
                self.ar.plain(b.O[j]),
                self.ar.plain(b.D[j]),
                tuple(b.W[j]),
                colour=self._black,
            )
            self.records.append(seg)
            b.seg[j] = seg.index

    def _set(self, i: int, **values: Any) -> None:
        if self.records is not None and i >= 0:
            for name, v in values.items():
                setattr(self.records[i], name, v)

    def _note(self, i: int, **solutions: Any) -> None:
        if self.records is not None and i >= 0:
            self.records[i].working.update(solutions)

    def _unsure(self, b: Batch, mask: np.ndarray, decision: str) -> None:
        if mask.any():
            self._give_up(b, mask, np.full(len(b), decision, dtype=object))

    def _give_up(self, b: Batch, mask: np.ndarray, why: np.ndarray) -> None:
        """Bounded floats: rays whose decisions are not certain are dropped; the first is
        reported (a traced ray then goes to the exact tracer, whole)."""
        dropped = np.flatnonzero(mask)
        self.unsure += [(int(b.seg[j]), str(why[j])) for j in dropped]
        if len(dropped) and self.records is not None:
            raise Unsure(int(b.seg[dropped[0]]), str(why[dropped[0]]))

    def _join(self, parts: list[Batch]) -> Batch:
        parts = [p for p in parts if len(p)]
        ar = self.ar
        if not parts:
            return Batch(
                ar.join([]),
                ar.join([]),
                np.empty((0, 3)),
                np.empty(0, int),
                np.empty(0, int),
                ar.no_part(0),
                np.empty(0, int),
            )
        b = Batch(
            ar.join([p.O for p in parts]),
            ar.join([p.D for p in parts]),
            np.concatenate([p.W for p in parts]),
            np.concatenate([p.pix for p in parts]),
            np.concatenate([p.left for p in parts]),
            np.concatenate([p.part for p in parts]),
            np.concatenate([p.seg for p in parts]),
        )
        parents = [getattr(p, "parents", np.full(len(p), -1)) for p in parts]
        b.parents = np.concatenate(parents)  # type: ignore[attr-defined]
        return b


def _heavy(weights: np.ndarray) -> np.ndarray:
    """The rays whose weight reaches MIN_WEIGHT in some channel (worth following)."""
    if weights.dtype == object:
        return np.array([max(float(x) for x in w) >= MIN_WEIGHT for w in weights], bool)
    return weights.max(axis=1) >= MIN_WEIGHT


def _bound(P, j: int) -> float | None:
    bounds = getattr(P, "bounds", None)
    return float(bounds()[j].max()) if bounds else None


def _depth_first(records: list[Segment]) -> list[Segment]:
    """The records in the order a reader follows the path: each split's parts in turn."""
    kids: dict[int | None, list[Segment]] = {}
    for s in records:
        kids.setdefault(s.parent, []).append(s)
    out: list[Segment] = []
    stack = list(reversed(kids.get(None, [])))
    while stack:
        s = stack.pop()
        out.append(s)
        stack += reversed(kids.get(s.index, []))
    new = {s.index: i for i, s in enumerate(out)}
    for s in out:
        s.index = new[s.index]
        s.parent = None if s.parent is None else new[s.parent]
    return out
