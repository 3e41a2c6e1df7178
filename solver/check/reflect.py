"""Marking reflection answers (§1.4): R off a mirror; off any shape (a sphere, a plane, a box, a
cylinder, a triangle), R after the hit point; and the normal to a sphere at a point (P − C,
then the unit normal). Where the ray meets the shape, and so the hit, is read from the shape's
crossings (the sphere's with its own sentences and on-the-sphere test, any other shape's as
:mod:`solver.check.anyshape` reads them)."""

from __future__ import annotations

from functools import lru_cache

from ..core.reflect import reflection
from ..core.shapes import Sphere
from ..core.vector import Vec3
from ..parse.answer.pieces import Answer, Piece
from ..words import noun
from . import anyshape
from .diagnose import (
    IMPRECISE,
    _surely_not,
    coordinate,
    early_rules,
    named,
    near_whys,
    nearly,
    nearly_right,
    normal_at,
    reflected_from,
    rounded,
    short_vectors,
    unit_from,
    wrong_t,
)
from .marks import (
    T_LABELS,
    Context,
    Item,
    Marked,
    claim,
    number_how,
    parallel,
    pieces_for,
    point_how,
    unit_length,
)
from .mistakes import known_of
from .numbers import approx
from .points import claim_wrong, diagnose_first, met_at, t_values
from .verdict import Remark


def _split(answer: Answer, with_hit: bool) -> tuple[Piece | None, Piece | None, dict]:
    """(hit point, R, {label: piece}) from the answer's vectors: labels first, then order."""
    points = [p for p in answer.pieces if p.kind == "point"]
    labelled = {p.label: p for p in reversed(points) if p.label not in (None, "point")}
    free = [p for p in points if p.label in (None, "point")]
    reflected = labelled.get("reflected")
    hit = (labelled.get("first") or labelled.get("entry")) if with_hit else None
    if reflected is None and free:
        reflected = free.pop()
    if with_hit and hit is None and free:
        hit = free.pop(0)
    return hit, reflected, labelled


def _shape(ctx: Context):
    """The mirror shape the ray reflects off (None for light along a direction)."""
    return ctx.shape if ctx.graph.ray is not None else None


def _sphere(ctx: Context) -> bool:
    """Whether the mirror is a sphere (its own sentences, P − C and its follow-through)."""
    return isinstance(_shape(ctx), Sphere)


class _Claims:
    """What a reflection answer's claims are marked against, read from the solution graph:
    ``reflected`` (R), ``light`` (L), ``normal`` (n) and, off a shape, the ``point`` the ray
    first meets it at (P) and its ``t``."""

    def __init__(self, ctx: Context) -> None:
        g = ctx.graph
        self.reflected, self.light, self.normal = g.get("R"), g.get("L"), g.get("n")
        self.point = g.get("P")
        first = g.crossings.first_hit if g.crossings is not None else None
        self.t = first.t if first is not None else None


