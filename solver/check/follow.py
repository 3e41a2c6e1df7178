"""Follow-through credit (error carried forward): a later part that is wrong, but right from the
student's own earlier wrong value, earns its marks and says so (code ``follow-through``).

Each two-part answer has its pair: a point and the t it is P(t) of (plane, box, sphere, the hit
of a mirror sphere); R and the hit point it reflects at; R and the answer's own n or L; a unit
normal and the normal it is the unit vector of. The earlier value is always the student's own;
the later one is worked out again from it by the problem's solution graph
(:meth:`solver.check.graph.Graph.value`, the recompute the working checker follows through
with: the points from the student's t, R from their n or L), and compared under the number rule.
"""

from __future__ import annotations

import sympy as sp

from ..core.exact import unit_vec
from ..core.vector import Vec3
from ..parse.answer.pieces import Piece
from .marks import Context, Marked, point_how


def credit(m: Marked, part: str, variant: str, **values) -> None:
    """Turn part ``part`` (wrong) into follow-through: it earns its marks, with its sentence."""
    m.replace_part(part, how="follow-through")
    m.add("follow-through", part, variant, **values)


def point_from_t(m: Marked, ctx: Context, part: str, piece: Piece, t_piece: Piece | None, t):
    """The point is P(t') for the answer's own t' (which is not the root ``t``)."""
    if t_piece is None or t_piece.kind != "number" or not _is_wrong(m, part):
        return False
    t_given: sp.Expr = t_piece.value  # type: ignore[assignment]
    if point_how(piece, _own(ctx, "points", t=(t_given,))[0], ctx.rules) is None:
        return False
    credit(m, part, "point-t", given=piece.text, t_given=t_piece.text, t=t)
    return True


def reflected_from(
    m: Marked, ctx: Context, piece: Piece, own: tuple[Vec3, Vec3], variant: str, **values
) -> bool:
    """R is 2(n'·L')n' − L' for ``own`` = (n', L'): the answer's own n or L (or the normal at
    its own hit point), the other the engine's."""
    n_own, l_own = own
    if not _is_wrong(m, "reflected") or n_own.is_zero():
        return False
    follow = _own(ctx, "R", n=n_own, L=l_own)
    if point_how(piece, follow, ctx.rules) is None:
        return False
    credit(m, "reflected", variant, given=piece.text, follow=follow, **values)
    return True


def _own(ctx: Context, name: str, **own):
    """Quantity ``name`` of the solution graph worked out again from the student's own values."""
    return ctx.graph.value(name, own)


def normal_at(point: Vec3, centre: Vec3) -> Vec3 | None:
    """The unit normal a student's own hit point gives: (P' − C)/‖P' − C‖."""
    raw = point - centre
    return None if raw.is_zero() else unit_vec(raw)


def unit_from(m: Marked, ctx: Context, piece: Piece, normal_piece: Piece) -> bool:
    """The unit normal is the answer's own (wrong) normal over its length."""
    raw: Vec3 = normal_piece.value  # type: ignore[assignment]
    if not _is_wrong(m, "unit_normal") or raw.is_zero():
        return False
    if point_how(piece, unit_vec(raw), ctx.rules) is None:
        return False
    credit(m, "unit_normal", "unit-normal", given=piece.text, normal_given=normal_piece.text)
    return True


def _is_wrong(m: Marked, part: str) -> bool:
    found = m.get(part)
    return found is not None and found.how == "wrong"
