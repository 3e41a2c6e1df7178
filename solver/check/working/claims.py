"""Conclusions in words: ``behind``, ``hits the front``, ``no intersection``, ``enters (5, 4, 3),
leaves (2, 1, 0)``, ``which is outside the box``, ``this is positive``. Each is judged against
the facts and, with follow-through, against the student's own values (the side from their n·v,
a miss from their equation with no real root)."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.entities import Ray
from ...core.exact import order_key, real_roots, sign, simplest
from ...core.vector import AXES, Vec3
from ...core.working import Listing, Sym, eq
from ...parse.answer import vocabulary as V
from ...parse.working import Chain, Line, Words
from ..points import touches
from . import expect as E
from . import subjects as S
from .chains import check_member, evaluate, symbols
from .facts import DISCRIMINANT, PRODUCTS, State, Stated
from .findings import Finding, right, wrong
from .numbers import holds
from .subjects import ROLES

CONNECTORS = {"and", "or", "then", "at", "the", "point", "points", "also", "again"}
NEGATIVE, CONTAINED = V.NEGATIVE, V.MEANINGS["contained"]  # the answer reader's words
FRONT, BEHIND = V.MEANINGS["front"], V.MEANINGS["behind"]
MISS = {"miss", "misses", "missed", "missing"}
LATER = {"anymore", "any", "more", "further", "again", "after", "longer"}
LOCATION = {"outside": "outside", "inside": "inside", "edge": "edge", "corner": "corner"}
SIGNS = {"positive": 1, "negative": -1}
#: a part of the shape: a claim about it ("never crosses the caps") is not about the object
PARTS = {"cap", "caps", "face", "faces"}


def role_of(words: tuple[str, ...]) -> str:
    """The role a run of words gives the point next to it: its last role word's (the ray
    "starts inside the sphere and meets it at" a point it meets)."""
    found = set(words)
    if "just" in found and found & (ROLES["hit"] | ROLES["touch"] | {"one"}):
        return "touch"  # "which just hits the edge of the box"
    if found & ROLES["facing"]:
        return "facing"  # "it could hit the box at x = 5 or y = 4"
    found_roles = []
    for k, word in enumerate(words):
        role = next((r for r, vocabulary in ROLES.items() if word in vocabulary), "")
        if role == "start" and found & BEHIND and (k != len(words) - 1 or BEHIND & {*words[:k]}):
            role = ""  # "it is behind the start": not the start itself
        if role:
            found_roles.append(role)
    if not found_roles:
        return ""
    if found_roles[-1] == "hit":  # "the first intersection": first says which hit
        specific = [r for r in found_roles if r not in ("hit", "start")]
        return specific[-1] if specific else "hit"
    return found_roles[-1]


def _is_face(part: Chain) -> bool:
    return part.label is not None and part.label.name in AXES and part.label.arg is None


def assign_roles(line: Line, carried: str = "") -> dict[int, str]:
    """The role of each chain (by its index in ``line.parts``) that words give one, within its
    clause; ``carried``: the role the line before ended with ("… enters the box at"), given to
    the first point of this one. A face (z = 0) is not a point: it takes no role."""
    roles: dict[int, str] = {}
    pending, last_chain, clause = carried, None, None
    parts = line.parts
    for i, part in enumerate(parts):
        if clause is not None and part.clause != clause:
            pending, last_chain = "", None
        clause = part.clause
        if isinstance(part, Words):
            role = role_of(part.words)
            later = any(isinstance(p, Chain) and p.clause == clause for p in parts[i + 1 :])
            if role:
                pending = role
                if not later and last_chain is not None and role != "facing":
                    roles[last_chain] = role
            elif not set(part.words) <= CONNECTORS:
                pending = ""
        elif not _is_face(part) or pending == "facing":
            if pending:
                roles[i] = pending
            last_chain = i
    # "just touches at (−2, 1, 0)": the point is where the ray meets the shape; the touch is a
    # claim of the words (:func:`_touch`), so a crossing said to be a touch is that slip
    return {i: "hit" if r == "touch" else r for i, r in roles.items()}


def trailing_role(line: Line) -> str:
    """The role a line's last words give the point on the next line ("and leaves it through
    y = 10 at"), or '' (a line ending in its point, or in words that give no role)."""
    words: list[str] = []
    parts = line.parts
    if not parts:
        return ""
    for part in reversed(parts):
        if part.clause != parts[-1].clause or not (isinstance(part, Words) or _is_face(part)):
            break
        if isinstance(part, Words):
            words[:0] = part.words
    if not isinstance(parts[-1], Words) or parts[-1].words[-1] not in ("at", "through"):
        return ""
    role = role_of(tuple(words))
    return role if role not in ("facing", "hit") else ""