def mark_reflect(answer: Answer, ctx: Context) -> list[Marked]:
    r = _Claims(ctx)
    shape = _shape(ctx)
    if r.reflected is None:  # the ray never reaches the mirror
        return [_miss(answer, ctx)]
    off = shape is not None  # off a shape: the hit point, then R
    hit_piece, piece, labelled = _split(answer, off)
    if off and hit_piece is None and piece is not None and _is_hit(piece, labelled, ctx):
        hit_piece, piece = piece, None  # only the hit point is given: R is missing
    expected = ([("hit", r.point)] if off else []) + [("reflected", r.reflected)]
    m = Marked(None, expected)
    hit_right = True
    ts = pieces_for(answer, "number", T_LABELS)
    if off and hit_piece is not None:
        tg = anyshape.target(ctx)
        hit_right = claim(m, ctx, "P", hit_piece, "hit", asked=True)
        if not hit_right:
            first = next((h for h in tg.roots if h.ahead), None)
            diagnose_first(m, hit_piece, first, tg, "hit", ctx)
        if ts:  # a t beside the hit point, or given with it: its claim marked, as for any kind
            hit = next(h for h in tg.roots if h.ahead)
            with_it = {hit_piece.at.column: (hit, hit_right)} if hit_piece.at is not None else {}
            t_values(m, ts, [hit], ctx, tg, [Item(hit_piece)], with_it)
    elif off and ts:  # t alone is read as the hit point P(t), as for every kind
        _hit_by_t(m, ts, r, ctx)
    elif off and not claim(m, ctx, "P", None, "hit", asked=True):  # the question asks it
        m.add("missing-part", "hit", "hit", expected=r.point)
    if not claim(m, ctx, "R", piece, "reflected", asked=True):
        if piece is None:
            m.add("missing-part", "reflected", "reflected", expected=r.reflected)
        elif not _follows(m, piece, hit_piece if not hit_right else None, labelled, ctx):
            _wrong_direction(m, piece, ctx)
    if off and "miss" in answer.words():  # 'no intersection' beside the hit: it does meet it
        tg = anyshape.target(ctx)
        ahead = tuple(h for h in tg.roots if h.ahead)
        claim_wrong(m, answer, tg, "miss-claimed", **met_at(tg, ahead))
    if "normal" in labelled:
        _normal_part(m, labelled["normal"], r.normal, ctx, outward_only=off and shape.solid)
    if "light" in labelled:
        _light_part(m, labelled["light"], ctx)
    kept = (labelled.get("normal"), labelled.get("light"))  # a 'first' point: the hit, or extra
    used = {id(p) for p in (hit_piece, piece, *(kept if not off else labelled.values()))}
    for extra in (p for p in answer.pieces if p.kind == "point" and id(p) not in used):
        m.extra(extra)  # a vector too many: the middle one of three, say
        where = dict(point=r.point, shape=noun(shape.kind)) if off else {}
        m.add("extra-root", "extra", "hit" if off else "reflected", given=extra.text, **where)
    if not off:
        no_ray(m, answer, ctx)
    return [m]


def no_ray(m: Marked, answer: Answer, ctx: Context) -> None:
    """A t given where the question has no ray (light along a direction, the normal at a point):
    one value too many, said so (it was dropped)."""
    if ctx.graph.ray is not None:
        return
    for piece in pieces_for(answer, "number", T_LABELS):
        m.extra(piece)
        m.add("extra-root", "extra", "no-ray", given=piece.text)


def _hit_by_t(m: Marked, ts: list[Piece], r: _Claims, ctx: Context) -> None:
    """The hit point given as its t (``t = 1, R = …``): read as P(t); a second t is one too many."""
    first, *more = ts
    how = number_how(first, r.t, ctx.rules)
    if not m.part("hit", r.point, first, how) and not rounded(m, first, r.t, "hit", ctx.rules):
        wrong_t(m, "hit", first, r.t, ctx.rules)
    m.remarks.append(Remark("t-as-points"))
    for extra in more:
        m.extra(extra)
        m.add("extra-root", "extra", "hit-t", given=extra.text, t=r.t)


def _follows(m: Marked, piece: Piece, wrong_hit: Piece | None, labelled: dict, ctx: Context):
    """Follow-through: R right for the answer's own hit point, own n, or own L."""
    r = _Claims(ctx)
    if wrong_hit is not None and _sphere(ctx):
        normal = normal_at(wrong_hit.value, _shape(ctx).centre)  # type: ignore[arg-type]
        if normal is not None and reflected_from(
            m, ctx, piece, (normal, r.light), "reflected-hit", hit_given=wrong_hit.text
        ):
            return True
    for name, true in (("normal", r.normal), ("light", r.light)):
        own = labelled.get(name)
        if own is None or point_how(own, true, ctx.rules) is not None:
            continue
        pair = (own.value, r.light) if name == "normal" else (r.normal, own.value)
        values = {f"{name}_given": own.text, name: true}
        if reflected_from(m, ctx, piece, pair, f"reflected-{name}", **values):
            return True
    return False


