"""The diagnoses of a wrong point or direction that every kind shares: which coordinates are
wrong (and whether only their sign is), whether it is on the object, on the ray, or nearly right."""

from __future__ import annotations

from collections.abc import Callable

from ..core.vector import AXES, Vec3
from .marks import Context, Marked, on_ray
from .nearly import rounded, sign_slip
from .numbers import agree, near_miss
from .pieces import Piece
from .rules import Rules


def coordinate(m: Marked, piece: Piece, target: Vec3, part: str, rules: Rules) -> None:
    """Name the coordinates of a point (or components of a direction) that are wrong."""
    wrong = [
        a for a, w, e in zip(AXES, piece.comps, target, strict=True) if agree(w, e, rules) is None
    ]
    if not wrong:
        return
    signs = sign_slip(piece, target, rules)
    if signs and len(signs) < 3:
        variant = "sign-two" if len(signs) == 2 else "sign"
        m.add("coordinate", part, variant, names=_names(signs), given=piece.text, expected=target)
    elif wrong and len(wrong) < 3:
        variant = "two" if len(wrong) == 2 else ""
        m.add("coordinate", part, variant, names=_names(wrong), given=piece.text, expected=target)
    else:
        m.add("coordinate", part, "all", given=piece.text, expected=target)


def _names(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


#: near misses in which no number is wrong, only written to too few digits (or cut short)
IMPRECISE = frozenset({"few", "few-places", "truncated"})


def near_whys(piece: Piece, target, rules: Rules) -> set[str] | None:
    """The kinds of near miss among the piece's wrong numbers; None when one is simply wrong."""
    targets = list(target) if isinstance(target, Vec3) else [target]
    whys: set[str] = set()
    for w, e in zip(piece.comps, targets, strict=True):
        if agree(w, e, rules) is not None:
            continue
        reason = near_miss(w, e, rules)
        if reason is None:
            return None
        whys.add(reason["why"])
    return whys or None


def nearly_right(piece: Piece, target, rules: Rules) -> bool:
    """Whether every wrong number of the piece is a near miss (too few figures, last digit …)."""
    return near_whys(piece, target, rules) is not None


def nearly(m: Marked, piece: Piece, target, part: str, rules: Rules) -> bool:
    """The near-miss diagnoses of a piece whose every wrong number is nearly right: the wrong
    coordinates (unless none is wrong, only too short), then what is near about them."""
    whys = near_whys(piece, target, rules)
    if whys is None:
        return False
    if not whys <= IMPRECISE and isinstance(target, Vec3):
        coordinate(m, piece, target, part, rules)
    rounded(m, piece, target, part, rules)
    return True


def wrong_point(
    m: Marked,
    piece: Piece,
    target: Vec3,
    part: str,
    ctx: Context,
    on_object: Callable[..., bool],
    variant: str,
    **values,
) -> None:
    """Off the object, or on it but off the ray; then the wrong coordinates, then rounding.

    A point that is nearly right is not said to be off the object: its digits are the trouble.
    ``on_object(piece, tight)`` allows each decimal a unit in its last place (half a unit when
    ``tight``): the point is said to be off the object only when it is off by more than its
    digits allow, and off the ray only when it is on the object even to half a unit.
    """
    if nearly(m, piece, target, part, ctx.rules):
        return
    if not on_object(piece):
        m.add("not-on-object", part, variant, given=piece.text, **values)
    elif on_object(piece, True) and not on_ray(piece, ctx):
        m.add("not-on-ray", part, variant, given=piece.text, start=ctx.ray.origin)
    coordinate(m, piece, target, part, ctx.rules)
