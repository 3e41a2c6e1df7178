"""From parsed equations to entities: planes (kept in the form written), box faces, spheres.

Each function takes an :class:`Equation` and the :class:`Parser` that read it (for the text and
the columns of error messages) and either returns the entity or raises a ParseError that says
why the equation is not that kind of object.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from fractions import Fraction

import sympy as sp

from ..core.exact import rational
from ..core.shapes import Box, Plane, Sphere
from ..core.vector import AXES, Vec3
from . import exact as E
from .coeffs import (
    coeff,
    degree_in,
    difference,
    is_zero,
    term_sides,
    total_degree,
)
from .exact import sympy_rational
from .expr import VARIABLES, Equation, Parser, X, Y, Z
from .front import plain
from .tokens import Token
from .values import Term

GENS = (X, Y, Z)
Mono3 = tuple[int, int, int]
_INTERVAL = r"\[([^\[\]]*)\]"
#: a box as the product of its three ranges, [0, 1] × [0, 2] × [0, 3], or a cube [0, 1]³
_PRODUCT = re.compile(rf"\s*{_INTERVAL}\s*[×x*]\s*{_INTERVAL}\s*[×x*]\s*{_INTERVAL}\s*\Z")
_CUBE = re.compile(rf"\s*{_INTERVAL}\s*(?:\^\s*3|³)\s*\Z")


def is_product(text: str) -> bool:
    """Whether ``text`` is a box written as a product of ranges: [0, 1] × [0, 1] × [0, 1]."""
    written = plain(text).text
    return bool(_PRODUCT.match(written) or _CUBE.match(written))


def box_product(text: str) -> Box:
    """The box [a, b] × [c, d] × [e, f] (or the cube [a, b]³)."""
    written = plain(text).text
    m = _PRODUCT.match(written) or _CUBE.match(written)
    assert m is not None
    groups = m.groups() if len(m.groups()) == 3 else m.groups() * 3
    lows, highs = [], []
    for axis, group in enumerate(groups):
        start = plain(text).column(m.start(min(axis + 1, len(m.groups()))))
        p = Parser(group, (), what=f"the box's {AXES[axis]}-range", hint=BOX_HINT)
        low = p.scalar()
        p.expect(",", message=f"a range is two numbers, [low, high], at column {start + 1}")
        high = p.scalar()
        p.expect_end()
        lows.append(low)
        highs.append(high)
    return Box(Vec3(*lows), Vec3(*highs))


PLANE_HINT = "write a plane as x + 2y - z - 3 = 0, z = 0, or point (0, 0, 0) normal (0, 0, 1)"
SPHERE_HINT = (
    "write a sphere as x^2 + y^2 + z^2 = 16, (x - 1)^2 + (y + 2)^2 + z^2 = 9, "
    "or centre (1, -2, 0) radius 3"
)
BOX_HINT = (
    "write a box as its six planes x = 0, x = 5, y = 0, y = 4, z = 0, z = -2, "
    "as ranges 0 ≤ x ≤ 5, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0, or as corners (0, 0, -2) to (5, 4, 0)"
)


def clean(value: sp.Expr) -> sp.Expr:
    """A constant in a tidy exact form (rationals untouched)."""
    return value if value.is_Rational else sp.radsimp(sp.expand(value))


def column_of(p: Parser, eq: Equation, pred: Callable[[Token], bool]) -> int:
    """The column of the first token of ``eq`` satisfying ``pred`` (else where ``eq`` starts)."""
    for tok in p.tokens:
        if eq.column <= tok.pos < max(eq.end, eq.column + 1) and pred(tok):
            return tok.pos
    return eq.column


def _has_var(name: str) -> Callable[[Token], bool]:
    return lambda tok: tok.kind == "name" and name in tok.text


def _is_power(tok: Token) -> bool:
    return tok.kind == "sup" or (tok.kind == "op" and tok.text == "^")


_T = VARIABLES.index("t")


def _scalar_sides(eq: Equation, p: Parser, what: str) -> tuple[Term, Term]:
    """The two sides of a scalar equation without t, as values of the grammar."""
    terms = eq.terms
    if terms is not None and isinstance(terms[0], Term) and isinstance(terms[1], Term):
        lhs, rhs = terms
    elif isinstance(eq.lhs, Vec3) or isinstance(eq.rhs, Vec3):
        raise p.error(f"an equation between vectors is not {what}", eq.column)
    else:
        lhs, rhs = Term(eq.lhs), Term(eq.rhs)
    if lhs.uses(_T) or rhs.uses(_T):  # type: ignore[union-attr]
        raise p.error(
            f"an equation with t in it is not {what}: t is the ray's parameter",
            column_of(p, eq, _has_var("t")),
        )
    return lhs, rhs  # type: ignore[return-value]


_ONE = (0, 0, 0)
_LINEAR = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
_SQUARES = ((2, 0, 0), (0, 2, 0), (0, 0, 2))
_CROSS = ((1, 1, 0), (1, 0, 1), (0, 1, 1))


def _source(p: Parser, eq: Equation) -> str:
    return p.text[eq.column : eq.end].strip()


def plane_from_equation(eq: Equation, p: Parser) -> Plane:
    """``a x + b y + c z + constant = rhs``: normal = coefficients (left minus right).

    With x, y and z only on the right (``0 = x + 2y - z - 3``, ``3 = x + 2y - z``) the sides are
    read the other way round, so the normal is the coefficients as written, (1, 2, −1), as a
    student reads them, and not their negative."""
    lhs, rhs = _scalar_sides(eq, p, "a plane")
    plane = _plane_of(lhs, rhs)
    if plane is not None:  # the commonest case, read off the exact polynomials
        return plane
    left, right, diff = _rational_sides(lhs, rhs) or term_sides(lhs, rhs, GENS)
    if total_degree(left) <= 0 and total_degree(right) > 0:
        lhs, rhs = rhs, lhs
        left, right, diff = _rational_sides(lhs, rhs) or term_sides(lhs, rhs, GENS)
    degree = total_degree(diff)
    if is_zero(diff) or degree == 0:
        raise p.error(f"'{_source(p, eq)}' has no x, y or z in it, so it is not a plane", eq.column)
    if degree > 1:
        raise p.error(
            f"'{_source(p, eq)}' has degree {degree}, so it is not a plane "
            "(a plane's equation is linear)",
            column_of(p, eq, _is_power) if degree == 2 else eq.column,
            "a plane is like x + 2y - z - 3 = 0; an equation with x^2 + y^2 + z^2 is a sphere",
        )
    normal = Vec3(*(clean(coeff(diff, *m)) for m in _LINEAR))
    return Plane(normal, clean(coeff(left, *_ONE)), clean(coeff(right, *_ONE)))


def box_face(eq: Equation, p: Parser) -> tuple[int, sp.Expr]:
    """``x = a`` (or ``2x = 10``, ``5 = x``) → (axis index, a)."""
    lhs, rhs = _scalar_sides(eq, p, "a face of a box")
    face = _face_of(lhs, rhs)
    if face is not None:  # the commonest case, read off the exact polynomials
        return face
    exact = _rational_coefficients(lhs, rhs)  # its monomials are diff's: the same checks
    diff = exact if exact is not None else difference(lhs, rhs, GENS)
    used = [i for i in range(3) if degree_in(diff, i) > 0]
    if total_degree(diff) != 1 or len(used) != 1:
        raise p.error(
            f"'{_source(p, eq)}' is not a face of an axis-aligned box",
            eq.column,
            "give each face as x = a, y = b or z = c",
        )
    axis = used[0]
    if exact is not None:  # x = a with rational numbers: -c/b in Python's fractions
        return axis, sympy_rational(-Fraction(exact.get(_ONE, 0)) / exact[_LINEAR[axis]])
    return axis, clean(-coeff(diff, *_ONE) / coeff(diff, *_LINEAR[axis]))


def box_from_faces(faces: list[tuple[int, sp.Expr, int]], p: Parser) -> Box:
    """Six faces (axis, value, column), two per axis, in any order → Box."""
    per_axis: list[list[sp.Expr]] = [[], [], []]
    for axis, value, column in faces:
        per_axis[axis].append(value)
        if len(per_axis[axis]) > 2:
            name = AXES[axis]
            raise p.error(
                f"{name} is given {len(per_axis[axis])} times: a box has exactly two {name}-faces",
                column,
                BOX_HINT,
            )
    for axis, values in enumerate(per_axis):
        name = AXES[axis]
        if not values:
            raise p.error(
                f"the box has no {name}-faces: it needs {name} = a and {name} = b",
                len(p.text.rstrip()),
                BOX_HINT,
            )
        if len(values) == 1:
            raise p.error(
                f"the box has only one {name}-face ({name} = {values[0]}): it needs two",
                len(p.text.rstrip()),
                BOX_HINT,
            )
    return Box(Vec3(*(v[0] for v in per_axis)), Vec3(*(v[1] for v in per_axis)))


def sphere_from_equation(eq: Equation, p: Parser) -> Sphere:
    """k(x² + y² + z²) + linear + constant = 0, completing the square → Sphere(centre, r²)."""
    lhs, rhs = _scalar_sides(eq, p, "a sphere")
    exact = _rational_coefficients(lhs, rhs)
    if exact is not None:  # the coefficients difference() would build, made straight from it
        sphere = _sphere_of(exact)
        if sphere is not None:  # the commonest case, with no sympy arithmetic
            return sphere
        diff = {mono: sympy_rational(q) for mono, q in exact.items()}
    else:
        diff = difference(lhs, rhs, GENS)
    degree = total_degree(diff)
    source = _source(p, eq)
    if is_zero(diff) or degree == 0:
        raise p.error(f"'{source}' has no x, y or z in it, so it is not a sphere", eq.column)
    if degree == 1:
        raise p.error(
            f"'{source}' has no squares, so it is a plane, not a sphere", eq.column, SPHERE_HINT
        )
    if degree > 2:
        raise p.error(
            f"'{source}' has degree {degree}, so it is not a sphere (a sphere has degree 2)",
            eq.column,
            SPHERE_HINT,
        )
    for mono, name in zip(_CROSS, ("xy", "xz", "yz"), strict=True):
        if coeff(diff, *mono) != 0:
            raise p.error(
                f"the equation has a term in {name}: a sphere has no cross terms",
                eq.column,
                SPHERE_HINT,
            )
    squares = [clean(coeff(diff, *m)) for m in _SQUARES]
    missing = [f"{a}²" for a, c in zip(AXES, squares, strict=True) if c == 0]
    if missing:
        raise p.error(
            f"{' and '.join(missing)} {'is' if len(missing) == 1 else 'are'} missing: "
            "a sphere has x², y² and z², all with the same coefficient",
            eq.column,
            SPHERE_HINT,
        )
    k = squares[0]
    if any(clean(c - k) != 0 for c in squares[1:]):
        shown = ", ".join(str(c) for c in squares)
        raise p.error(
            f"x², y² and z² have different coefficients ({shown}): "
            "that is an ellipsoid, not a sphere",
            eq.column,
            SPHERE_HINT,
        )
    if exact is not None:  # the common case: completing the square in Python's fractions
        q = Fraction(exact[(2, 0, 0)])
        half = [Fraction(exact.get(m, 0)) / q / 2 for m in _LINEAR]
        r2 = sum(h * h for h in half) - Fraction(exact.get(_ONE, 0)) / q
        return Sphere(Vec3(*(sympy_rational(-h) for h in half)), sympy_rational(r2))
    linear = [coeff(diff, *m) / k for m in _LINEAR]
    constant = coeff(diff, *_ONE) / k
    centre = Vec3(*(clean(-b / 2) for b in linear))
    r2 = clean(sum(b**2 for b in linear) / 4 - constant)
    return Sphere(centre, r2)


def _plane_of(lhs: Term, rhs: Term) -> Plane | None:
    """The plane of a linear equation with rational coefficients, as the lines after the call
    make it (sides swapped when x, y, z are only on the right); None when it is not one."""
    if lhs.poly is None or rhs.poly is None:
        return None
    degrees = []
    for poly in (lhs.poly, rhs.poly):
        most = -1  # the zero polynomial's −∞ and a constant's 0 read alike below
        for mono, root in poly:
            if root != 1 or mono[3]:
                return None
            if mono[0] + mono[1] + mono[2] > most:
                most = mono[0] + mono[1] + mono[2]
        degrees.append(most)
    left, right = (rhs.poly, lhs.poly) if degrees[0] <= 0 < degrees[1] else (lhs.poly, rhs.poly)
    diff = E.add(left, right, -1)
    if not diff or any(mono[0] + mono[1] + mono[2] != 1 for mono, _ in diff if mono != E.ONE):
        return None  # no x, y or z, or a square: the lines after the call say so
    if all(mono == E.ONE for mono, _ in diff):
        return None
    normal = Vec3(*(sympy_rational(diff.get((m, 1), 0)) for m in _LINEAR4))
    constants = (sympy_rational(side.get(_CONSTANT, 0)) for side in (left, right))
    return Plane(normal, *constants)


def _face_of(lhs: Term, rhs: Term) -> tuple[int, sp.Expr] | None:
    """(axis, a) of ``b·x + c = 0`` (any one of x, y, z) with rational b and c, as the lines
    after the call give it; None for anything else (they say what is wrong)."""
    if lhs.poly is None or rhs.poly is None:
        return None
    axis, b, c = -1, 0, 0
    for (mono, root), q in E.add(lhs.poly, rhs.poly, -1).items():
        if root != 1:
            return None
        if mono == E.ONE:
            c = q
        elif axis < 0 and mono in _LINEAR4:
            axis, b = _LINEAR4.index(mono), q
        else:  # a second axis, a square, t
            return None
    if axis < 0:
        return None
    if c.__class__ is int and b.__class__ is int:  # -c/b, in lowest terms, in one step
        return axis, rational(-c, b)
    return axis, sympy_rational(-Fraction(c) / b)


_LINEAR4 = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0))
_CONSTANT = (E.ONE, 1)
_SPHERE_TERMS = frozenset((*_SQUARES, *_LINEAR, _ONE))


def _sphere_of(exact: dict[Mono3, int | Fraction]) -> Sphere | None:
    """The sphere k(x² + y² + z²) + linear + constant = 0 with rational coefficients, completed
    in Python's exact numbers (what the checks and the arithmetic below give for one); None
    when it is not one, for the checks below to say why."""
    k = exact.get((2, 0, 0))
    if k is None or k != exact.get((0, 2, 0)) or k != exact.get((0, 0, 2)):
        return None
    if not _SPHERE_TERMS.issuperset(exact):
        return None
    b = [exact.get(m, 0) for m in _LINEAR]
    c = exact.get(_ONE, 0)
    if k.__class__ is int and c.__class__ is int and all(v.__class__ is int for v in b):
        centre = [Fraction(-v, 2 * k) for v in b]  # -b/2k and Σb²/4k² − c/k, in lowest terms
        r2 = Fraction(sum(v * v for v in b) - 4 * k * c, 4 * k * k)
    else:
        half = [Fraction(v) / k / 2 for v in b]
        centre, r2 = [-h for h in half], sum(h * h for h in half) - Fraction(c) / k
    return Sphere(Vec3(*(sympy_rational(v) for v in centre)), sympy_rational(r2))


def _rational_sides(lhs: Term, rhs: Term) -> tuple[dict, dict, dict] | None:
    """:func:`term_sides` when both sides' numbers are all rational: each coefficient made
    straight from the exact polynomial (None: a root, t or no polynomial in it)."""
    if lhs.poly is None or rhs.poly is None:
        return None
    out = []
    for poly in (lhs.poly, rhs.poly, E.add(lhs.poly, rhs.poly, -1)):
        sympy: dict[Mono3, sp.Expr] = {}
        for (mono, root), q in poly.items():
            if root != 1 or mono[3]:
                return None
            sympy[mono[:3]] = sympy_rational(q)
        out.append(sympy)
    return out[0], out[1], out[2]


def _rational_coefficients(
    lhs: Term, rhs: Term
) -> dict[tuple[int, int, int], int | Fraction] | None:
    """The coefficients of lhs − rhs in x, y, z as Python rationals, read off the exact
    polynomials (None: no polynomial, a root or t in it). Exact rational arithmetic on them gives
    the same numbers sympy's arithmetic on the sympy coefficients gives."""
    if lhs.poly is None or rhs.poly is None:
        return None
    out: dict[Mono3, int | Fraction] = {}
    for (mono, root), q in E.add(lhs.poly, rhs.poly, -1).items():
        if root != 1 or mono[3]:
            return None
        out[mono[:3]] = q
    return out


__all__ = [
    "BOX_HINT",
    "PLANE_HINT",
    "SPHERE_HINT",
    "box_face",
    "box_from_faces",
    "plane_from_equation",
    "sphere_from_equation",
]