def _is_hit(piece: Piece, labelled: dict, ctx: Context) -> bool:
    """Whether a lone vector is a point (labelled P, or where the line meets the sphere)."""
    if "reflected" in labelled or piece.label not in (None, "point"):
        return False
    if piece.label == "point":
        return True
    return any(point_how(piece, h.point, ctx.rules) for h in anyshape.target(ctx).roots)


def zero(m: Marked, piece: Piece, part: str) -> bool:
    """The zero vector given for a direction (R, n, L): it has no direction to be right or wrong
    (not 'into the sphere', nor 'the wrong way'): said so."""
    if piece.kind != "point" or not piece.value.is_zero():  # type: ignore[union-attr]
        return False
    m.add("coordinate", part, "zero", given=piece.text)
    return True


def _wrong_direction(m: Marked, piece: Piece, ctx: Context) -> None:
    """Why a reflected direction is wrong: the catalogue's mistakes with R, in its order; then
    the wrong way and not a unit vector, too few digits or rounded too early, the coordinates."""
    if zero(m, piece, "reflected") or named(m, piece, "R", "reflected", ctx):
        return
    big_r, rules = _Claims(ctx).reflected, ctx.rules
    if parallel(piece, big_r, rules) < 0 and not unit_length(piece, rules):
        values = ctx.kept("known", lambda: known_of(ctx.graph).values())
        m.add("not-unit", "reflected", "opposite", given=piece.text, **values)
        m.add("reflected-sign", "reflected", given=piece.text, **values)
        return
    if near_vector(m, piece, big_r, "reflected", ctx):
        return
    coordinate(m, piece, big_r, "reflected", rules)


def near_vector(m: Marked, piece: Piece, target: Vec3, part: str, ctx: Context) -> bool:
    """Too few figures or cut short; else rounded too early (reproduced); else one digit out."""
    whys = near_whys(piece, target, ctx.rules)
    if whys is not None and whys <= IMPRECISE:
        return nearly(m, piece, target, part, ctx.rules)
    if part == "reflected" and _early(m, piece, ctx, part):
        return True
    return nearly(m, piece, target, part, ctx.rules)


def _early(m: Marked, piece: Piece, ctx: Context, part: str) -> bool:
    """R worked out from n or L rounded too early (the answer is reproduced from it)."""
    r = _Claims(ctx)
    rules = early_rules(ctx.rules, piece, r.reflected)
    if rules is None:
        return False
    # the candidates and their decimals are the exercise's: kept with its graph
    found = ctx.kept("early", lambda: _with_decimals(_early_candidates(r.normal, r.light)))
    for (what, shown, exact, early_r), decimals in found:
        if not _surely_not(piece, decimals, rules) and point_how(piece, early_r, rules) is not None:
            m.add(
                "rounding",
                part,
                f"early-{what}",
                given=piece.text,
                short=shown,
                exact=exact,
                reflected=r.reflected,
            )
            return True
    return False


def _with_decimals(candidates: tuple) -> tuple:
    """Each candidate with its R's decimals (:func:`~solver.check.numbers.approx`), for the
    "surely not" test before the exact comparison."""
    return tuple((c, tuple(approx(x) for x in c[3])) for c in candidates)


@lru_cache(maxsize=1024)
def _early_candidates(normal: Vec3, light: Vec3) -> tuple[tuple[str, str, Vec3, Vec3], ...]:
    """R from n, or from L, rounded (or cut short) to 1–4 places: (which, n or L as rounded,
    its exact value, the R it gives), once per problem."""
    out = []
    for what, vector in (("n", normal), ("l", light)):
        for shown, short in short_vectors(vector):
            n, l_ = (short, light) if what == "n" else (normal, short)
            out.append((what, shown, vector, reflection(n, l_)))
    return tuple(out)


def _normal_part(m: Marked, piece: Piece, unit: Vec3, ctx: Context, outward_only: bool) -> None:
    rules = ctx.rules
    how = point_how(piece, unit, rules) or (
        None if outward_only else point_how(piece, -unit, rules)
    )
    m.expected.append(("normal", unit))
    if m.part("normal", unit, piece, how, asked=ctx.asks("normal")):
        return
    if not named(m, piece, "n", "normal", ctx, outward_only) and not near_vector(
        m, piece, unit, "normal", ctx
    ):
        coordinate(m, piece, unit, "normal", rules)


