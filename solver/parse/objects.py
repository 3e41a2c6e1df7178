"""Text → the notes' objects: numbers, vectors, rays, planes, boxes and spheres."""

from __future__ import annotations

import sympy as sp

from ..core.entities import Ray
from ..core.shapes import Box, Plane, Sphere
from ..core.vector import AXES, Vec3
from ..errors import ParseError
from .coeffs import coeff, of_term, total_degree
from .expr import VARIABLES, Parser, T, X, Y, Z
from .forms import (
    BOX_HINT,
    PLANE_HINT,
    SPHERE_HINT,
    box_face,
    box_from_faces,
    box_product,
    is_product,
    plane_from_equation,
    sphere_from_equation,
)
from .letters import parameter_of, respelled
from .normalform import dot_form
from .ranges import box_range, is_range, paired_faces
from .rays import linear_in_t, other_form, with_t
from .tokens import Token
from .values import Term, VecTerm, guarded, remembered

NUMBER_HINT = "write an exact number such as 2, -1/2, 0.5, 16·5 or 1/√6"
VECTOR_HINT = "write a vector as (1, 0, -2) or (1/√6, 1/√6, 2/√6)"
RAY_HINT = "write a ray as (1, 0, 0) + t(1, 0, -2)"
_ORIGIN = ("origin", "start", "from", "p0", "p_0", "p₀")
_DIRECTION = ("direction", "dir", "v")


@remembered
@guarded
def parse_number(text: str) -> sp.Expr:
    """An exact real constant: ``16·5`` → 33/2, ``1/√6``, ``2.5e-3`` → 1/400."""
    p = Parser(text, (), what="a number", hint=NUMBER_HINT)
    tok = p.peek()
    value = p.expression()
    if isinstance(value, VecTerm):
        raise p.error("expected a number, but this is a vector", tok)
    p.expect_end()
    return value.expr


@remembered
@guarded
def parse_vector(text: str) -> Vec3:
    """An exact vector or point: ``(1/√6, 1/√6, 2/√6)``, ``(0, 0·6, 0·8)``, ``v = (1, 0, -2)``."""
    p = Parser(text, (), what="a vector", hint=VECTOR_HINT)
    p.skip_label()
    vec = p.vector()
    p.expect_end()
    return vec


@remembered
@guarded
def parse_ray(text: str) -> Ray:
    """A ray, written ``(1, 0, 0) + t(1, 0, -2)``, ``P = (1, 0, 0) + t·(1, 0, −2)``,
    ``(1 + t, 0, -2t)``, ``x = 1 + t, y = 0, z = -2t`` or ``origin (1, 0, 0) direction (1, 0, -2)``.
    """
    letter = parameter_of(text)
    if letter:  # (1, 0, 0) + λ(1, 0, −2): the parameter is the notes' t, column for column
        try:
            return _ray(respelled(text, letter))
        except ParseError as err:
            raise ParseError(err.message, text, err.column, err.hint) from None
    other = other_form(text)
    return other if other is not None else _ray(text)


def _ray(text: str) -> Ray:
    p = Parser(text, VARIABLES, words=_ORIGIN + _DIRECTION, what="a ray", hint=RAY_HINT)
    if p.at_word(*_ORIGIN, *_DIRECTION):
        return _ray_keywords(p)
    p.skip_label()
    if p.peek().kind == "name" and p.peek().text in AXES and p.peek(1).kind == "=":
        return _ray_parametric(p)
    tok = p.peek()
    value = p.expression()
    if p.at("="):
        raise p.error(
            "expected a ray, not an equation",
            p.peek(),
            "write a ray as (1, 0, 0) + t(1, 0, -2) or x = 1 + t, y = 0, z = -2t "
            "(an equation such as x + 2y - z = 3 is a plane)",
        )
    _ray_domain(p)
    p.expect_end()
    if not isinstance(value, VecTerm):
        raise p.error("expected a ray, but this is a single number or expression", tok)
    return _ray_from(p, list(value.items), [tok.pos] * 3)