def role_findings(chain: Chain, role: str, line: Line, number: int, state: State) -> list[Finding]:
    """A labelled point with a role (P(3) = (5, 4, 3) is where it enters): the role checked."""
    value = evaluate(line, chain.members[-1], state)[0]
    if not isinstance(value, Vec3) or role in ("facing", "hit"):
        return []
    expect = E.point(state, role)
    found = check_member(expect, line, chain.members[-1], state)
    state.claims.append((role, Stated(value, number, chain.members[-1].text)))
    return found


def word_claims(line: Line, roles: dict[int, str], number: int, state: State) -> list[Finding]:
    """Every claim the words of a line make, clause by clause (each about its own subject)."""
    out: list[Finding] = []
    for clause in sorted({p.clause for p in line.parts}):
        keep = [i for i, p in enumerate(line.parts) if p.clause == clause]
        part = Line(line.text, tuple(line.parts[i] for i in keep), line.parsers)
        own = {k: roles[i] for k, i in enumerate(keep) if i in roles}
        out += _clause_claims(part, line, own, number, state)
    return out


def _clause_claims(
    clause: Line, line: Line, roles: dict[int, str], number: int, state: State
) -> list[Finding]:
    words = set(clause.words)
    said = set(V.claims(list(clause.words)))  # the answer reader's claims, negation read
    out: list[Finding] = []
    facts = state.facts
    out += _facing(clause, roles, state)
    start = words & BEHIND and (words & {"start"} or not facts.sided and words & {"starts"})
    if start:  # "behind the ray's start": about the t values, not the side of a surface
        out.append(_behind_start(line, state))
    elif facts.sided and words & (FRONT | BEHIND):
        out.append(_side("front" if words & FRONT else "behind", number, state))
    if words & PARTS:
        pass  # "the ray is parallel to the caps and never crosses them": about the caps
    elif (words & NEGATIVE and words & (ROLES["hit"] | {"intersection"}) and not words & LATER) or (
        words & MISS
    ):
        out.append(_miss(number, state))
    elif words & CONTAINED and words & {"plane", "mirror"}:
        out.append(_contained(number, state))
    elif "cross" in said and not words & ROLES["facing"]:  # crosses, passes through, twice
        out += _cross(number, state)
    elif (words & ROLES["touch"] or role_of(clause.words) == "touch") and None not in said:
        out.append(_touch(number, state))  # not "it is not tangent": that leaves it open
    for word, sgn in SIGNS.items():
        if word in words:
            out.append(_sign(sgn, line, state))
    for word, where in LOCATION.items():
        if word in words:
            out.append(_location(where, line, clause, state, word))
    if "on" in words and words & {"box", "surface", "sphere"} and not words & set(LOCATION):
        out.append(_location("on", line, clause, state, "on"))
    out += _on_faces(clause, state)
    return out


def t_relation(chain: Chain, line: Line, state: State) -> Finding:
    """``t > 0`` among words: true of the t the line is about (:func:`.subjects.subject_ts`)."""
    op, span = chain.relation  # type: ignore[misc]
    bound = evaluate(line, span, state)[0]
    ts = S.subject_ts(line, state)
    if isinstance(bound, Vec3) or symbols((bound,)) or not ts:
        return right("note", "sign")
    for t in ts:
        if not holds(op, t, bound):
            return wrong("relation-wrong", "sign", value=t, relation=op, bound=bound)
    return right("follows-true", "sign")


def _side(claim: str, number: int, state: State) -> Finding:
    facts = state.facts
    true = facts.graph.get("side")
    stated = state.quantities.get(PRODUCTS["n·v"])  # the side their own n·v gives (the graph's)
    own = state.follow("side", "n·v") if stated is not None else None
    state.side = Stated(claim, number, claim)
    if claim == true:
        return right("follows-true", "side")
    if own == claim:
        return right("follows-own", "side", line=stated.line)  # type: ignore[union-attr]
    n_dot_v = facts.graph.get("n·v")
    return wrong(f"side-{true}" if true else "side-parallel", "side", n_dot_v=n_dot_v)