def _light_part(m: Marked, piece: Piece, ctx: Context) -> None:
    r, rules = _Claims(ctx), ctx.rules
    m.expected.append(("light", r.light))
    if claim(m, ctx, "L", piece, "light"):
        return
    if not named(m, piece, "L", "light", ctx) and not near_vector(m, piece, r.light, "light", ctx):
        coordinate(m, piece, r.light, "light", rules)


def _miss(answer: Answer, ctx: Context) -> Marked:
    m = Marked(None, [("status", "miss")])
    points = [p for p in answer.pieces if p.kind == "point"]
    said = "miss" in answer.words() and not points
    given = next((p for p in answer.pieces if p.kind == "word"), points[0] if points else None)
    m.part("status", "miss", given, "exact" if said else None)
    if not said:
        if points:
            anyshape.target(ctx).add(m, "hit-claimed", "status", given=points[0].text)
        else:
            m.add("missing-part", "status", "miss")
    return m


# ----- the normal to a sphere at a point (§1.4, the remark) -----------------------------------
# n = P − C (any positive multiple is a normal) and, if given after it, the unit normal.


def mark_normal(answer: Answer, ctx: Context) -> list[Marked]:
    """The normal P − C (any positive multiple is a normal) and, if given, the unit normal n,
    against the solution graph's; a t given is one value too many (there is no ray)."""
    marked = _mark_normal(answer, ctx)
    no_ray(marked[0], answer, ctx)
    return marked


def _mark_normal(answer: Answer, ctx: Context) -> list[Marked]:
    normal, unit, rules = ctx.graph.get("P − C"), ctx.graph.get("n"), ctx.rules
    points = _normal_first([p for p in answer.pieces if p.kind == "point"])
    m = Marked(None, [("normal", normal), ("unit_normal", unit)])
    if not points:
        m.part("normal", normal, None, None)
        m.add("missing-part", "normal", "normal", expected=normal)
        return [m]
    first = points[0]
    how = point_how(first, normal, rules) or point_how(first, unit, rules)
    if how is None and parallel(first, normal, rules) == 1:
        how = "exact"
        m.remarks.append(Remark("accepted-multiple", {"given": first.text, "normal": normal}))
    if not m.part("normal", normal, first, how):
        if zero(m, first, "normal"):
            pass
        elif parallel(first, normal, rules) == -1:
            m.add("inward-normal", "normal", given=first.text, unit=normal)
        elif nearly_right(first, unit, rules):  # a rounded unit normal: judged by its digits
            rounded(m, first, unit, "normal", rules)
        else:
            coordinate(m, first, normal, "normal", rules)
    for extra in points[2:]:  # the normal and the unit normal are two vectors: one too many
        m.extra(extra)
        m.add("extra-root", "extra", "normal", given=extra.text, normal=normal, unit=unit)
    second = points[1] if len(points) > 1 else None
    if second is None or claim(m, ctx, "n", second, "unit_normal"):
        return [m]
    if zero(m, second, "unit_normal"):
        return [m]
    given = m.get("normal")
    if second is first and given is not None and not given.correct:  # one vector, said once
        return [m]
    if given is not None and not given.correct and unit_from(m, ctx, second, first):
        return [m]
    if not named(m, second, "n", "unit_normal", ctx) and not near_vector(
        m, second, unit, "unit_normal", ctx
    ):
        coordinate(m, second, unit, "unit_normal", rules)
    return [m]


def _normal_first(points: list[Piece]) -> list[Piece]:
    """The normal, then the unit normal: a vector the answer calls a unit normal is marked as
    the unit normal wherever it stands, and given alone it is the normal too (its length is
    still judged: ``unit normal (0, 3, 4)`` points the right way but is not of length 1)."""
    unit = next((p for p in points if p.unit), None)
    if unit is None:
        return points
    rest = [p for p in points if p is not unit]
    return [rest[0] if rest else unit, unit, *rest[1:]]
