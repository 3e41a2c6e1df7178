"""A t given with a point: ``(…) at t = 2``, ``at t = 2, (…)``, ``t = 2: (…)`` (and ``P(2) =
(…)``, which the reader reads with its label). Each says the point is the ray's point P(t)
there, so the point carries its t (``Piece.at``), the claim the checker marks; a t given apart
from the points (``t = 1, t = 2, (…), (…)``, ``t = 1, (…)``) pairs with none, as before."""

from __future__ import annotations

import re
from dataclasses import replace
from itertools import pairwise

from .pieces import Piece

#: what stands between a point and the t after it: '(…) at t = 2', '(…) on the side at t = 2'
_AFTER = re.compile(
    r"\s*(?:[^\W\d_]+\s+)*?(?:(?:at|when|where|for|with)\s+)?t_?\d?\s*=\s*\Z", re.IGNORECASE
)
#: what stands before a t the point after it goes with, and between them: 'at t = 2, (…)'
_BEFORE = re.compile(r"[,;]\s*(?:[^\W\d_]+\s+)*?at\s+t_?\d?\s*=\s*\Z", re.IGNORECASE)
_COMMA = re.compile(r"\s*[,:]\s*(?:[^\W\d_]+\s+)*\Z")
#: 't = 2: (…)' (or 'at t = 2: (…)')
_BEFORE_COLON = re.compile(r"[,;]\s*(?:[^\W\d_]+\s+)*?t_?\d?\s*=\s*\Z", re.IGNORECASE)
_COLON = re.compile(r"\s*:\s*(?:[^\W\d_]+\s+)*\Z")

#: the labels a t given with a point may carry (a label word may relabel it: 'enters at t = 3')
_T = ("t", "entry", "exit", "first")


def with_t(pieces: list[Piece], text: str) -> list[Piece]:
    """The pieces, each point given with a t carrying it (``at``): the t right after the point
    first ('(…) at t = 2, (…)': the 2 is the first point's), then the t right before it."""
    if not any(p.kind == "number" and p.label in _T for p in pieces):
        return pieces  # no t at all: the common case, at once
    order = sorted(range(len(pieces)), key=lambda k: pieces[k].column)
    columns = [pieces[k].column for k in order]
    shared = {c for c in columns if columns.count(c) > 1}  # a ± reading: two values in one place
    out, taken = list(pieces), set()
    after = [k for k in order if not _names_part(pieces[k])]  # '(…) on the side at t = 2'
    for a, b in pairwise(after):
        point, t = out[a], out[b]
        if _is_t(t, shared) and _is_point(point, shared) and _AFTER.match(_between(point, t, text)):
            out[a], taken = replace(point, at=t), taken | {b}
    for a, b in pairwise(order):
        t, point = out[a], out[b]
        if a in taken or not (_is_t(t, shared) and _is_point(point, shared)):
            continue
        before, gap = _before(out, order, a, text), _between(t, point, text)
        if (_BEFORE.search(before) and _COMMA.match(gap)) or (
            _BEFORE_COLON.search(before) and _COLON.match(gap)
        ):
            out[b], taken = replace(point, at=t), taken | {a}
    return out


def _names_part(piece: Piece) -> bool:
    return piece.kind == "word" and str(piece.value).startswith("part-")


def _is_t(piece: Piece, shared: set[int]) -> bool:
    return piece.kind == "number" and piece.label in _T and piece.column not in shared


def _is_point(piece: Piece, shared: set[int]) -> bool:
    return piece.kind == "point" and piece.at is None and piece.column not in shared


def _between(a: Piece, b: Piece, text: str) -> str:
    return text[a.column + len(a.text) : b.column]


def _before(pieces: list[Piece], order: list[int], k: int, text: str) -> str:
    """The text before piece ``k``, from the end of the piece before it (from a ',' put at the
    start of the answer, for the first)."""
    at = order.index(k)
    if not at:
        return "," + text[: pieces[k].column]
    prev = pieces[order[at - 1]]
    return text[prev.column + len(prev.text) : pieces[k].column]
