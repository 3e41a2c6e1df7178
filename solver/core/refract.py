"""Refraction through a surface: Snell's law in vector form, total internal reflection, and the
Fresnel split (Schlick's approximation or the full Fresnel equations), all exact.

d is the unit direction of travel, n the unit normal on the side the light comes from
(n·d < 0), η = n₁/n₂, cos θi = −n·d and k = 1 − η²(1 − cos²θi) = cos²θt. When k < 0 no
refracted ray exists (total internal reflection, R = d − 2(n·d)n); at k = 0, the critical angle,
the refracted ray would graze the surface carrying no light (Fresnel's R is 1 there), so that is
total internal reflection too — the rule every arithmetic of the tracer uses. Otherwise
T = η d + (η cos θi − cos θt) n.
"""

from __future__ import annotations

import sympy as sp

from ..errors import GeometryError
from ..record import frozen
from .derivation import Working
from .exact import is_unit, sign, simplest, simplest_vec, unit_vec
from .labels import Label
from .results import Solution
from .vector import Vec3, exact
from .working import Dot, Norm, Over, Scaled, Squared, Sym, Terms, eq

N, D, V, T_, R_ = (Sym(s, vector=True) for s in ("n", "d", "v", "T", "R"))
COS_I = Label("cos(theta_i)", "cos θi", r"\cos\theta_i")
COS_T = Label("cos(theta_t)", "cos θt", r"\cos\theta_t")
COS2_I = Label("cos^2(theta_i)", "cos²θi", r"\cos^2\theta_i")
COS2_T = Label("cos^2(theta_t)", "cos²θt", r"\cos^2\theta_t")
ETA = Label("eta", "η", r"\eta")
N1, N2, K, R0 = sp.Symbol("n1"), sp.Symbol("n2"), sp.Symbol("k"), sp.Symbol("R0")


@frozen
class RefractResult:
    """``status`` is 'refracted' or 'total-internal-reflection'.

    ``entering`` says which side the light came from (against the outward normal: into the
    glass); ``normal`` is the unit normal facing the incoming light, ``eta`` = n₁/n₂.
    ``reflected`` is the mirror direction (always computed: TIR uses it, and so does Fresnel).
    """

    status: str
    entering: bool
    incident: Vec3
    normal: Vec3
    n1: sp.Expr
    n2: sp.Expr
    eta: sp.Expr
    cos_i: sp.Expr
    k: sp.Expr
    reflected: Vec3
    cos_t: sp.Expr | None = None
    refracted: Vec3 | None = None

    @property
    def total_internal_reflection(self) -> bool:
        return self.status == "total-internal-reflection"


