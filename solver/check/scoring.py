"""The one scoring rule, the same for every kind of question.

1. Each part the question asks for has a weight: 1 each unless the exercise sets them
   (``[check.weights]``; a set of points shares its weight equally, and a weight of 0 leaves a
   part out). The weights are scaled to add up to 1.
2. A part earns its weight when it is right, or right from the answer's own earlier wrong value
   (follow-through).
3. Whatever else the answer states is marked too: right, it weighs nothing; wrong (a point too
   many, a wrong t beside the point, "touches" for a ray that crosses), it counts as a wrong part
   weighing as much as an asked part on average (1 / the number of asked parts).
4. The score is the weight earned over the total weight; the answer is right when every part is.

So ``(5/3, 0, -4/3)`` and ``t = 2/3, behind`` both score 1/2 on plane-example (point ½ and
side ½: t is not asked), and a wrong t beside the right point and side gives 2/3.
"""

from __future__ import annotations

from dataclasses import replace

import sympy as sp

from .marks import Context, Marked

ZERO = sp.Integer(0)


def key(name: str, kind: str) -> str:
    """The weight a part takes: 'points' for each point of a sphere, else its own name."""
    if kind == "sphere" and (name == "point" or name.startswith("point ")):
        return "points"
    return name


def finish(m: Marked, ctx: Context) -> None:
    """Give every part of ``m`` its weight by the rule above."""
    kind = ctx.solution.kind
    asked = [p for p in m.parts if p.asked]
    if not asked:
        m.parts = [replace(p, weight=sp.Integer(1)) for p in m.parts]
        return
    shares: dict[str, int] = {}
    for p in asked:
        shares[key(p.name, kind)] = shares.get(key(p.name, kind), 0) + 1
    raw = {
        p.name: sp.Rational(ctx.weights.get(key(p.name, kind), 1)) / shares[key(p.name, kind)]
        for p in asked
    }
    total = sum(raw.values(), ZERO)
    if total == 0:
        raw = {name: sp.Integer(1) for name in raw}
        total = sp.Integer(len(raw))
    average = sp.Integer(1) / len(asked)
    out = []
    for p in m.parts:
        weight = raw[p.name] / total if p.asked else (ZERO if p.credit else average)
        out.append(replace(p, weight=weight))
    m.parts = out


def score(m: Marked) -> sp.Rational:
    """The weight earned over the total (0 when nothing weighs)."""
    total = sum((p.weight for p in m.parts), ZERO)
    earned = sum((p.weight for p in m.parts if p.credit), ZERO)
    return earned / total if total else ZERO
