"""Why a value in a working is wrong, in the notes' terms: the normal over ‖v‖ instead of r, L the
wrong way round, R with the sign of L flipped, a decimal cut short, one coordinate off."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...core.exact import T, is_unit, same, unit_vec
from ...core.raylines import P
from ...core.vector import AXES, Vec3
from ...core.working import Applied, Implicit, Norm, Squared, Sym, Terms
from ...parse.working import Places
from ..mistakes import first, formula_slip, known_of, wrong_values
from ..values import agrees, may_be_unit, near_misses
from ..why import along_ray, normal_way, not_first, off_coordinates
from .expect import Expect, multiple_of
from .findings import Finding, decimal_slip, wrong
from .state import State, Stated

Value = sp.Expr | Vec3
N, L, V = sp.Symbol("n"), sp.Symbol("L"), sp.Symbol("v")


@dataclass(frozen=True)
class Given:
    """A member of a chain as the student wrote it: its value, text, decimal places, the text of
    each component (for a bracket), and its formula (every name a symbol) when it has names."""

    value: Value
    text: str
    places: Places
    parts: tuple[str, ...] | None = None
    formula: sp.Expr | None = None


def diagnose(expect: Expect, given: Given, state: State) -> list[Finding]:
    """The slips in a member that matches none of the expected values."""
    special = _SPECIAL.get("point" if expect.kind.startswith("point") else expect.kind)
    if special is not None:
        found = special(expect, given, state)
        if found:
            return found
    return compare(expect, given)


def _ref(expect: Expect) -> Value | None:
    if expect.true:
        return expect.true[0]
    return expect.own[0][0] if expect.own else None


def compare(expect: Expect, given: Given, ref: Value | None = None) -> list[Finding]:
    """A decimal near its value, one component off, or simply a different value."""
    ref = _ref(expect) if ref is None else ref
    step, name = expect.step, expect.what
    if ref is None:
        return [wrong("no-value", step, name=name, given=given.text)]
    found = near_misses(given.value, ref, given.places)
    out = [decimal_slip(d, step, _part(given, i)) for i, d in found]
    near = {i for i, _ in found}
    if isinstance(ref, Vec3) and isinstance(given.value, Vec3):
        value = given.value
        off, variant = off_coordinates(
            lambda i: agrees(value[i], ref[i], _one(given.places, i)),  # type: ignore[index]
            lambda i: same(-value[i], ref[i]),  # type: ignore[index]
            near,
        )
        code = "coordinate" + (f".{variant}" if variant else "")
        if len(off) == 1:
            i = off[0]
            key = "coordinate" if expect.step in ("point", "parametric", "start") else "component"
            found = wrong(
                key,
                step,
                code,
                name=name,
                right=ref,
                axis=AXES[i],
                part=ref[i],
                given=_part(given, i),
            )
            out.insert(0, found)
        elif off:
            out.insert(0, wrong("value-wrong", step, code, name=name, right=ref, given=given.text))
    elif not near:
        out.append(wrong("value-wrong", step, name=name, right=ref, given=given.text))
    return out


def restated(own: Value, places: Places, expect: Expect, state: State) -> Stated | None:
    """The latest earlier line whose wrong value this value says again (each component of a
    vector true, or a value already marked wrong), or None."""

    def slipped(value: Value, p: Places) -> Stated | None:
        before = (s for s in reversed(state.slipped) if s.line != state.number)
        return next((s for s in before if agrees(value, s.value, p)), None)

    whole = slipped(own, places)
    if whole is not None or not isinstance(own, Vec3) or not expect.true:
        return whole
    ref, found = expect.true[0], None
    if not isinstance(ref, Vec3):
        return None
    for i, c in enumerate(own):
        if agrees(c, ref[i], _one(places, i)):
            continue
        s = slipped(c, _one(places, i))
        if s is None:
            return None
        found = s if found is None or s.line > found.line else found
    return found


def _one(places: Places, i: int) -> Places:
    return (places[i],) if len(places) == 3 else (None,)


def _part(given: Given, i: int | None) -> str:
    if i is None:
        return given.text
    if given.parts is not None:
        return given.parts[i]
    value = given.value
    return str(value[i]) if isinstance(value, Vec3) else given.text


# ----- one diagnosis per quantity -----------------------------------------------------------------


def _named(of: str, given: Given, state: State, step: str, own: bool = False) -> list[Finding]:
    """The catalogue's first mistake (:func:`solver.check.mistakes.first`) with quantity ``of``
    whose wrong value the student's is: its [working] sentence, with the answer's code. With
    ``own``, the mistakes worked from n and L use the student's own n and L."""
    value = given.value
    if not isinstance(value, Vec3):
        return []
    mine = {"n": state.value("n"), "L": state.value("L")} if own else None
    found = first(
        wrong_values(of, known_of(state.facts, mine)),
        lambda w: same(value, w) or agrees(value, w, given.places),
        lambda w: multiple_of(value, w, "positive"),
        lambda: may_be_unit(value, given.places),  # a decimal to its digits, as an answer's
    )
    if found is None:
        return []
    mistake, values = found
    return [wrong(mistake.working, step, mistake.key, **{**values, "given": given.text})]


