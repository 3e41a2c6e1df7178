"""The working of a ray against a cylinder: the axis, the components across it, the side's
quadratic, which roots are between the caps, each cap's disc; every decision read here comes
from :meth:`Cylinder.analyse` and its crossings (:mod:`.cylinder`)."""

from __future__ import annotations

import sympy as sp

from ..crossings import Line
from ..derivation import Working
from ..entities import Ray
from ..exact import T, sign, simplest
from ..fate import fate_step
from ..raylines import P
from ..results import Solution
from ..working import Applied, Dot, Norm, Over, PlusMinus, Relation, Scaled, Sym, Terms, eq
from .cylinder import V_PERP, W_PERP, A, Analysis, Cylinder, CylinderResult, U, V, W


def solve_cylinder(ray: Ray, cyl: Cylinder) -> Solution:
    """Every point where the line meets the cylinder (side and caps), sorted by t."""
    an = cyl.analyse(ray)
    found = an.crossings(cyl)
    w = Working("cylinder", ray=ray, cylinder=cyl)
    u = cyl.axis
    w.step(
        "cylinder-axis",
        eq(A, cyl.point),
        eq(U, u),
        eq(W, Terms((Sym("P0", True), Scaled(-1, A))), an.f),
    )
    w.step(
        "cylinder-perp",
        eq(V_PERP, Terms((V, Scaled(-1, Scaled(Over(Dot(V, U), Dot(U, U)), U)))), an.vp),
        eq(W_PERP, Terms((W, Scaled(-1, Scaled(Over(Dot(W, U), Dot(U, U)), U)))), an.fp),
    )
    a, b, c = an.a, an.b, an.c
    w.step(
        "cylinder-quadratic",
        eq(
            Terms(
                (
                    Scaled(Norm(V_PERP, True), T**2),
                    Scaled(Scaled(2, Dot(W_PERP, V_PERP)), T),
                    Norm(W_PERP, True),
                    -(sp.Symbol("r") ** 2),
                )
            ),
            0,
        ),
        eq(a * T**2 + b * T + c, 0),
        w_perp=W_PERP,
        v_perp=V_PERP,
    )
    if an.disc is None:
        where = {-1: "inside", 0: "on", 1: "outside"}[sign(c)]
        w.step(
            f"cylinder-parallel-{where}", eq(Norm(V_PERP, True), 0), v_perp=V_PERP, w_perp=W_PERP
        )
    else:
        where = sign(an.disc)
        w.step(
            {1: "cylinder-disc-two", 0: "cylinder-disc-tangent", -1: "cylinder-disc-miss"}[where],
            eq(Terms((sp.Symbol("b") ** 2, -4 * sp.Symbol("a") * sp.Symbol("c"))), an.disc),
        )
        if an.side:
            root = sp.sqrt(an.disc)
            w.step(
                "cylinder-roots",
                eq(T, Over(PlusMinus(-b, root), 2 * a)),
                *(eq(T, t) for t, *_ in an.side),
            )
    if cyl.capped:
        _caps_steps(w, cyl, an)
    if found.line is Line.ALONG:
        ends = [eq(Applied(P, h.t), h.point) for h in found.items]
        cap = an.in_cap_plane(cyl)
        key = "cylinder-across-cap" if cap else "cylinder-along-caps" if ends else "cylinder-along"
        w.step(key, *ends, part=Sym(cap or ""))
    elif not found.items:
        w.step("cylinder-miss")
    else:
        w.step("cylinder-hits", *(eq(Applied(P, h.t), h.point) for h in found.items))
    result = CylinderResult(found, parallel=an.disc is None)
    conclude(w, ray, cyl, result)
    return Solution("cylinder", {"ray": ray, "cylinder": cyl}, result, w.done())


def _caps_steps(w: Working, cyl: Cylinder, an: Analysis) -> None:
    """Which side roots are between the caps, then each disc: its plane, then the distance."""
    top = simplest(cyl.axis.norm2())
    for t, _, s, inside in an.side:
        w.step(
            "cylinder-side-between" if inside else "cylinder-side-beyond",
            eq(Dot(Terms((Sym("P", True), Scaled(-1, A))), U), s),
            *([Relation(0, "≤", Relation(s, "≤", top))] if inside else []),
            t=t,
            top=top,
        )
    cap = an.in_cap_plane(cyl)
    if cap is not None:
        w.step("cylinder-in-cap", eq(Dot(V, U), 0), part=Sym(cap))
    elif an.nv is not None and sign(an.nv) == 0:
        w.step("cylinder-caps-parallel")
    for name, t, point, dist2, on in an.caps:
        w.step(
            "cylinder-cap-on" if on else "cylinder-cap-off",
            eq(T, t),
            eq(Applied(P, t), point),
            Relation(dist2, "≤" if on else ">", cyl.r2),
            part=Sym(name),
        )


def conclude(w: Working, ray: Ray, shape: Cylinder, result: CylinderResult) -> None:
    """What the ray itself does (the end of the working, and all a float mode says)."""
    fate_step(w, ray, result.crossings)


def graph(g) -> None:
    """The cylinder's own quantities in its solution graph (``Kind.graph``): the axis A and u,
    w = P0 − A, the parts v⊥ and w⊥ across the axis, the side's quadratic (as ``equation``,
    with its a, b, c and discriminant Δ) and every t its working finds (``t tried``: the side's
    roots and each cap's plane, on the cap or not)."""
    cyl, ray = g.shape, g.ray
    if ray is None:
        return
    an = cyl.analyse(ray)
    g.add("A", cyl.point, given=True)
    g.add("u", cyl.axis, given=True)
    if "r" not in g:
        g.add("r", simplest(sp.sqrt(cyl.r2)), given=True)
    g.add("w", an.f, ("P0", "A"), lambda q: q("P0") - q("A"), optional=True)
    g.add("v_perp", an.vp, ("v", "u"), optional=True)
    g.add("w_perp", an.fp, ("w", "u"), optional=True)
    if "equation" not in g:
        g.quadratic(an.a * T**2 + an.b * T + an.c, ("v_perp", "w_perp"), optional_disc=True)
        for name, value in zip("abc", (an.a, an.b, an.c), strict=True):
            if name not in g:  # a ray parallel to the axis: a = 0, no quadratic
                g.add(name, value, ("equation",), optional=True)
    tried = [t for t, *_ in an.side] + [t for _, t, *_ in an.caps]
    g.add("t tried", tuple(tried), ("equation",), optional=True)
