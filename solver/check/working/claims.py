"""Conclusions in words: ``behind``, ``hits the front``, ``no intersection``, ``enters (5, 4, 3),
leaves (2, 1, 0)``, ``which is outside the box``, ``this is positive``. Each is judged against
the facts and, with follow-through, against the student's own values (the side from their n·v,
a miss from their equation with no real root)."""

from __future__ import annotations

from ...core.exact import sign, simplest
from ...core.vector import AXES, Vec3
from ...parse.answer import vocabulary as V
from ...parse.working import Chain, Line, Words, written_of
from ..values import holds
from . import expect as E
from . import subjects as S
from .chains import check_member
from .fate import behind_start, contained, cross, hit, miss, parallel, touch
from .findings import Finding, right, wrong
from .space import facing, location, on_faces
from .state import DISCRIMINANT, PRODUCTS, State, Stated, evaluate, symbols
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
    span = chain.members[-1]
    state.claims.append((role, Stated(value, number, span.text, (), written_of(line, span, value))))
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
    out += facing(clause, roles, state)
    start = words & BEHIND and (words & {"start"} or not facts.sided and words & {"starts"})
    if start:  # "behind the ray's start": about the t values, not the side of a surface
        out.append(behind_start(line, state))
    elif facts.sided and words & (FRONT | BEHIND):
        out.append(_side("front" if words & FRONT else "behind", number, state))
    no_real = _no_real_root(words, state)
    if no_real:  # "no real roots", "sqrt of a negative": the line misses it
        out.append(miss(number, state, roots=True))
    axis = any(w == "axis" or w.endswith("_axis") for w in words)
    if "parallel" in said and not words & PARTS and (not axis or "v_perp" in facts):
        out.append(parallel(number, state))  # "parallel", a cylinder's "parallel to the axis"
    if words & PARTS:
        pass  # "the ray is parallel to the caps and never crosses them": about the caps
    elif (words & NEGATIVE and words & (ROLES["hit"] | {"intersection"}) and not words & LATER) or (
        words & MISS
    ):
        out.append(miss(number, state))
    elif words & CONTAINED and words & {"plane", "mirror"}:
        out.append(contained(number, state))
    elif "cross" in said and not words & ROLES["facing"]:  # crosses, passes through, twice
        out += cross(number, state, alone=not clause.chains and _names_object(words, state))
    elif (words & ROLES["touch"] or _touch_said(clause)) and None not in said:
        out.append(touch(number, state))  # not "it is not tangent": that leaves it open
    elif _hit_claimed(clause, words, state):
        out.append(hit(number, state))  # "the ray hits the box", "so it enters the box"
    for word, sgn in SIGNS.items():
        if word in words and not no_real:
            out.append(_sign(sgn, line, state))
    for word, where in LOCATION.items():
        if word in words:
            out.append(location(where, line, clause, state, word))
    if "on" in words and words & {"box", "surface", "sphere"} and not words & set(LOCATION):
        out.append(location("on", line, clause, state, "on"))
    out += on_faces(clause, state)
    return out


def _touch_said(clause: Line) -> bool:
    """A run of words that says the ray only touches ("which just hits the edge"): within the
    run, not "hits the x-plane at (5, 4, 3), when t = 3, which is just on the edge", whose
    'just' says where the point is."""
    return any(isinstance(p, Words) and role_of(p.words) == "touch" for p in clause.parts)


#: words that say the equation in t has no real root: "no real roots", "the roots are not
#: real", "complex roots", "the square root of a negative (number)"
ROOT_NOUNS = {"root", "roots", "solution", "solutions"}
SQUARE_ROOT = {"sqrt", "√", "root"}


def _no_real_root(words: set[str], state: State) -> bool:
    """Whether a clause says the equation in t has no real root (so the line misses); "the
    discriminant is negative" too, when the student has stated no quadratic of their own (then
    it is about theirs, a sign: :func:`_sign`)."""
    if words & ROOT_NOUNS and ("real" in words and words & NEGATIVE or words & {"complex"}):
        return True
    if words & {"imaginary"} or (words & SQUARE_ROOT and {"of", "negative"} <= words):
        return True
    own = state.coefficients() or DISCRIMINANT in state.quantities
    return {"discriminant", "negative"} <= words and not own


#: verbs that claim the ray meets the object; words that make them no claim (a condition, a
#: question, a face that could be hit, a hedge)
HITTING = {"hits", "hit", "meets", "meet", "intersects", "intersect", "enters", "enter", "reaches"}
OPEN = {"if", "when", "whether", "could", "would", "might", "may", "can"}


def _hit_claimed(clause: Line, words: set[str], state: State) -> bool:
    """A clause that says, with no point in it, that the ray meets the object ("the ray hits
    the box", "so it enters the box"): not a side (hits the front), not one that ends where
    the next line's point goes ("… enters the box at"), not under a condition."""
    if not words & HITTING or words & (NEGATIVE | OPEN | FRONT | BEHIND) or clause.chains:
        return False
    if clause.words and clause.words[-1] in ("at", "through"):
        return False
    return _names_object(words, state)


def _names_object(words: set[str], state: State) -> bool:
    """Whether a clause names the object the ray meets (its noun, or 'it'), not a part of the
    working such as the axis."""
    return bool(words & {state.facts.noun, "it", "object", "shape"})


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
    true = facts.get("side")
    stated = state.quantities.get(PRODUCTS["n·v"])  # the side their own n·v gives (the graph's)
    own = state.follow("side", "n·v") if stated is not None else None
    state.side = Stated(claim, number, claim)
    if claim == true:
        return right("follows-true", "side")
    if own == claim:
        return right("follows-own", "side", line=stated.line)  # type: ignore[union-attr]
    n_dot_v = facts.get("n·v")
    return wrong(f"side-{true}" if true else "side-parallel", "side", n_dot_v=n_dot_v)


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