def _ray_parametric(p: Parser) -> Ray:
    coords: dict[int, tuple[sp.Expr | Term, int]] = {}
    for item in p.sequence(lambda: None if _ray_domain(p) else p.equation()):
        eq = item.value
        if eq is None:
            continue
        lhs, rhs = eq.lhs, eq.rhs
        if rhs in (X, Y, Z) and lhs not in (X, Y, Z):
            lhs, rhs = rhs, lhs
        if lhs not in (X, Y, Z) or isinstance(rhs, Vec3):
            raise p.error(
                "expected parametric equations x = …, y = …, z = …",
                item.column,
                "write a ray as x = 1 + t, y = 0, z = -2t",
            )
        axis = (X, Y, Z).index(lhs)
        if axis in coords:
            raise p.error(f"{AXES[axis]} is given twice", item.column)
        terms = eq.terms
        if terms is not None and all(isinstance(v, Term) for v in terms):
            rhs = terms[0] if rhs is eq.lhs else terms[1]  # its polynomial is read, not its tree
        coords[axis] = (rhs, item.column)
    p.expect_end()
    missing = [AXES[i] for i in range(3) if i not in coords]
    if missing:
        raise p.error(
            f"the parametric equations have no {' or '.join(missing)} = …",
            len(p.text.rstrip()),
            "write a ray as x = 1 + t, y = 0, z = -2t",
        )
    return _ray_from(p, [coords[i][0] for i in range(3)], [coords[i][1] for i in range(3)])


def _ray_keywords(p: Parser) -> Ray:
    found: dict[str, Vec3] = {}
    while not p.at_end():
        if _ray_domain(p):
            continue
        kw = p.accept_word(*_ORIGIN, *_DIRECTION)
        if kw is None:
            raise p.error(f"expected 'origin' or 'direction' but found {p.peek()}")
        role = "origin" if kw.text.lower() in _ORIGIN else "direction"
        if role in found:
            raise p.error(f"the ray's {role} is given twice", kw)
        p.accept("=") or p.accept(":")
        found[role] = _constant_vector(p, f"the ray's {role}")
        _skip_separator(p)
    for role in ("origin", "direction"):
        if role not in found:
            raise p.error(
                f"the ray has no {role}",
                len(p.text.rstrip()),
                "write origin (1, 0, 0) direction (1, 0, -2)",
            )
    return Ray(found["origin"], found["direction"])


def _ray_domain(p: Parser) -> bool:
    """Read a trailing ``t ∈ ℝ`` / ``where t in R`` / ``t ≥ 0`` (it does not change the ray)."""
    start = p.i
    if p.at(",") or p.at(";"):
        p.advance()
    p.accept_word("where", "for")
    if not p.at("name", "t") or not (p.peek(1).kind == "rel" or p.at_word_at(1, "in", "∈")):
        p.i = start
        return False
    p.advance()
    relation = p.advance()
    if relation.kind == "rel":
        bound = p.peek()
        if relation.text not in (">=", ">") or bound.kind != "num" or bound.value != 0:
            raise p.error(
                f"raysolve cannot restrict t with 't {p.source(relation)} {bound.text}'",
                relation,
                "leave it out: raysolve solves for every t and says which roots have t ≥ 0",
            )
    elif p.at("("):  # t ∈ [0, 5]: an interval that is not ℝ
        raise p.error(
            f"raysolve cannot restrict t to '{p.text[p.peek().pos :].strip()}'",
            relation,
            "leave it out: raysolve solves for every t and says which roots have t ≥ 0",
        )
    elif not p.at_word("r", "ℝ", "reals"):
        raise p.error(f"expected ℝ after '{relation.text}' but found {p.peek()}")
    p.advance()
    return True


