"""An object's shape from its value in a scene file: any kind of the registry written as the
solving commands take it (a string), a triangle's three corners as a list, or a cylinder as a
table with its axis and radius."""

from __future__ import annotations

from typing import Any

from ..core.exact import sign
from ..core.shapes import Cylinder, Triangle
from ..parse import parse_vector
from ..registry import kind as kind_of
from .reader import _make, _Reader

_CYL_HINT = (
    'a cylinder is an equation in two of x, y, z such as "x^2 + z^2 = 1" (infinite), or a table '
    '{ from = "(0, 0, 0)", to = "(0, 2, 0)", radius = "1" } (capped)'
)


def _shape(r: _Reader, kind: str, value: Any, i: int):
    where = ("object", i, kind)
    k = kind_of(kind)
    form = FORMS.get(k.scene) if k.scene else None  # its registry line names its own form
    if form is not None and isinstance(value, form[0]):
        return form[1](r, value, where)
    if not isinstance(value, str):
        raise r.fail(f'the {kind} is written as a string such as "{k.example}"', *where)
    return r.parsed(k.read, value, f"the {kind}", *where)


def triangle_corners(r: _Reader, value: list, where: tuple) -> Triangle:
    """A triangle as its three corners: ["(0, 0, 0)", "(1, 0, 0)", "(0, 1, 0)"]."""
    if len(value) != 3:
        raise r.fail('a triangle is three corners: ["(0, 0, 0)", "(1, 0, 0)", "(0, 1, 0)"]', *where)
    corners = [r.parsed(parse_vector, v, "a corner", *where) for v in value]
    return _make(r, Triangle, corners, where)


def cylinder_table(r: _Reader, value: dict, where: tuple) -> Cylinder:
    unknown = set(value) - {"from", "to", "through", "axis", "radius", "r2", "capped"}
    if unknown:
        raise r.fail(f"the cylinder has no setting {sorted(unknown)[0]!r}; {_CYL_HINT}", *where)
    if ("radius" in value) == ("r2" in value):
        raise r.fail("give the cylinder's radius (or r2), once", *where)
    r2 = (
        r.number(value.get("r2"), "r2", *where)
        if "r2" in value
        else r.number(value["radius"], "the radius", *where) ** 2
    )
    if "radius" in value and sign(r.number(value["radius"], "the radius", *where)) <= 0:
        raise r.fail("the cylinder's radius must be positive", *where)
    if "from" in value and "to" in value:
        a = r.parsed(parse_vector, value["from"], "from", *where)
        b = r.parsed(parse_vector, value["to"], "to", *where)
        capped = value.get("capped", True)
        return _make(r, Cylinder, [a, b - a, r2, bool(capped)], where)
    if "through" in value and "axis" in value:
        a = r.parsed(parse_vector, value["through"], "through", *where)
        u = r.parsed(parse_vector, value["axis"], "axis", *where)
        return _make(r, Cylinder, [a, u, r2, False], where)
    raise r.fail(_CYL_HINT, *where)


#: the forms of a shape in a scene file other than the string the solving commands take, by
#: the name a registry line gives (``Kind.scene``): (the value's type, its reader)
FORMS = {"corners": (list, triangle_corners), "table": (dict, cylinder_table)}
