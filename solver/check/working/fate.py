"""What the ray does, claimed in words: it misses (``no intersection``), the whole line lies in
the plane, it crosses or just touches the shape, its points are behind its start. Each is judged
against the problem's crossings (``Crossings.fate()``) and, with follow-through, against the
student's own values (a miss from their equation with no real root, or their own b² − 4ac)."""

from __future__ import annotations

from ...core.crossings import Line as Meets
from ...core.exact import T, order_key, real_roots, sign, simplest
from ...core.vector import Vec3
from ...parse.answer import vocabulary as V
from ...parse.working import T_ENTRY, T_EXIT, Line
from ..points import touches
from . import subjects as S
from .findings import Finding, right, wrong
from .state import DISCRIMINANT, PRODUCTS, State, Stated

BEHIND = V.MEANINGS["behind"]


def miss(number: int, state: State, roots: bool = False) -> Finding:
    """ "No intersection", or (``roots``) "no real roots", "the square root of a negative": a
    miss claimed, judged by what the problem's crossings say (``Crossings.fate()``): the ray
    misses (its line meets it nowhere, or only behind the start), or, for ``roots``, the line
    itself meets it nowhere. Else right from the student's own values (their t all behind the
    start, their equation with no real root (ahead), their own b² − 4ac < 0); else wrong, as
    the answer checker's ``miss-claimed``: where the ray meets it, or that the roots are real
    though only behind the start."""
    facts = state.facts
    state.claims.append(("miss", Stated(None, number, "no intersection")))
    fate = facts.fate()
    if roots and facts.equation is None and "equation" not in facts and not facts.get("points"):
        return right("note", "status")  # a problem with no equation in t (a mirror's)
    if fate in (NOWHERE if roots else (*NOWHERE, "behind")):
        return right("follows-true", "status")
    if not roots and state.off_shape is not None:  # "(1, 4, 1) is outside it": their own slip
        return right("follows-own", "status", line=state.off_shape.line)
    if not roots and state.tvals is not None and not any(sign(t) >= 0 for t in state.t_values()):
        return right("follows-own", "status", line=state.tvals.line)
    eq = state.equation
    if eq is not None and not _roots(eq.value.expr, ahead=not roots):
        return right("follows-own", "status", line=eq.line)
    disc = _negative_discriminant(state)
    if disc is not None:
        return right("follows-own", "status", line=disc)
    if roots and fate == "behind":  # the line's points, all behind the start
        points = tuple(c.point for c in facts.crossing_items)
        return wrong(
            "no-root-behind", "status", code="miss-claimed", points=points, shape=facts.noun
        )
    return _meets(facts)


def parallel(number: int, state: State) -> Finding:
    """ "Parallel": the ray runs parallel to the object, as the problem's crossings and steps
    say: a plane's or a triangle's (its line misses the plane, or lies in it: n·v = 0), a
    cylinder's axis (v⊥ = 0), a box's faces (a component of v is 0). Else right from the
    student's own n·v = 0; else wrong, with the value that says it is not. As an answer,
    "parallel" is a miss (the answer reader's reading of it), so the working's answer is too."""
    facts = state.facts
    state.claims.append(("miss", Stated(None, number, "parallel")))  # as the answer reads it
    v, v_perp, crossings = facts.get("v"), facts.get("v_perp"), facts.crossings
    if isinstance(v_perp, Vec3):
        true, why = v_perp.is_zero(), ("parallel-wrong-axis", {"v_perp": v_perp})
    elif facts.box is not None:
        true = isinstance(v, Vec3) and any(sign(c) == 0 for c in v)
        why = ("parallel-wrong-faces", {"v": v})
    else:
        true = crossings is not None and crossings.line in (Meets.PARALLEL, Meets.LIES_IN)
        n_dot_v = facts.get("n·v")
        why = ("parallel-wrong", {"n_dot_v": n_dot_v}) if n_dot_v is not None else ("", {})
    if true:
        return right("follows-true", "status")
    own = state.quantities.get(PRODUCTS["n·v"])
    if own is not None and not isinstance(own.value, Vec3) and sign(simplest(own.value)) == 0:
        return right("follows-own", "status", line=own.line)
    key, values = why
    return wrong(key or "parallel-meets", "status", shape=facts.noun, **values)


#: what the ray does (``Crossings.fate()``) where its line meets the shape nowhere
NOWHERE = ("misses", "parallel")


def _negative_discriminant(state: State) -> int | None:
    """The line of the student's own b² − 4ac, when it is negative and after their latest
    equation (once they have worked it out, it decides)."""
    disc = state.quantities.get(DISCRIMINANT)
    latest = state.equation.line if state.equation is not None else 0
    if disc is not None and disc.line >= latest and sign(simplest(disc.value)) < 0:
        return disc.line
    return None


def _roots(e, ahead: bool = False) -> bool:
    """Whether an equation in t (left minus right) has a real root (``ahead``: one ≥ 0): 0 = −5,
    a parallel ray's, has none, and 0 = 0 has every t."""
    if T not in e.free_symbols:
        return sign(simplest(e)) == 0
    found = real_roots(e)
    return any(sign(r) >= 0 for r in found) if ahead else bool(found)


