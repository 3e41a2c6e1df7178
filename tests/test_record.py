"""``solver.record.frozen`` behaves as ``@dataclass(frozen=True)``: each class below is made
both ways from the same body, and every observable behaviour is compared."""

from __future__ import annotations

import copy
import dataclasses
import pickle
import sys
from dataclasses import FrozenInstanceError, dataclass, field
from typing import Any

import pytest

from solver.record import frozen


def _bodies() -> dict[str, Any]:
    """name → a function making the class body (fresh each time, so both decorators get one)."""

    def point():
        class Point:
            """A point."""

            x: int
            y: int
            label: str = "p"

            @property
            def total(self) -> int:
                return self.x + self.y

        return Point

    def checked():
        class Checked:
            """Normalises its value after __init__, as Vec3 does."""

            value: Any
            seen: list = field(default_factory=list, compare=False, repr=False)

            def __post_init__(self) -> None:
                object.__setattr__(self, "value", abs(self.value))

        return Checked

    def empty():
        class Empty:
            """No fields at all."""

        return Empty

    def hidden():
        class Hidden:
            """A field out of __init__ and one out of the hash."""

            a: int
            b: int = field(default=3, hash=False)
            c: int = field(default=7, init=False)

        return Hidden

    def own():
        class Own:
            """Its own __repr__ and __eq__ (kept), so the fields' hash is still added."""

            a: int

            def __repr__(self) -> str:
                return "own"

            def __eq__(self, other: object) -> bool:
                return isinstance(other, Own)

        return Own

    def wide():
        class Wide:
            """Four fields (the quick __init__ past three), checked after __init__."""

            a: int
            b: int
            c: int
            d: int

            def __post_init__(self) -> None:
                object.__setattr__(self, "d", self.a + self.b + self.c + self.d)

        return Wide

    return {
        "point": point,
        "checked": checked,
        "empty": empty,
        "hidden": hidden,
        "own": own,
        "wide": wide,
    }


BODIES = _bodies()
ARGS = {  # every field given in order (the quick __init__ of 1, 2, 3 and 4 fields) and not
    "point": [
        ((1, 2), {}),
        ((1, 2, "r"), {}),
        ((1,), {"y": 5}),
        ((), {"x": 0, "y": 0, "label": "q"}),
    ],
    "checked": [((-4,), {}), ((-4, [1]), {}), ((), {"value": -2})],
    "empty": [((), {})],
    "hidden": [((1,), {}), ((1, 2), {})],
    "own": [((1,), {})],
    "wide": [((1, 2, 3, 4), {}), ((1, 2, 3), {"d": 0})],
}
BAD_CALLS = {
    "point": [((), {}), ((1,), {}), ((1, 2, 3, 4), {}), ((1, 2), {"x": 1}), ((1, 2), {"z": 1})],
    "checked": [((), {}), ((1, 2), {}), ((), {"nope": 1})],
    "empty": [((1,), {})],
    "hidden": [((1, 2, 3), {}), ((), {"c": 1})],
    "own": [((), {}), ((1, 2), {})],
    "wide": [((1, 2, 3), {}), ((1, 2, 3, 4, 5), {}), ((1, 2, 3, 4), {"a": 1})],
}


def _pair(name: str) -> tuple[type, type]:
    made = frozen(BODIES[name]())
    reference = dataclass(frozen=True)(BODIES[name]())
    return made, reference


def _outcome(cls: type, args: tuple, kwargs: dict) -> tuple[str, str]:
    try:
        return "ok", repr(cls(*args, **kwargs))
    except Exception as err:  # noqa: BLE001 - the error itself is what is compared
        return type(err).__name__, str(err)


@pytest.mark.parametrize("name", sorted(BODIES))
def test_values_repr_eq_hash_as_dataclass(name: str) -> None:
    made, ref = _pair(name)
    for args, kwargs in ARGS[name]:
        a, b = made(*args, **kwargs), ref(*args, **kwargs)
        assert repr(a) == repr(b)
        assert dataclasses.astuple(a) == dataclasses.astuple(b)
        assert dataclasses.asdict(a) == dataclasses.asdict(b)
        assert hash(a) == hash(b)
        assert (a == made(*args, **kwargs)) == (b == ref(*args, **kwargs))
        assert (a == b) == (b == a)  # different classes: NotImplemented both ways
        assert (a != object()) is True
        assert vars(a) == vars(b)


