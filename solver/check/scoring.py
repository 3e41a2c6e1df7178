"""The one scoring rule, the same for every kind of question.

1. Each part the question asks for has a weight: 1 each unless the exercise sets them
   (``[check.weights]``; a set of points shares its weight equally, as the t values do a
   weight given to ``t``, and a weight of 0 leaves a part out). The weights are scaled to add
   up to 1.
2. A part earns its weight when it is right, or right from the answer's own earlier wrong value
   (follow-through).
3. Whatever else the answer states is marked too: right, it weighs nothing; wrong (a point too
   many, a wrong t beside the point, "touches" for a ray that crosses), it counts as a wrong part
   weighing as much as an asked part on average (1 / the number of asked parts).
4. The score is the weight earned over the total weight; the answer is right when every part is.

So ``(5/3, 0, -4/3)`` and ``t = 2/3`` both score 1/2 on plane-example (point ½ and side ½:
t alone is read as the point P(t), as for every kind), and a wrong t beside the right point and
side gives 2/3.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from .marks import Context, Marked
from .verdict import Part

ZERO = sp.Integer(0)


def key(name: str, kind: str, table: dict | None = None) -> str:
    """The weight a part takes: 'points' for each point of a set of points (a kind whose answer
    form weighs 'points': any shape met at several points); a numbered part ('t 1', 't 2') the
    weight the teacher gives its name ('t'), shared as a set of points shares its; else its own
    name."""
    if (name == "point" or name.startswith("point ")) and "points" in _weighable(kind):
        return "points"
    base, _, number = name.rpartition(" ")
    return base if table and number.isdigit() and base in table else name


@lru_cache(maxsize=64)
def _weighable(kind: str) -> tuple[str, ...]:
    from .. import problems

    return problems.of(kind).answer.weighable


def finish(m: Marked, ctx: Context) -> None:
    """Give every part of ``m`` its weight by the rule above."""
    shape = tuple((p.name, p.asked, p.credit) for p in m.parts)
    given = tuple(sorted(ctx.weights.items()))
    weights, m.score = _weights(ctx.solution.kind, shape, given)
    m.parts = [
        Part(p.name, p.expected, p.given, p.correct, p.how, w, p.asked)
        for p, w in zip(m.parts, weights, strict=True)
    ]


@lru_cache(maxsize=4096)
def _weights(kind: str, shape: tuple, given: tuple) -> tuple[tuple[sp.Rational, ...], sp.Rational]:
    """Each part's weight, from the parts' (name, asked, credit) and the teacher's weights, and
    the score they give."""
    weights = _shares(kind, shape, dict(given))
    total = sum(weights, ZERO)
    earned = sum((w for w, (_, _, credit) in zip(weights, shape, strict=True) if credit), ZERO)
    return weights, (earned / total if total else ZERO)


def _shares(kind: str, shape: tuple, table: dict) -> tuple[sp.Rational, ...]:
    asked = [name for name, is_asked, _ in shape if is_asked]
    if not asked:
        return tuple(sp.Integer(1) for _ in shape)
    shares: dict[str, int] = {}
    for name in asked:
        shares[key(name, kind, table)] = shares.get(key(name, kind, table), 0) + 1
    raw = {
        name: sp.Rational(table.get(key(name, kind, table), 1)) / shares[key(name, kind, table)]
        for name in asked
    }
    total = sum(raw.values(), ZERO)
    if total == 0:
        raw = {name: sp.Integer(1) for name in raw}
        total = sp.Integer(len(raw))
    average = sp.Integer(1) / len(asked)
    return tuple(
        raw[name] / total if is_asked else (ZERO if credit else average)
        for name, is_asked, credit in shape
    )


def score(m: Marked) -> sp.Rational:
    """The weight earned over the total (0 when nothing weighs), as :func:`finish` found it."""
    return m.score