def _meets(facts) -> Finding:
    """A miss claimed where the ray meets the shape: where it does."""
    met = facts.get("points", ())  # where the line meets it, not the planes it tries
    where = facts.first or (met[0] if met else None)
    if where is None:
        return right("note", "status")  # a mirror problem has nothing to miss
    return wrong("miss-wrong", "status", point=where, shape=facts.noun)


def hit(number: int, state: State) -> Finding:
    """ "The ray hits the box", "so it enters the box", said with no point: right where the ray
    meets the shape; on a miss wrong, as the answer checker marks the word 'hits' there
    (``missing-part``: the answer is no intersection), unless the student's own values say it
    hits (their t_in ≤ t_out, or a root of theirs ahead, after a slip)."""
    facts = state.facts
    if facts.ray is None:
        return right("note", "status")  # a normal at a given point: no ray to meet anything
    if not facts.missed:
        return right("follows-true", "status")
    own = _own_hit(state)
    if own is not None:
        return right("follows-own", "status", line=own)
    items = facts.crossing_items
    if items:  # the line meets it, but only behind the ray's start
        points = tuple(c.point for c in items)
        return wrong(
            "hit-wrong-behind", "status", code="missing-part", points=points, shape=facts.noun
        )
    return wrong("hit-wrong", "status", code="missing-part", shape=facts.noun)


def _own_hit(state: State) -> int | None:
    """The line of the slip after which the student's own values say the ray meets the shape:
    their t_in ≤ t_out with t_out ≥ 0, or a t of theirs ≥ 0; None when none says so."""
    names = state.names
    ins = [names[n] for n in sorted(T_ENTRY) if n in names]
    outs = [names[n] for n in sorted(T_EXIT) if n in names]
    if ins and outs:
        t_in, t_out = ins[-1], outs[-1]
        hits = sign(simplest(t_out.value - t_in.value)) >= 0 <= sign(simplest(t_out.value))
        line = max(t_in.line, t_out.line)
    else:
        ts = state.own_ts()
        if ts is None:
            return None
        hits, line = any(sign(simplest(t)) >= 0 for t in ts[0]), ts[1]
    slips = [n for n in state.wrong_lines if n <= line]
    return max(slips) if hits and slips else None


def contained(number: int, state: State) -> Finding:
    """ "The whole line lies in the plane": what the ray does (``Crossings.fate()``), or an
    equation of theirs true for every t (0 = 0)."""
    state.claims.append(("contained", Stated(None, number, "the line lies in the plane")))
    if state.facts.fate() == "lies-in":
        return right("follows-true", "status")
    eq = state.equation
    if eq is not None and sign(simplest(eq.value.expr)) == 0:
        return right("follows-own", "status", line=eq.line)
    return wrong("contained-wrong", "status")


def cross(number: int, state: State, alone: bool = False) -> list[Finding]:
    """ "The ray crosses (passes through) the sphere": wrong where it only touches it, as the
    answer checker marks it (``cross-claimed``); right from the student's own two roots. On a
    miss, with no point beside it (``alone``), a hit claimed (:func:`hit`)."""
    state.claims.append(("cross", Stated(None, number, "crosses")))
    if state.facts.missed:
        return [hit(number, state)] if alone else []
    items = state.facts.crossing_items
    if not touches(items):
        return []  # the points it gives are judged as points
    if state.tvals is not None and len(state.t_values()) > 1:
        return [right("follows-own", "status", line=state.tvals.line)]
    at = items[0]
    return [wrong("cross-claimed", "status", point=at.point, t=at.t, shape=state.facts.noun)]


def touch(number: int, state: State) -> Finding:
    facts = state.facts
    state.claims.append(("touch", S.said_point(number, state)))
    items = facts.crossing_items  # not the face planes a box tries
    if touches(items):
        return right("follows-true", "status")
    if state.tvals is not None and len(state.t_values()) == 1 and not facts.sided:
        return right("follows-own", "status", line=state.tvals.line)
    ahead = tuple(c.point for c in items if c.ahead)
    if ahead or not items:  # what the ray itself meets; or, a mirror's, the graph's points
        met = ahead or tuple(facts.get("points", ()))
        if met:
            return wrong("touch-wrong", "status", points=met, shape=facts.noun)
        return wrong("touch-wrong-none", "status", shape=facts.noun)
    points = tuple(c.point for c in items)  # the line's, all behind the ray's start
    return wrong("touch-wrong-behind", "status", points=points, shape=facts.noun)


def behind_start(line: Line, state: State) -> Finding:
    said = next((w for w in line.words if w in BEHIND), "")
    ts = S.subject_ts(line, state, said)
    if ts and all(sign(t) < 0 for t in ts):
        return right("follows-true", "status")
    t = max(ts, key=order_key) if ts else None
    if S.named_ts_of(line, state, said):  # "t = 2.5 is behind the start": that t
        return wrong("not-behind-one", "status", code="not-behind", t=t)
    return wrong("not-behind", "status", t=t)
