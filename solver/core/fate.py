"""The one sentence that says what the ray itself does, for a shape whose working has no
words of its own for it (a cylinder, a triangle): read from its crossings, never decided again."""

from __future__ import annotations

from .crossings import Crossings
from .derivation import Working
from .entities import Ray


def fate_step(w: Working, ray: Ray, found: Crossings) -> None:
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