def _ray_from(p: Parser, components: list[sp.Expr | Term], columns: list[int]) -> Ray:
    origin, direction = [], []
    for axis, (value, column) in enumerate(zip(components, columns, strict=True)):
        split = linear_in_t(value) if isinstance(value, Term) and value.flat else None
        if split is not None:  # a + b·t read off the polynomial: what the lines below make
            origin.append(split[0])
            direction.append(split[1])
            continue
        symbols = value.symbols if isinstance(value, Term) else value.free_symbols
        others = symbols - {T}
        if others:
            names = ", ".join(sorted(str(s) for s in others))
            raise p.error(
                f"the ray's {AXES[axis]}-coordinate contains {names}: it may only contain t",
                column,
            )
        poly = of_term(value, (T,))
        if total_degree(poly) > 1:
            expr = value.expr if isinstance(value, Term) else value
            raise p.error(
                f"the ray's {AXES[axis]}-coordinate {expr} is not linear in t",
                column,
                "each coordinate is a + b·t",
            )
        origin.append(coeff(poly, 0))
        direction.append(coeff(poly, 1))
    if all(d == 0 for d in direction) and not any(
        tok.kind == "name" and "t" in tok.text for tok in p.tokens
    ):
        fixed = with_t(p)
        raise p.error(
            "this has no t in it, so it is a point, not a ray",
            0,
            f"put t before the direction: {fixed}" if fixed else RAY_HINT,
        )
    return Ray(Vec3(*origin), Vec3(*direction))


@remembered
@guarded
def parse_plane(text: str) -> Plane:
    """A plane, kept in its written form: ``x + 2y - z - 3 = 0`` → Plane((1, 2, -1), -3, 0);
    also ``point (0, 0, 0) normal (0, 0, 1)`` and the notes' n·P = d (:mod:`.normalform`)."""
    dotted = dot_form(text)
    if dotted is not None:
        return _dotted(text, *dotted)
    p = Parser(text, VARIABLES, what="a plane", hint=PLANE_HINT)
    _skip_colon_label(p)
    if p.at_word("point", "through", "normal"):
        found: dict[str, Vec3] = {}
        while not p.at_end():
            kw = p.accept_word("point", "through", "normal")
            if kw is None:
                raise p.error(f"expected 'point' or 'normal' but found {p.peek()}")
            role = "normal" if kw.text.lower() == "normal" else "point"
            if role in found:
                raise p.error(f"the plane's {role} is given twice", kw)
            p.accept("=") or p.accept(":")
            found[role] = _constant_vector(p, f"the plane's {role}")
            _skip_separator(p)
        for role in ("point", "normal"):
            if role not in found:
                raise p.error(f"the plane has no {role}", len(p.text.rstrip()), PLANE_HINT)
        return Plane.through(found["point"], found["normal"])
    eq = p.equation()
    p.expect_end()
    return plane_from_equation(eq, p)


def _dotted(text: str, normal: tuple[str, int], d: tuple[str, int]) -> Plane:
    """The plane n·P = d from the texts (and columns) of n and d; errors point into ``text``."""
    try:
        return Plane(parse_vector(normal[0]), 0, parse_number(d[0]))
    except ParseError as err:
        column = err.column + (normal[1] if err.text == normal[0] else d[1])
        raise ParseError(err.message, text, column, err.hint) from None


@remembered
@guarded
def parse_box(text: str) -> Box:
    """An axis-aligned box: six planes ``x = 0, x = 5, y = 0, y = 4, z = 0, z = -2`` (any
    order), corners ``(0, 0, -2) to (5, 4, 0)``, or ranges ``0 ≤ x ≤ 5`` / ``x ∈ [0, 5]``."""
    if is_product(text):
        return box_product(text)
    faces = paired_faces(text)  # 'x = 0, 2; y = 0, 2; z = 0, 2': each axis's two faces
    if faces is not None:
        return parse_box(faces)
    p = Parser(text, VARIABLES, what="a box", hint=BOX_HINT)
    _skip_colon_label(p)
    if p.at_word("from", "between", "corners") or p.at("("):
        p.accept_word("from", "between", "corners")
        first = _constant_vector(p, "the box's corner")
        if not (p.accept_word("to", "and") or p.accept(",") or p.accept(";")):
            raise p.error(f"expected 'to' but found {p.peek()}", hint=BOX_HINT)
        second = _constant_vector(p, "the box's corner")
        p.expect_end()
        return Box(first, second)
    if is_range(p):  # a range 0 ≤ x ≤ 5, or x ∈ [0, 5]
        ranges = p.sequence(lambda: box_range(p, _constant_scalar))
        faces = [face for item in ranges for face in item.value]
    else:
        faces = [(*box_face(item.value, p), item.column) for item in p.sequence(p.equation)]
    p.expect_end()
    return box_from_faces(faces, p)


