"""Why an equation in t, or the t values read from one, is wrong: the slip named as the notes
would name it, found by comparing the student's polynomial with the one it should be."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.exact import (
    T,
    coefficients,
    degree,
    discriminant,
    proportional,
    real_roots,
    same,
    sign,
    simplest,
)
from ...core.vector import AXES, Vec3
from ...core.working import Dot, Listing, Norm, Scaled, Sym, Terms, eq
from ...parse.answer.vocabulary import PLUS_MINUS
from ...words import noun
from ..mistakes import DIVIDED, EXPAND, MOVED, T_SIGN
from ..values import agrees, near_misses
from ..why import negated_root
from .findings import Finding, decimal_slip, right, wrong
from .state import DISCRIMINANT, XYZ, State, Stated, TEquation, X, Y, Z


def solutions(roots: tuple[sp.Expr, ...] | None) -> Any:
    """t = 1, t = 2 (a Listing of equations), for a sentence."""
    return Listing(tuple(eq(Sym("t"), r) for r in roots or ()))


# ----- equations ------------------------------------------------------------------------------


def equation_slip(teq: TEquation, text: str, state: State, step: str) -> Finding:
    """The slip in an equation that has neither the previous line's solutions nor the true ones
    (compared with the latest equation, even with t values written after it)."""
    e, facts, prev = teq.expr, state.facts, state.equation
    before = prev.value if prev is not None else None
    if before is not None:
        if _factored(teq):
            found = _factor_signs(before, e, step)
        else:
            found = _expansion(before, e, step) or _moved(before, e, step)
        if found is not None:
            return found
    if before is None and facts.ray is not None:
        found = _sphere_coefficients(e, state) if facts.sphere is not None else None
        found = found or _substitution(e, state)
        if found is not None:
            return found
    if facts.box is not None:
        found = _face(teq, state)
        if found is not None:
            return found
    roots = real_roots(e)
    if before is not None:
        was = real_roots(before.expr)
        key = "not-same-solutions" + ("" if was else "-was-none") + ("" if roots else "-none")
        return wrong(
            key,
            step,
            line=prev.line,
            before=solutions(was),  # type: ignore[union-attr]
            after=solutions(roots),
            given=text,
        )
    if facts.equation is None:
        return wrong("not-the-equation-unknown", step, given=text, shape=facts.noun)
    return wrong(
        "not-the-equation", step, right=eq(facts.equation, 0), given=text, shape=facts.noun
    )


def _expansion(before: TEquation, e: sp.Expr, step: str) -> Finding | None:
    """A square multiplied out without its middle term (or with it wrong): the catalogue's
    ``EXPAND``, compared with e scaled to the line before."""
    scale = _scale(before.expr, e)
    if sp.expand(scale * e - before.expr) == 0 or not before.squares:
        return None
    for w, values in EXPAND.wrong(before):
        if sp.expand(scale * e - w) == 0:
            return wrong(EXPAND.working, "expand", **values)
    return None


def _scale(before: sp.Expr, e: sp.Expr) -> sp.Expr:
    """k with k·e comparable to ``before``: the ratio of their t² (or t) coefficients."""
    cb, ce = coefficients(before)[::-1], coefficients(e)[::-1]  # lowest power first
    for power in (2, 1):
        if len(cb) > power < len(ce) and ce[power] != 0 and cb[power] != 0:
            return simplest(cb[power] / ce[power])
    return sp.Integer(1)


def _moved(before: TEquation, e: sp.Expr, step: str) -> Finding | None:
    """A term taken across '=' with its sign unchanged (the catalogue's ``MOVED``)."""
    for w, values in MOVED.wrong(before):
        if proportional(e, w):
            return wrong(MOVED.working, step, **values)
    return None


def _factored(teq: TEquation) -> bool:
    """(t − 1)(t − 2) = 0: one side a single product of degree 2 or more."""
    for side in (1, -1):
        terms = [t for t, s in teq.terms if s == side]
        if len(terms) == 1 and (degree(terms[0]) or 0) >= 2:
            return True
    return False


def _factor_signs(before: TEquation, e: sp.Expr, step: str) -> Finding | None:
    """(t + 1)(t + 2) = 0 for 2t² − 6t + 4 = 0: the brackets' signs are the wrong way round."""
    was, now = real_roots(before.expr), real_roots(e)
    if was and now and len(was) == len(now) and all(any(same(-x, y) for y in now) for x in was):
        return wrong("factor-signs", step, right=solutions(was), after=solutions(now))
    return None


def _substitution(e: sp.Expr, state: State) -> Finding | None:
    """P(t) put into the shape's equation f = 0 (x + 2y − z − 3 = 0) with one coordinate's sign
    wrong (its t-part, its constant part, or both), one coordinate left out, or the shape's
    constant left out: f(P(t)) so changed, for any shape with one surface function."""
    shape, coords = state.facts.shape, state.coordinates()
    f = getattr(shape, "value_at", None)
    if f is None or coords is None:
        return None
    right = sp.expand(f(coords))
    for i, c in enumerate(coords):
        axis = (X, Y, Z)[i]
        term = sp.expand(f(XYZ) - f(Vec3(*(0 if a == axis else a for a in XYZ))))  # n_i x_i
        if term == 0:
            continue
        values = dict(axis=AXES[i], coordinate=c, term=term, right=sp.expand(term.subs(axis, c)))
        p, v = c.subs(T, 0), sp.expand(c - c.subs(T, 0))
        flips = ((v, p - v), (p, -p + v), (c, -c))  # the t-part, the constant part, or both
        for part, swapped in flips:
            given = sp.expand(term.subs(axis, swapped))
            if part != 0 and sp.expand(e - (right - values["right"] + given)) == 0:
                return wrong("substitute-sign", "substitute", given=given, **values)
        if sp.expand(e - (right - values["right"])) == 0:
            return wrong("substitute-missing", "substitute", **values)
    constant = f(Vec3(0, 0, 0))
    if constant != 0 and sp.expand(e - (right - constant)) == 0:
        return wrong(
            "substitute-constant",
            "substitute",
            constant=constant,
            plane=shape,
            shape=noun(shape.kind),
        )
    return None


def _sphere_coefficients(e: sp.Expr, state: State) -> Finding | None:
    """‖v‖²t² + 2(P0·v)t + ‖P0‖² − r² = 0 with one coefficient wrong: say which."""
    facts = state.facts
    if degree(e) != 2 or facts.equation is None or not facts.sphere.at_origin():  # type: ignore[union-attr]
        return None
    given, right = coefficients(e), coefficients(facts.equation)
    scale = simplest(right[0] / given[0])
    off = [i for i in range(3) if not same(simplest(given[i] * scale), right[i])]
    if len(off) != 1:
        return None
    v, p0 = Sym("v", True), Sym("P0", True)
    names = (Norm(v, True), Scaled(2, Dot(p0, v)), Terms((Norm(p0, True), -(sp.Symbol("r") ** 2))))
    i = off[0]
    return wrong(
        "meets-coefficient",
        "substitute",
        name=names[i],
        right=right[i],
        given=simplest(given[i] * scale),
    )


def _face(teq: TEquation, state: State) -> Finding | None:
    """8 − t = 6 (not a face of the box), 7 − t = 5 (the y-coordinate set to an x-face), on the
    true ray and then on the student's own."""
    faces = state.facts.faces()
    for own in (False, True):
        for axes, owners, moving, fixed in state.face_sides(teq, own):
            if owners and not set(axes) & set(owners):  # a face's value, another coordinate
                j = owners[0]
                right = state.coordinates(own)[j]  # type: ignore[index]
                key = "face-axis" if axes else "face-coordinate"
                face = eq(Sym(AXES[j]), fixed)
                return wrong(key, "face", face=face, axis=AXES[j], right=right, given=moving)
            if axes and not owners:  # a coordinate of the ray set to no face's value
                i = axes[0]
                own_faces = tuple(eq(Sym(AXES[i]), v) for j, v in faces if j == i)
                return wrong("face-value", "face", axis=AXES[i], faces=own_faces, given=fixed)
    return None


# ----- t values -------------------------------------------------------------------------------


def covers(values: list[Any], places: list[tuple], roots: tuple[sp.Expr, ...]) -> bool:
    """Each value is a different one of the roots (exactly, or rounded to its places)."""
    left = list(roots)
    for v, p in zip(values, places, strict=True):
        match = next((r for r in left if agrees(v, r, p)), None)
        if match is None:
            return False
        left.remove(match)
    return bool(values)


def t_slip(
    values: list[Any],
    places: list[tuple],
    texts: list[str],
    pm: tuple | None,
    prev: Stated | None,
    state: State,
    step: str,
) -> list[Finding]:
    """Why t values are wrong: the quadratic formula, a decimal cut short, a linear equation
    solved the wrong way round, or simply not the solutions."""
    latest = state.equation
    before = latest.value if latest is not None else None
    roots = real_roots(before.expr) if before is not None else None
    if prev is not None and isinstance(prev.value, tuple) and prev is not latest:
        roots = tuple(prev.value[0]) if roots is None else roots
    own = roots is not None  # the roots of a line of theirs, not only the problem's
    if roots is None:
        roots = state.facts.t_values
    if pm is not None and before is not None and degree(before.expr) == 2:
        found = _formula(before.expr, pm)
        if found is not None:
            return [found]
    decimals = []
    for v, p, text in zip(values, places, texts, strict=True):
        for r in dict.fromkeys((*(roots or ()), *state.facts.t_values)):
            for _, d in near_misses(v, r, p):
                decimals.append(decimal_slip(d, step, text))
    if decimals:
        return decimals
    negated = _negated(values, places, texts, roots or ())
    if len(negated) == 1:  # one root but for its sign: the answer checker's wrong-value.t-sign
        return [wrong(T_SIGN.working, step, T_SIGN.key, right=negated[0][0], given=negated[0][1])]
    if negated:
        return [wrong("t-signs", step, T_SIGN.key, right=solutions(roots), given=", ".join(texts))]
    if before is not None and degree(before.expr) == 1 and len(values) == 1:
        for w, found in MOVED.wrong(before):
            if same(w.subs(T, values[0]), 0):
                return [wrong(MOVED.working, step, **found)]
        for w, found in DIVIDED.wrong(before):
            if same(values[0], w):
                return [wrong(DIVIDED.working, step, given=texts[0], **found)]
    given = ", ".join(texts)
    met = tuple(state.facts.get("t", ()))  # the crossings' t, not the planes a box tries
    if not own and met:  # no equation of theirs to solve: where the line meets the shape
        tried = state.facts.t_values  # a t the shape's working tries is no slip: only the rest
        off = [
            x for v, p, x in zip(values, places, texts, strict=True) if not covers([v], [p], tried)
        ]
        found = {
            "right": solutions(met),
            "given": ", ".join(off or texts),
            "shape": state.facts.noun,
        }
        return [wrong("t-not-crossing", step, NOT_SOLUTIONS, **found)]
    key = (
        "t-no-solutions"
        if not roots
        else "t-not-solution"
        if len(roots) == 1
        else "t-not-solutions"
    )
    code = NOT_SOLUTIONS if roots else ""  # one code for a wrong t, however it is said
    return [wrong(key, step, code, right=solutions(roots), given=given)]


#: the stable code of a t that is not a solution (codes are never renamed: docs/diagnoses.md)
NOT_SOLUTIONS = "t-not-solutions"


def _negated(values: list, places: list, texts: list, roots: tuple) -> list[tuple]:
    """(the root, the text) of each value that is a root but for its sign, when every other
    value is a root; none when any value is neither."""
    out = []
    for v, p, text in zip(values, places, texts, strict=True):
        if any(agrees(v, r, p) for r in roots):
            continue
        root = negated_root(roots, lambda w, v=v: same(v, w))
        if root is None:
            return []
        out.append((root, text))
    return out


def _formula(quadratic: sp.Expr, pm: tuple[sp.Expr, sp.Expr]) -> Finding | None:
    """t = (−b ± √(b² − 4ac))/2a with 2a, −b or b² − 4ac wrong (found from the sum and the
    difference of the two values)."""
    a, b, c = coefficients(quadratic)
    disc = discriminant(a, b, c)
    s_plus, s_minus = pm
    total, gap = simplest(s_plus + s_minus), simplest(abs(s_plus - s_minus))
    right_total = simplest(-b / a)
    right_gap = simplest(sp.sqrt(disc) / abs(a)) if sign(disc) >= 0 else None
    if same(total, right_total) and right_gap is not None and not same(gap, right_gap):
        given = simplest((gap * a) ** 2)
        return wrong(
            "formula-discriminant", "quadratic-formula", disc=disc, given=given, a=a, b=b, c=c
        )
    if right_gap is None or b == 0 or sign(total) == 0:
        return None
    if same(total, -right_total) and same(gap, right_gap):
        return wrong("formula-minus-b", "quadratic-formula", minus_b=-b, given=b)
    divisor = simplest(-2 * b / total)
    if not same(divisor, 2 * a) and same(gap, simplest(2 * sp.sqrt(disc) / abs(divisor))):
        return wrong("formula-divisor", "quadratic-formula", two_a=simplest(2 * a), given=divisor)
    return None


def negative_root(value: Any, raw: str, number: int, state: State) -> list[Finding] | None:
    """``t = (12 ± √(144 − 180))/12``: the quadratic formula with b² − 4ac worked out negative,
    judged as the student's own Δ (kept, so that a miss said next follows from it): their
    quadratic's, or a slip. None: no ± in the line, so nothing a formula claims."""
    if not any(pm in raw for pm, _, _ in PLUS_MINUS):  # the answer reader's spellings of ±
        return None
    own, true = state.coefficients(own=True).get("Δ"), state.coefficients(own=False).get("Δ")
    state.quantities[DISCRIMINANT] = Stated(value, number, raw)
    line = state.equation.line if state.equation is not None else None
    if own is not None and same(value, own):
        if true is not None and same(own, true):
            return [right("follows-true", "quadratic-formula")]
        return [right("follows-own", "quadratic-formula", line=line)]
    right_value = own if own is not None else true
    if right_value is None:
        return None
    return [
        wrong("value-wrong", "quadratic-formula", name=Sym("Δ"), right=right_value, given=value)
    ]