def _miss(number: int, state: State) -> Finding:
    facts = state.facts
    state.claims.append(("miss", Stated(None, number, "no intersection")))
    if facts.missed:  # what the ray does, from Crossings.fate()
        return right("follows-true", "status")
    if state.tvals is not None and not any(sign(t) >= 0 for t in state.t_values()):
        return right("follows-own", "status", line=state.tvals.line)
    if state.equation is not None and not _real(state):
        return right("follows-own", "status", line=state.equation.line)
    disc = state.quantities.get(DISCRIMINANT)  # their own b² − 4ac, once they have worked it out
    latest = state.equation.line if state.equation is not None else 0
    if disc is not None and disc.line >= latest and sign(simplest(disc.value)) < 0:
        return right("follows-own", "status", line=disc.line)
    met = facts.graph.get("points", ())  # where the line meets it, not the planes it tries
    where = facts.first or (met[0] if met else None)
    if where is None:
        return right("note", "status")  # a mirror problem has nothing to miss
    return wrong("miss-wrong", "status", point=where, shape=facts.noun)


def _contained(number: int, state: State) -> Finding:
    """ "The whole line lies in the plane": what the ray does (``Crossings.fate()``), or an
    equation of theirs true for every t (0 = 0)."""
    state.claims.append(("contained", Stated(None, number, "the line lies in the plane")))
    if state.facts.graph.fate() == "lies-in":
        return right("follows-true", "status")
    eq = state.equation
    if eq is not None and sign(simplest(eq.value.expr)) == 0:
        return right("follows-own", "status", line=eq.line)
    return wrong("contained-wrong", "status")


def _real(state: State) -> bool:
    roots = real_roots(state.equation.value.expr)  # type: ignore[union-attr]
    return bool(roots) and any(sign(r) >= 0 for r in roots)


def _cross(number: int, state: State) -> list[Finding]:
    """ "The ray crosses (passes through) the sphere": wrong where it only touches it, as the
    answer checker marks it (``cross-claimed``); right from the student's own two roots."""
    state.claims.append(("cross", Stated(None, number, "crosses")))
    found = state.facts.graph.crossings
    items = found.items if found is not None else ()
    if not touches(items):
        return []  # the points it gives are judged as points
    if state.tvals is not None and len(state.t_values()) > 1:
        return [right("follows-own", "status", line=state.tvals.line)]
    at = items[0]
    return [wrong("cross-claimed", "status", point=at.point, t=at.t, shape=state.facts.noun)]


def _touch(number: int, state: State) -> Finding:
    facts = state.facts
    state.claims.append(("touch", S.said_point(number, state)))
    found = facts.graph.crossings
    if found is not None and touches(found.items):
        return right("follows-true", "status")
    if state.tvals is not None and len(state.t_values()) == 1 and not facts.sided:
        return right("follows-own", "status", line=state.tvals.line)
    items = found.items if found is not None else ()  # not the face planes a box tries
    ahead = tuple(c.point for c in items if c.ahead)
    if ahead or not items:  # what the ray itself meets; or, a mirror's, the graph's points
        met = ahead or tuple(facts.graph.get("points", ()))
        if met:
            return wrong("touch-wrong", "status", points=met, shape=facts.noun)
        return wrong("touch-wrong-none", "status", shape=facts.noun)
    points = tuple(c.point for c in items)  # the line's, all behind the ray's start
    return wrong("touch-wrong-behind", "status", points=points, shape=facts.noun)


def _behind_start(line: Line, state: State) -> Finding:
    said = next((w for w in line.words if w in BEHIND), "")
    ts = S.subject_ts(line, state, said)
    if ts and all(sign(t) < 0 for t in ts):
        return right("follows-true", "status")
    t = max(ts, key=order_key) if ts else None
    if S.named_ts_of(line, state, said):  # "t = 2.5 is behind the start": that t
        return wrong("not-behind-one", "status", code="not-behind", t=t)
    return wrong("not-behind", "status", t=t)


PLURAL = {"both", "all", "they", "these", "those", "roots", "values", "each", "are"}