def _normal(expect: Expect, given: Given, state: State) -> list[Finding]:
    facts, value = state.facts, given.value
    if not isinstance(value, Vec3) or facts.raw_normal() is None:
        return []
    raw = facts.raw_normal()
    if facts.sphere is not None:
        return _named("n", given, state, "normal")
    if multiple_of(value, raw, "any") and normal_way(facts, -1) == "reversed":  # as check says
        key = "n-reversed" if facts.plane is not None else "n-reversed-corners"  # a triangle
        return [wrong(key, "normal", given=given.text, normal=raw, plane=facts.plane)]
    if facts.plane is not None:
        return [wrong("n-plane", "normal", given=given.text, normal=raw, plane=facts.plane)]
    return []


def _reflected(expect: Expect, given: Given, state: State) -> list[Finding]:
    f = given.formula
    if f is not None and f.free_symbols & {N, L, V}:
        key, code = formula_slip(sp.expand(f))  # R written as a formula in n, L (and v)
        return [wrong(key, "reflected", code, given=given.text)]
    found = _named("R", given, state, "reflected", own=True)
    light = state.value("L")
    if found and found[0].key == "R-n-not-unit":
        state.marked.add("unit")
    elif isinstance(state.value("n"), Vec3) and isinstance(light, Vec3) and not state.is_unit("L"):
        state.marked.add("unit")
        return [wrong("R-L-not-unit", "reflected", light=light, unit=unit_vec(light))]
    return found


def _coordinate(expect: Expect, given: Given, state: State) -> list[Finding]:
    """x = 1 + 2/3 = 5/3: the coordinate of P(t) at the student's t (or the true one)."""
    axis = AXES.index(expect.what.name)
    for t in state.t_values() or state.facts.t_values:
        at = state.at(t)
        if at is None:
            continue
        if near_misses(given.value, at[axis], given.places):
            return compare(expect, given, at[axis])
        coords = state.coordinates()
        return [
            wrong(
                "coordinate-at",
                "point",
                axis=AXES[axis],
                t=t,
                right=at[axis],
                given=given.text,
                formula=coords[axis] if coords is not None else None,
            )
        ]
    return []


def _ray_coordinate(expect: Expect, given: Given, state: State) -> list[Finding]:
    """x = 1 + t (a coordinate of the ray, p + t·v), or P(t) with one coordinate of it wrong."""
    ref, value = _ref(expect), given.value
    if ref is None:
        return []
    if expect.kind == "coordinate-t":
        i, right, text = AXES.index(expect.what.name), ref, given.text
    elif isinstance(ref, Vec3) and isinstance(value, Vec3):
        off = [i for i in range(3) if not same(value[i], ref[i])]
        if len(off) != 1:
            name = Applied(P, T)
            return [wrong("value-wrong", "parametric", name=name, right=ref, given=given.text)]
        i, right, text = off[0], ref[off[0]], _part(given, off[0])
    else:
        return []
    ray = state.facts.ray
    return [wrong("ray-coordinate", "parametric", axis=AXES[i], right=right, given=text, ray=ray)]