def refract(
    direction: Vec3, outward_normal: Vec3, index_inside: object, index_outside: object = 1
) -> Solution:
    """Refract light travelling along ``direction`` at a surface with ``outward_normal``.

    The side is decided by the sign of n·v (exactly): against the normal the light enters the
    material (n₁ = outside, n₂ = inside), along it the light leaves (the normal is turned round).
    """
    inside, outside = exact(index_inside), exact(index_outside)
    if sign(inside) <= 0 or sign(outside) <= 0:
        raise GeometryError("an index of refraction must be positive")
    w = Working("refract", direction=direction, normal=outward_normal)
    d = direction if is_unit(direction) else unit_vec(direction)
    if d != direction:
        w.step("refract-unit-direction", eq(D, Over(V, Norm(V)), d), norm=direction.norm())
    n = outward_normal if is_unit(outward_normal) else unit_vec(outward_normal)
    if n != outward_normal:
        w.step("refract-unit-normal", eq(N, n))
    n_dot_d = simplest(n.dot(d))
    if sign(n_dot_d) == 0:
        raise GeometryError("the ray runs along the surface (n·d = 0): there is nothing to refract")
    entering = sign(n_dot_d) < 0
    if entering:
        n1, n2 = outside, inside
        w.step("refract-entering", eq(Dot(N, D), Dot(n, d), n_dot_d), n1=n1, n2=n2, N1=N1, N2=N2)
    else:
        n1, n2 = inside, outside
        n = -n
        w.step(
            "refract-leaving",
            eq(Dot(N, D), Dot(-n, d), n_dot_d),
            eq(Dot(N, D), Dot(n, d), simplest(-n_dot_d)),
            n1=n1,
            n2=n2,
            N1=N1,
            N2=N2,
            normal=n,
        )
    eta = simplest(n1 / n2)
    cos_i = simplest(-n.dot(d))
    w.step(
        "refract-eta",
        eq(ETA, Over(N1, N2), Over(n1, n2), eta),
        eq(COS_I, Scaled(-1, Dot(N, D)), cos_i),
    )
    k = simplest(1 - eta**2 * (1 - cos_i**2))
    w.step("refract-k", eq(K, Terms((1, -(ETA**2) * (1 - COS2_I))), k), cos2t=COS2_T)
    reflected = simplest_vec(d - n * (2 * n.dot(d)))
    if sign(k) <= 0:  # at the critical angle (k = 0) too: the grazing refracted ray carries none
        w.step(
            "refract-tir" if sign(k) < 0 else "refract-critical",
            eq(R_, Terms((D, Scaled(Scaled(-2, Dot(N, D)), N))), reflected),
            k=k,
        )
        result = RefractResult(
            "total-internal-reflection", entering, d, n, n1, n2, eta, cos_i, k, reflected
        )
        return Solution(
            "refract", {"direction": direction, "normal": outward_normal}, result, w.done()
        )
    cos_t = simplest(sp.sqrt(k))
    w.step("refract-cos-t", eq(COS_T, sp.sqrt(K), cos_t))
    coef = simplest(eta * cos_i - cos_t)
    refracted = simplest_vec(d * eta + n * coef)
    w.step(
        "refract-formula",
        eq(
            T_,
            Terms((Scaled(ETA, D), Scaled(Terms((Scaled(ETA, COS_I), -COS_T)), N))),
            Terms((Scaled(eta, d), Scaled(coef, n))),
            refracted,
        ),
    )
    w.step("refract-result", eq(T_, refracted), refracted=refracted)
    result = RefractResult(
        "refracted", entering, d, n, n1, n2, eta, cos_i, k, reflected, cos_t, refracted
    )
    return Solution("refract", {"direction": direction, "normal": outward_normal}, result, w.done())


@frozen
class FresnelResult:
    """How a refracted ray's light divides: ``reflectance`` R and ``transmittance`` 1 − R."""

    method: str  # 'schlick' or 'fresnel'
    reflectance: sp.Expr
    transmittance: sp.Expr


def fresnel_split(result: RefractResult, method: str = "schlick") -> Solution:
    """The reflected and refracted weights at a refraction (R = 1 under total reflection)."""
    w = Working("fresnel", method=Sym(method))
    if result.total_internal_reflection:
        w.step("fresnel-tir")
        return Solution(
            "fresnel",
            {"method": method},
            FresnelResult(method, sp.Integer(1), sp.Integer(0)),
            w.done(),
        )
    n1, n2, ci, ct = result.n1, result.n2, result.cos_i, result.cos_t
    if method == "schlick":
        r0 = simplest(((n1 - n2) / (n1 + n2)) ** 2)
        w.step("fresnel-schlick-r0", eq(R0, Squared(Over(Terms((N1, -N2)), Terms((N1, N2)))), r0))
        cos = ci if sign(n1 - n2) <= 0 else ct
        which = COS_I if cos is ci else COS_T
        refl = simplest(r0 + (1 - r0) * (1 - cos) ** 5)
        w.step(
            "fresnel-schlick",
            eq(Sym("R"), Terms((R0, (1 - R0) * (1 - which) ** 5)), refl),
            angle=which,
        )
    elif method == "fresnel":
        rs = simplest(((n1 * ci - n2 * ct) / (n1 * ci + n2 * ct)) ** 2)
        rp = simplest(((n1 * ct - n2 * ci) / (n1 * ct + n2 * ci)) ** 2)
        refl = simplest((rs + rp) / 2)
        w.step("fresnel-equations", eq(Sym("R_s"), rs), eq(Sym("R_p"), rp), eq(Sym("R"), refl))
    else:
        raise GeometryError(f"unknown Fresnel method {method!r}: use 'schlick' or 'fresnel'")
    trans = simplest(1 - refl)
    w.step("fresnel-weights", eq(Sym("R"), refl), eq(Sym("T"), trans))
    return Solution("fresnel", {"method": method}, FresnelResult(method, refl, trans), w.done())