@pytest.mark.parametrize("name", sorted(BODIES))
def test_class_surface_as_dataclass(name: str) -> None:
    made, ref = _pair(name)
    assert dataclasses.is_dataclass(made)
    keys = ("name", "default", "init", "repr", "compare", "hash")
    assert [tuple(getattr(f, k) for k in keys) for f in dataclasses.fields(made)] == [
        tuple(getattr(f, k) for k in keys) for f in dataclasses.fields(ref)
    ]
    assert made.__match_args__ == ref.__match_args__
    assert made.__doc__ == ref.__doc__
    assert (made.__hash__ is None) == (ref.__hash__ is None)


@pytest.mark.parametrize("name", sorted(BODIES))
def test_bad_calls_fail_as_dataclass(name: str) -> None:
    made, ref = _pair(name)
    for args, kwargs in BAD_CALLS[name]:
        assert _outcome(made, args, kwargs) == _outcome(ref, args, kwargs)


def test_frozen_errors_and_replace() -> None:
    made, ref = _pair("point")
    a, b = made(1, 2), ref(1, 2)
    for thing in (a, b):
        with pytest.raises(FrozenInstanceError, match="cannot assign to field 'x'"):
            thing.x = 3
        with pytest.raises(FrozenInstanceError, match="cannot assign to field 'other'"):
            thing.other = 3
        with pytest.raises(FrozenInstanceError, match="cannot delete field 'y'"):
            del thing.y
    assert repr(dataclasses.replace(a, y=9)) == repr(dataclasses.replace(b, y=9))
    assert dataclasses.replace(a, y=9).total == 10
    with pytest.raises(TypeError, match="unexpected keyword argument 'q'"):
        dataclasses.replace(a, q=1)
    assert copy.deepcopy(a) == a and copy.copy(a) == a


def test_subclass_without_dataclass_may_add_attributes() -> None:
    made, ref = _pair("point")

    class Sub(made):  # type: ignore[misc, valid-type]
        pass

    class RefSub(ref):  # type: ignore[misc, valid-type]
        pass

    for cls in (Sub, RefSub):
        thing = cls(1, 2)
        thing.extra = 5  # not a field, not the record's own class: allowed, as dataclass allows
        assert thing.extra == 5
        with pytest.raises(FrozenInstanceError):
            thing.x = 0
    assert repr(Sub(1, 2)) == repr(RefSub(1, 2)).replace("RefSub", "Sub")
    assert Sub(1, 2) != made(1, 2)  # another class: not equal, as dataclass's


def test_pickles() -> None:
    module = sys.modules[__name__]
    made = frozen(BODIES["point"]())
    made.__qualname__ = made.__name__ = "_Pickled"
    module._Pickled = made  # type: ignore[attr-defined]
    try:
        thing = made(3, 4, "z")
        assert pickle.loads(pickle.dumps(thing)) == thing
    finally:
        del module._Pickled  # type: ignore[attr-defined]


def test_refuses_what_dataclass_refuses() -> None:
    with pytest.raises(TypeError, match="non-default argument 'b' follows default argument"):

        @frozen
        class Wrong:
            a: int = 1
            b: int

    with pytest.raises(TypeError, match="cannot overwrite attribute __setattr__"):

        @frozen
        class Mutable:
            a: int

            def __setattr__(self, name: str, value: object) -> None:
                pass


def test_the_core_records_are_frozen_dataclasses() -> None:
    """The records of a solve are made this way and still read as dataclasses (printing walks
    their fields with ``dataclasses.fields``)."""
    from solver.core.results import Hit
    from solver.core.vector import Vec3
    from solver.core.working import Eq, Sym

    v = Vec3(1, 2, 3)
    assert repr(Sym("t")) == "Sym(name='t', vector=False)"
    assert [f.name for f in dataclasses.fields(Eq)] == ["items"]
    assert Hit(1, v) == Hit(1, Vec3(1, 2, 3)) and hash(Hit(1, v)) == hash(Hit(1, Vec3(1, 2, 3)))
    with pytest.raises(FrozenInstanceError):
        v.x = 0  # type: ignore[misc]
    assert type(v.x).__name__ == "One" or v.x == 1  # exact(): __post_init__ ran