@remembered
@guarded
def parse_sphere(text: str) -> Sphere:
    """A sphere: ``x^2 + y^2 + z^2 = 16.5``, ``(x - 1)^2 + (y + 2)^2 + z^2 = 9``, the expanded
    ``x^2 + y^2 + z^2 - 2x + 4y = 4``, or ``centre (1, -2, 0) radius 3`` / ``… r^2 = 9``."""
    p = Parser(text, VARIABLES, words={"r"}, what="a sphere", hint=SPHERE_HINT)
    _skip_colon_label(p)
    if p.at_word("centre", "center", "radius", "r"):
        return _sphere_keywords(p)
    eq = p.equation()
    p.expect_end()
    return sphere_from_equation(eq, p)


def _sphere_keywords(p: Parser) -> Sphere:
    centre: Vec3 | None = None
    radius: sp.Expr | None = None
    r2: sp.Expr | None = None
    while not p.at_end():
        tok = p.peek()
        if p.accept_word("centre", "center"):
            if centre is not None:
                raise p.error("the sphere's centre is given twice", tok)
            p.accept("=") or p.accept(":")
            centre = _constant_vector(p, "the sphere's centre")
        elif p.accept_word("radius", "r"):
            if radius is not None or r2 is not None:
                raise p.error("the sphere's radius is given twice", tok)
            squared = False
            if p.at("sup"):
                if p.advance().value != 2:
                    raise p.error("expected r or r²", p.previous)
                squared = True
            elif p.at("op", "^") and p.peek(1).kind == "num" and p.peek(1).value == 2:
                p.advance(), p.advance()
                squared = True
            has_equals = bool(p.accept("=") or p.accept(":"))
            if tok.text.lower() == "r" and not has_equals:
                raise p.error(f"expected '=' after r but found {p.peek()}")
            value = _constant_scalar(p, "the sphere's radius")
            if squared:
                r2 = value
            else:
                radius = value
        else:
            raise p.error(f"expected 'centre' or 'radius' but found {p.peek()}")
        _skip_separator(p)
    if centre is None:
        raise p.error("the sphere has no centre", len(p.text.rstrip()), SPHERE_HINT)
    if r2 is not None:
        return Sphere(centre, r2)
    if radius is None:
        raise p.error("the sphere has no radius", len(p.text.rstrip()), SPHERE_HINT)
    return Sphere.with_radius(centre, radius)


def _skip_separator(p: Parser) -> None:
    if p.at(",") or p.at(";"):
        p.check_comma_decimal(p.i)
        p.advance()
    p.accept_word("and")


def _skip_colon_label(p: Parser) -> None:
    """``Π: …`` or ``S: …`` before a plane, box or sphere."""
    tok = p.peek()
    if tok.kind == "name" and tok.text not in VARIABLES and p.peek(1).kind == ":":
        p.i += 2


def _constant_vector(p: Parser, what: str) -> Vec3:
    tok: Token = p.peek()
    value = p.expression()
    if not isinstance(value, VecTerm):
        raise p.error(f"{what} must be a vector such as (1, 0, -2)", tok, VECTOR_HINT)
    _check_constant(list(value.items), p, tok, what)
    return value.vec3()


def _constant_scalar(p: Parser, what: str) -> sp.Expr:
    tok: Token = p.peek()
    value = p.expression()
    if not isinstance(value, Term):
        raise p.error(f"{what} must be a number, not a vector", tok, NUMBER_HINT)
    _check_constant([value], p, tok, what)
    return value.expr


def _check_constant(terms: list[Term], p: Parser, tok: Token, what: str) -> None:
    names = sorted({str(s) for term in terms for s in term.symbols})
    if names:
        raise p.error(f"{what} must be numbers, but it contains {', '.join(names)}", tok)
