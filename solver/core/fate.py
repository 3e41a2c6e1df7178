"""The one sentence that says what the ray itself does, for a shape whose working has no
words of its own for it (a cylinder, a triangle): read from its crossings, never decided again."""

from __future__ import annotations

import sympy as sp

from .crossings import Crossings, Line
from .derivation import Working
from .entities import Ray
from .exact import sign


def fate_step(w: Working, ray: Ray, found: Crossings) -> None:
    if found.line is Line.ALONG:
        _along(w, ray, found)
        return
    fate = found.fate()
    first, nxt = found.first_hit, found.next
    if fate in ("misses", "parallel", "lies-in"):
        w.step(f"ray-{fate}")
    elif fate == "behind":
        w.step("ray-behind")
    elif fate == "starts-inside":
        w.step("ray-starts-inside", point=nxt.point, t=nxt.t)
    elif fate == "starts-on":
        if nxt is not None:
            w.step("ray-starts-on-next", start=ray.origin, point=nxt.point, t=nxt.t)
        else:
            w.step("ray-starts-on", start=ray.origin)
    else:
        w.step("ray-hits", point=first.point, t=first.t)


def _along(w: Working, ray: Ray, found: Crossings) -> None:
    """A line that runs in the surface for the stretch ``found.along`` of t (its ends, where
    finite, are the crossings): where the ray itself is on the surface."""
    lo, hi = found.along
    ends = {c.t: c for c in found.items}
    if hi != sp.oo and sign(hi) < 0:
        w.step("ray-behind")
    elif lo == -sp.oo or sign(lo) <= 0:
        if hi == sp.oo:
            w.step("ray-along-from-start", start=ray.origin)
        elif sign(hi) == 0:  # the stretch ends where the ray starts: nothing of it ahead
            w.step("ray-starts-on", start=ray.origin)
        else:
            end = ends[hi]
            w.step("ray-along-from-start-until", start=ray.origin, point=end.point, t=end.t)
    elif hi == sp.oo or hi == lo:
        first = ends[lo]
        key = "ray-along-ahead-on" if hi == sp.oo else "ray-hits"
        w.step(key, point=first.point, t=first.t)
    else:
        first, end = ends[lo], ends[hi]
        w.step("ray-along-ahead", point=first.point, t=first.t, end=end.point, t_end=end.t)