def _point_role(expect: Expect, given: Given, state: State) -> list[Finding]:
    facts, value = state.facts, given.value
    if not isinstance(value, Vec3):
        return []
    role = expect.kind.removeprefix("point-")
    start = facts.names.get("P0")
    others = [p for p in facts.points if same(p, value)]
    why = not_first(facts.crossing_items, facts.first, lambda p: same(p, value))
    if role == "first" and why is not None:  # read from the problem's crossings
        which, crossing = why
        if which == "none":
            return [wrong("first-none", "first", given=given.text)]
        if which == "behind":
            return [wrong("first-behind", "first", given=given.text, t=crossing.t, start=start)]
        return [wrong("first-far", "first", given=given.text, first=facts.first, start=start)]
    if role == "first" and isinstance(start, Vec3) and same(value, start):
        return [
            wrong("first-is-start", "first", given=given.text, first=facts.first, shape=facts.noun)
        ]
    if role == "start" and isinstance(start, Vec3) and (others or facts.first is not None):
        return [wrong("start-swapped", "start", given=given.text, start=start, shape=facts.noun)]
    g = facts
    if role in ("entry", "exit") and "entry" in g and "exit" in g:
        other = g.get("exit" if role == "entry" else "entry")
        if same(other, value):
            entry, exit_ = g.get("entry"), g.get("exit")
            ts = {id(p): c.t for p in (entry, exit_) for c in g.crossings if same(c.point, p)}
            return [
                wrong(
                    "entry-exit-swapped",
                    "entry-exit",
                    entry=entry,
                    exit=exit_,
                    t_in=ts.get(id(entry)),
                    t_out=ts.get(id(exit_)),
                )
            ]
    return _off_object(expect, given, state)


def _off_object(expect: Expect, given: Given, state: State) -> list[Finding]:
    """A point on the ray that is not where it meets the object, or a point off the ray."""
    facts, value = state.facts, given.value
    if facts.ray is None or not isinstance(value, Vec3) or not facts.points:
        return []
    on = along_ray(facts.ray, value, facts.crossing_items)
    if on is not None:
        t = on[0]
        met = facts.get("points") or facts.points  # where it meets the shape itself
        named, at = expect.target if isinstance(expect.target, tuple) else (None, None)
        if named == "point" and at is not None and any(same(value, p) for p in met):  # P(1) =
            return [wrong("point-at-other-t", "point", given=given.text, t=t, at=at)]
        shape = facts.noun
        return [
            wrong("point-not-a-crossing", "point", given=given.text, t=t, points=met, shape=shape)
        ]
    return []


def _radius(expect: Expect, given: Given, state: State) -> list[Finding]:
    sphere = state.facts.sphere
    if sphere is not None and not isinstance(given.value, Vec3) and same(given.value, sphere.r2):
        return [wrong("r-squared", "radius", given=given.text, r=sphere.radius, r2=sphere.r2)]
    return []


def _expression(expect: Expect, given: Given, state: State) -> list[Finding]:
    """n·v = … or ‖v‖² = …: show the products or the squares that make the right value."""
    head = expect.target[1] if isinstance(expect.target, tuple) else None
    right = _ref(expect)
    if head is None or right is None or isinstance(right, Vec3):
        return []
    if head == N * L and not state.units():
        state.marked.add("unit")
        n, light = state.value("n"), state.value("L")
        if isinstance(n, Vec3) and not is_unit(n):
            return [wrong("dot-n-not-unit", "dot", normal=n, unit=unit_vec(n))]
        if isinstance(light, Vec3):
            return [wrong("R-L-not-unit", "dot", light=light, unit=unit_vec(light))]
    env = state.env(own=state.accepted(head))
    if head.is_Mul and len(head.args) == 2 and all(a.is_Symbol for a in head.args):
        names = sorted((s.name for s in head.args), key=lambda n: str(expect.what).find(n))
        a, b = (env.get(n) for n in names)
        if a is not None and b is not None and hasattr(a, "items") and hasattr(b, "items"):
            u, w = a.vec3(), b.vec3()  # type: ignore[union-attr]
            products = Terms(tuple(Implicit((p, q)) for p, q in zip(u, w, strict=True)))
            return [
                wrong(
                    "dot-wrong",
                    "dot",
                    name=expect.what,
                    products=products,
                    right=right,
                    given=given.text,
                )
            ]
    if head.is_Pow and head.exp == 2 and str(head.base).startswith("‖"):
        name = str(head.base).strip("‖")
        vec = env.get(name)
        if vec is not None and hasattr(vec, "items"):
            squares = Terms(tuple(Squared(c) for c in vec.vec3()))  # type: ignore[union-attr]
            return [
                wrong(
                    "norm-wrong",
                    "norm",
                    name=Norm(Sym(name, True), True),
                    squares=squares,
                    right=right,
                    given=given.text,
                )
            ]
    return []


_SPECIAL = {
    "normal": _normal,
    "light": lambda expect, given, state: _named("L", given, state, "light"),
    "reflected": _reflected,
    "coordinate": _coordinate,
    "coordinate-t": _ray_coordinate,
    "parametric": _ray_coordinate,
    "point": _point_role,
    "r": _radius,
    "expression": _expression,
}