def _sign(sgn: int, line: Line, state: State) -> Finding:
    if {"below", "following"} & set(line.words):
        return right("note", "sign")  # "a value below is negative": the next lines say which
    subject = state.last_scalar
    if "discriminant" in line.words and "Δ" in state.coefficients():  # its quadratic's b² − 4ac
        subject = Stated(state.coefficients()["Δ"], state.number)
    tvals = state.tvals
    words = set(line.words)
    one_root = bool(words & S.ROOT_WORDS and words & (S.FIRST_ROOT | S.OTHER_ROOT))
    about_t = one_root or S.face_t(line, state) is not None
    listed = tvals is not None and (
        subject is None or tvals.line > subject.line or bool(words & PLURAL)
    )
    said = "positive" if sgn > 0 else "negative"
    before = set(line.words[: line.words.index(said)])  # "both roots are …": their own roots
    roots = state.own_ts() if tvals is None and before & (S.ROOT_WORDS | PLURAL) else None
    if "discriminant" not in words and (listed or about_t or roots is not None):
        # "both are negative": the t values found, each of them; "the first root": that one;
        # "both roots are negative" before any t line: the roots of their own equation
        ts = roots[0] if roots is not None and not about_t else S.subject_ts(line, state, said)
        wrong_one = next((t for t in ts if sign(simplest(t)) != sgn), None)
        if wrong_one is None:
            return right("follows-true", "sign") if ts else right("note", "sign")
        key = "sign-wrong-positive" if sgn > 0 else "sign-wrong-negative"
        return wrong(key, "sign", value=wrong_one)
    if subject is None:
        return right("note", "sign")
    s = sign(simplest(subject.value))
    if s == sgn:
        return right("follows-true", "sign")
    return wrong(
        "sign-wrong-positive" if sgn > 0 else "sign-wrong-negative", "sign", value=subject.value
    )


def _location(where: str, line: Line, clause: Line, state: State, word: str) -> Finding:
    """Outside, inside, on the box (or the sphere), on an edge or at a corner."""
    point, facts = S.subject_point(line, state, clause, word), state.facts
    if not isinstance(point, Vec3):
        return right("note", "location")
    actual = S.where(point, facts)
    if actual is None:
        return right("note", "location")
    ok = (
        where == actual
        or (where == "on" and actual in ("on", "edge", "corner"))
        or (where == "edge" and actual == "corner")
    )
    if ok:
        return right("follows-true", "location")
    shape = "" if facts.box is not None else "sphere-"  # the words name the object's shape
    return wrong(f"location-{shape}{actual}", "location", point=point)


def _on_faces(line: Line, state: State) -> list[Finding]:
    """P(5) = (3.5, 8, 0) which is the plane z = 0: the point's z is 0."""
    out = []
    point = None
    for part in line.parts:
        if not isinstance(part, Chain):
            continue
        value = evaluate(line, part.members[-1], state)[0]
        if part.label is not None and part.label.name in AXES and point is not None:
            if not isinstance(value, Vec3) and not value.free_symbols:
                i = AXES.index(part.label.name)
                if sign(simplest(point[i] - value)) != 0:
                    out.append(
                        wrong("not-on-face", "location", point=point, face=eq(Sym(AXES[i]), value))
                    )
        elif isinstance(value, Vec3) and not any(c.free_symbols for c in value):
            point = None if state.restates(value) else value  # "along (1, −1, 0) off y = 0"
    return out


def _facing(line: Line, roles: dict[int, str], state: State) -> list[Finding]:
    """'it could hit the box at x = 5 or y = 4 or z = −2': the faces that face the ray."""
    faces = []
    for i, part in enumerate(line.parts):
        if roles.get(i) != "facing" or not isinstance(part, Chain) or part.label is None:
            continue
        value = evaluate(line, part.members[-1], state)[0]
        if part.label.name in AXES and not isinstance(value, Vec3) and not value.free_symbols:
            faces.append((AXES.index(part.label.name), value))
    facts = state.facts
    if not faces or facts.box is None or facts.ray is None:
        return []
    true = _facing_faces(facts.ray, facts.box)
    own_v = state.value("v")
    own = _facing_faces(Ray(facts.ray.origin, own_v), facts.box) if _moving(own_v) else true
    given = {(i, simplest(v)) for i, v in faces}
    if given == true:
        return [right("follows-true", "facing")]
    if given == own and "v" in state.names:
        return [right("follows-own", "facing", line=state.names["v"].line)]

    def listing(items: set) -> Listing:
        return Listing(tuple(eq(Sym(AXES[i]), v) for i, v in sorted(items, key=lambda f: f[0])))

    away = {(i, v) for i, v in given if (i, v) not in true}
    return [
        wrong(
            "facing",
            "facing",
            v=facts.ray.direction,
            right=listing(true),
            away=listing(away) if away else listing(given),
        )
    ]


def _facing_faces(ray: Ray, box: Any) -> set[tuple[int, sp.Expr]]:
    """The faces the ray can cross, as the box decides them (the first face plane of each
    axis met after the start: which depends on where the ray starts, not only on v)."""
    return {(f.axis, simplest(f.value)) for f in box.faces_ahead(ray)}


def _moving(v: Any) -> bool:
    return isinstance(v, Vec3) and not v.is_zero()
