"""The notes' L: the unit vector pointing TOWARDS the light (R = 2(n·L)n − L), as typed for
``reflect --light`` or written ``L = …`` in a question. The light itself travels along v = −L."""

from __future__ import annotations

import sympy as sp

from ..core.vector import Vec3
from .objects import parse_vector


def parse_light(text: str) -> Vec3:
    """L as typed: ``(0, 3/5, 4/5)``, ``L = (0, 0·6, 0·8)``, ``\\vec{L} = …``."""
    return parse_vector(text)


def travelling(text: str) -> str:
    """The text of v = −L, the direction the light travels, for the solver's --direction."""
    v = -parse_light(text)
    return "(" + ", ".join(sp.sstr(c) for c in v) + ")"
