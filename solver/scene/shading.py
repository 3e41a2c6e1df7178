"""Shading a matte surface for the one tracer: ambient light plus each light in front of the
surface that a shadow ray reaches unblocked, Lambert's cos θ = n·L (the rule for a light at
the hit point itself is the tracer's: it lights nothing). Written over the arithmetic, as the
tracer is; :class:`Shading` is the part of :class:`~solver.scene.tracer.Tracer` that does it.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..core.floats import NEAR
from . import effects as fx
from .arith import put
from .records import Batch, Shadow


class Shading:
    """The tracer's matte surfaces: shading, shadow rays, and every effect at every hit."""

    def _matte(self, b: Batch, P, N, k, part, image, albedo=None) -> list[Batch]:
        """Shade rays that met object ``k`` (or each its own, an array: :meth:`_mattes`)."""
        if albedo is None:
            albedo = self.ar.colour(self.scene.primitives[k].material.colour, len(b))
        colour = albedo * self._shade(b, P, N, k, part) if self.lit else albedo
        np.add.at(image, b.pix, b.W * colour)
        if self.records is not None:
            for j, i in enumerate(b.seg):
                self._set(i, effect="matte", colour=tuple(colour[j]))
        return []

    def _mattes(self, hits: list[tuple], image) -> None:
        """A picture's matte hits of one bounce, (rays, P, N, object, part) per object, shaded
        as one batch: one walk of the shadow rays through the scene instead of one per object.
        Each ray's colour is what its object's own batch gives it, and the colours reach the
        image in the same order (object by object), so the picture is the same to the bit."""
        if len(hits) < 2:
            for hit in hits:
                self._matte(*hit, image)
            return
        ar, prims = self.ar, self.scene.primitives
        b = self._join([h[0] for h in hits])
        P = ar.join([h[1] for h in hits])
        # a vector for each ray: a form may give one for all (a plane's bounded normal)
        N = ar.join([ar.vwhere(np.ones(len(h[0]), bool), h[2], h[2]) for h in hits])
        k = np.concatenate([np.full(len(h[0]), h[3]) for h in hits])
        part = np.concatenate([h[4] for h in hits])
        albedo = np.concatenate([ar.colour(prims[h[3]].material.colour, len(h[0])) for h in hits])
        self._matte(b, P, N, k, part, image, albedo)

    def _shade(self, b: Batch, P, N, k, part) -> np.ndarray:
        """ambient + Σ lit lights' colour × intensity × cos θ, per ray (n, 3)."""
        ar, n = self.ar, len(b)
        side = ar.sign(ar.dot(N, b.D))
        self._unsure(b, side == 2, "side")
        nf = ar.flip(side > 0, N)
        if self.records is not None:
            for j, i in enumerate(b.seg):
                self._set(i, flipped=bool(side[j] > 0))
        total = ar.colour([self.scene.ambient] * 3, n)
        cast = np.zeros(n, bool)
        for light in self.scene.lights:
            L = ar.towards(light.position, P)
            near = ar.sign(ar.dot(L, L))
            self._unsure(b, near == 2, "light-at-point")
            at_point = near == 0  # the light is at the point itself: it has no direction there
            cos, _ = ar.cosine(nf, ar.vwhere(at_point, nf, L))
            s_cos = ar.sign(cos)
            self._unsure(b, (s_cos == 2) & ~at_point, "light-front")
            cast = (s_cos == 1) & ~at_point
            self.counts[fx.SHADOW] += int(cast.sum())
            blocked, blocker, s_at, rows = self._blocked(b, P, L, k, part, cast)
            lit = cast & ~blocked
            self.counts[fx.LAMBERT] += int(lit.sum())
            value = ar.value(cos)
            add = ar.colour(light.colour, n) * light_scale(ar, light)
            total = total + np.where(lit[:, None], add * _col(value), 0)
            if self.records is not None:
                for j, i in enumerate(b.seg):
                    self.records[i].shadows.append(
                        Shadow(
                            light,
                            value[j] if not at_point[j] else None,
                            blocker[j],
                            s_at[j],
                            bool(cast[j]),
                            rows[j],
                            bool(at_point[j]),
                        )
                    )
        return total

    def _blocked(self, b: Batch, P, L, k, part, cast):
        """Which shadow rays P + sL (0 < s < 1) meet an object; the first blocker and its s.
        ``k``: the object the rays start on (one for all, or an array of one per ray)."""
        ar, n = self.ar, len(b)
        blocked = np.zeros(n, bool)
        kept = self.records is not None  # a traced ray's record: each blocker, the first one
        blocker, s_at = ([None] * n, [None] * n) if kept else (_NONE, _NONE)
        rows: list[list] = [[] for _ in range(n)] if kept else _NONE  # type: ignore[assignment]
        idx = np.flatnonzero(cast)
        if not len(idx):
            return blocked, blocker, s_at, rows
        Ps, Ls, parts, starts = P[idx], L[idx], part[idx], np.broadcast_to(k, n)[idx]
        best = ar.none(len(idx))
        everyone = np.arange(len(idx))
        # a picture asks only whether a shadow ray is blocked: a ray blocked for certain need
        # not meet the later objects (bounded floats ask them still: one may be unsure)
        any_hit = not kept and self.mode != "adaptive"
        for j, some, _ in self.tests(Ps, Ls, np.ones(len(idx))):  # blockers before the light
            if any_hit:
                free = ~blocked[idx if some is None else idx[some]]
                if not free.all():
                    some = np.flatnonzero(free) if some is None else some[free]
                    if not len(some):
                        continue
            s, _, extra = self.ahead(j, Ps, Ls, starts, parts, some)
            some = everyone if some is None else some  # the answers are for these rays
            below, unsure = ar.below(s, 1)
            if self.mode == "adaptive":
                unsure = unsure | extra[0]
            elif self.mode == "float":
                if kept:
                    self._near(b.seg[idx[some]], extra, j, s, best[some], "shadow")
            elif extra is not None and kept:
                for r, found in zip(idx, extra, strict=True):
                    rows[r].append((self.scene.primitives[j], found))
            if unsure.any():
                self._unsure(b[idx], put(some, unsure, np.zeros(len(idx), bool)), "shadow")
            blocked[idx[some]] |= below
            if self.records is None:
                continue  # the first blocker and its s are for a traced ray's record
            first = below & ar.less(s, best[some])
            best = put(some[first], s[first], best)
            for r in idx[some[first]]:
                blocker[r] = self.scene.primitives[j]
        if self.records is not None:
            for r, v in zip(idx, ar.value(best), strict=True):
                s_at[r] = v if blocker[r] is not None else None
        return blocked, blocker, s_at, rows

    def _near(self, seg, why, k: int, t, best, ray: str = "ray") -> None:
        """Float: each decision within the rounding on a traced ray's way (the shape forms'
        ``why``, and two objects met at t within the rounding of each other), kept in
        ``near`` as (segment, 'decision:object'); float's answer is then its best guess.
        ``seg``: the segments of the rays ``why``, ``t`` and ``best`` are for."""
        if self.records is None or why is None:
            return
        name = self.scene.primitives[k].name
        with np.errstate(invalid="ignore"):
            tie = np.abs(t - best) <= NEAR * np.maximum(np.abs(t), np.abs(best))
        tail = "" if ray == "ray" else f":{ray}"
        for j, i in enumerate(seg):
            if why[j]:
                self.near.append((int(i), f"{why[j]}:{name}{tail}"))
            if tie[j] and ray == "ray":  # two objects at one t: which is nearest
                self.near.append((int(i), f"nearest:{name}"))

    def _every_effect(self, b: Batch, P, N, kind: str) -> None:
        """A tracer that does not look at its scene computes every effect at every hit (the
        benchmark's comparison): what this material does not use is computed and dropped."""
        ar = self.ar
        if kind != "matte" and self.scene.lights:
            self._shade(b, P, N, -1, ar.no_part(len(b)))
        if kind != "mirror":
            ar.reflect(b.D, N)
            self.counts[fx.REFLECTION] += len(b)
        if kind != "glass":
            ar.refract(b.D, N, 1.5, "schlick")
            self.counts[fx.REFRACTION] += len(b)
            self.counts[fx.FRESNEL] += len(b)


class _Nothing:
    """What a picture's shadow rays keep of each ray's blockers (no record): nothing."""

    def __getitem__(self, j):
        return None


_NONE = _Nothing()


def light_scale(ar, light):
    return light.intensity if ar.name == "exact" else float(light.intensity)


def _col(values) -> np.ndarray:
    return np.asarray(values, dtype=object if np.asarray(values).dtype == object else float)[
        :, None
    ]
