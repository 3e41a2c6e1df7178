"""Phrases students write for what the reader already reads, rewritten into its own words
before the maths is found: 'the sphere of radius √5 about the origin' is 'the sphere of radius
√5 centred at the origin', 'r² = 5' is 'radius squared 5', 'the sphere |P| = √5' is the sphere
of radius √5 centred at the origin, 'P = (1, 0, 0) + t·v, where v = (1, 0, −2)' is the ray
(1, 0, 0) + t(1, 0, −2), 'travels in the direction of the point B' is 'passes through B' (the
two-point ray, whose reading says v = B − A). Nothing is read here: words become words.
"""

from __future__ import annotations

import re

_SHAPE = r"(sphere|ball|globe)"
_REWRITES = (
    # 'the sphere of radius 5 about the origin', 'a ball of radius √5 at the origin'
    (
        re.compile(_SHAPE + r" (of radius [^\s,;?!]+) (?:about|around|at) the origin\b", re.I),
        r"\1 \2 centred at the origin",
    ),
    # 'with r² = 5', 'r^2 = 5': the radius squared
    (re.compile(r"(?<![\w|‖])r ?(?:²|\^ ?2) ?= ?(?=[\d(√s])"), "radius squared "),
    # 'the sphere |P| = √5', '‖P‖ = 3': the points at that distance from the origin
    (
        re.compile(_SHAPE + r" (?:\|P\||‖P‖) ?= ?([^\s,;?!]+?)(?=[\s,;?!]|\.(?:\s|$)|$)", re.I),
        r"\1 of radius \2 centred at the origin",
    ),
    # 'travels in the direction of the point (3, 1, 2)': towards a point, the two-point ray
    (re.compile(r"\b(?:in the direction of|towards?) the point\b", re.I), "through the point"),
)
#: 'P = (1, 0, 0) + t·v, where v = (1, 0, −2)': v written into a ray whose start is written
#: (P₀ + tv with both given apart is read elsewhere)
_NAMED_V = re.compile(
    r"\) ?\+ ?t ?[·*]? ?v\b(?P<gap>[^()]{0,30}?),? (?:where|with) v ?= ?(?P<v>\([^()]*\))"
)


def phrased(text: str) -> str:
    """``text`` with the phrases above in the reader's own words."""
    for pattern, words in _REWRITES:
        text = pattern.sub(words, text)
    return _NAMED_V.sub(lambda m: f") + t{m['v']}{m['gap']}", text)
