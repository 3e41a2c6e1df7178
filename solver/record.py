"""``@frozen``: a frozen dataclass whose methods are written once, here, not compiled per class.

``@dataclass(frozen=True)`` writes the source of six methods for each class (``__init__``,
``__repr__``, ``__eq__``, ``__hash__``, ``__setattr__``, ``__delattr__``) and compiles it at
every start: about 0.5 ms a class, some 30 ms of a solving command's start for the 55 it makes
(issue 24). :func:`frozen` makes the same dataclass — the same fields, ``dataclasses.fields``,
``replace``, ``asdict``, ``__match_args__`` — and gives it methods that read the fields instead:
the same values, the same equality and hash (the fields' tuple), the same repr, the same
``FrozenInstanceError``, ``__post_init__`` called as the generated ``__init__`` calls it. It
takes a class decorated as ``@dataclass(frozen=True)`` would be, with no other options, and no
``InitVar`` or keyword-only fields; a dataclass may not subclass one (dataclasses would take it
for a mutable one: ``__dataclass_params__.frozen`` is False, the class's own methods freeze it).
``tests/test_record.py`` holds each method to the generated one's behaviour.
"""

from __future__ import annotations

import reprlib
from collections.abc import Callable
from dataclasses import MISSING, FrozenInstanceError, dataclass, fields
from operator import attrgetter
from typing import Any, TypeVar

__all__ = ["frozen"]

T = TypeVar("T", bound=type)

_set = object.__setattr__


class _Spec:
    """What a record's methods need of its class, worked out once at decoration."""

    __slots__ = (
        "cls",
        "compared",
        "defaults",
        "direct",
        "every",
        "hashed",
        "names",
        "post",
        "shown",
        "unset",
    )

    def __init__(self, cls: type) -> None:
        every = fields(cls)
        self.cls = cls
        self.every = frozenset(f.name for f in every)
        self.names = tuple(f.name for f in every if f.init)  # the __init__ parameters, in order
        #: name → (default, factory) of each parameter that has one
        self.defaults = {
            f.name: (f.default, f.default_factory)
            for f in every
            if f.init and (f.default is not MISSING or f.default_factory is not MISSING)
        }
        #: the fields __init__ sets without a parameter (init=False, a factory): (name, factory)
        self.unset = tuple(
            (f.name, f.default_factory)
            for f in every
            if not f.init and f.default_factory is not MISSING
        )
        #: the tuples equality and the hash compare, as the generated methods build them
        self.compared = _key(tuple(f.name for f in every if f.compare))
        self.hashed = _key(
            tuple(f.name for f in every if (f.compare if f.hash is None else f.hash))
        )
        #: __init__ may fill the instance's __dict__ at once: no field is a class's descriptor
        self.direct = not any(
            hasattr(type(getattr(cls, name, None)), "__set__") for name in self.names
        ) and not any("__slots__" in vars(c) for c in cls.__mro__[:-1])
        self.shown = tuple(f.name for f in every if f.repr)
        self.post = hasattr(cls, "__post_init__")
        defaulted = False
        for name in self.names:  # as the generated __init__'s own check at decoration
            if name in self.defaults:
                defaulted = True
            elif defaulted:
                raise TypeError(f"non-default argument {name!r} follows default argument")


def _key(names: tuple[str, ...]) -> Callable[[Any], tuple]:
    """The tuple of these attributes of an object (attrgetter's own for two or more)."""
    if len(names) > 1:
        return attrgetter(*names)
    if names:
        one = attrgetter(names[0])
        return lambda obj: (one(obj),)
    return lambda obj: ()


def _value(default: Any, factory: Any) -> Any:
    return default if factory is MISSING else factory()


def _listed(names: list[str]) -> str:
    """'a', 'a' and 'b', 'a', 'b', and 'c': as Python lists missing arguments."""
    quoted = [repr(n) for n in names]
    if len(quoted) < 3:
        return " and ".join(quoted)
    return ", ".join(quoted[:-1]) + ", and " + quoted[-1]


def _bad_call(self: Any, spec: _Spec, args: tuple, kwargs: dict) -> dict[str, Any]:
    """The arguments of a call that does not give every field in order, by name; the
    TypeError Python gives a generated ``__init__`` when they do not fit."""
    where = f"{type(self).__qualname__}.__init__()"
    names = spec.names
    if len(args) > len(names):
        least = len(names) - len(spec.defaults) + 1
        takes = f"from {least} to {len(names) + 1}" if least <= len(names) else str(least)
        plural = "s" if len(names) + 1 > 1 else ""
        raise TypeError(
            f"{where} takes {takes} positional argument{plural} but {len(args) + 1} were given"
        )
    given = dict(zip(names, args, strict=False))
    for name, value in kwargs.items():
        if name not in names:
            raise TypeError(f"{where} got an unexpected keyword argument {name!r}")
        if name in given:
            raise TypeError(f"{where} got multiple values for argument {name!r}")
        given[name] = value
    missing = [n for n in names if n not in given and n not in spec.defaults]
    if missing:
        plural = "s" if len(missing) > 1 else ""
        raise TypeError(
            f"{where} missing {len(missing)} required positional argument{plural}: "
            f"{_listed(missing)}"
        )
    return given


def _slow_init(self: Any, spec: _Spec, args: tuple, kwargs: dict) -> None:
    """Any call but every field in order: defaults, keywords, factories, ``__post_init__``."""
    if len(args) == len(spec.names) and not kwargs:
        for name, value in zip(spec.names, args, strict=True):
            _set(self, name, value)
    else:
        given = _bad_call(self, spec, args, kwargs)
        for name in spec.names:
            _set(self, name, given[name] if name in given else _value(*spec.defaults[name]))
    for name, factory in spec.unset:  # a plain default stays the class's, as dataclass leaves it
        _set(self, name, factory())
    if spec.post:
        self.__post_init__()


def _initializer(spec: _Spec) -> Callable[..., None]:
    """The class's ``__init__``: a closure over its field names, made at decoration (not
    compiled). The common call — every field, in order, into the instance's ``__dict__`` at once
    — stores each value under its name (for one to three fields one item assignment each, half
    the time of ``dict.update`` over a ``zip``); every other call goes through
    :func:`_slow_init`."""
    names, count, post = spec.names, len(spec.names), spec.post
    if not (spec.direct and not spec.unset):
        return lambda self, *args, **kwargs: _slow_init(self, type(self).__record__, args, kwargs)
    if count == 1:
        (a,) = names

        def __init__(self: Any, *args: Any, **kwargs: Any) -> None:
            if len(args) == 1 and not kwargs:  # what object.__setattr__ of each would do
                self.__dict__[a] = args[0]
                if post:
                    self.__post_init__()
            else:
                _slow_init(self, type(self).__record__, args, kwargs)

    elif count == 2:
        a, b = names

        def __init__(self: Any, *args: Any, **kwargs: Any) -> None:
            if len(args) == 2 and not kwargs:
                d = self.__dict__
                d[a], d[b] = args
                if post:
                    self.__post_init__()
            else:
                _slow_init(self, type(self).__record__, args, kwargs)

    elif count == 3:
        a, b, c = names

        def __init__(self: Any, *args: Any, **kwargs: Any) -> None:
            if len(args) == 3 and not kwargs:
                d = self.__dict__
                d[a], d[b], d[c] = args
                if post:
                    self.__post_init__()
            else:
                _slow_init(self, type(self).__record__, args, kwargs)

    else:

        def __init__(self: Any, *args: Any, **kwargs: Any) -> None:
            if len(args) == count and not kwargs:
                # the lengths are equal; zip's keyword would cost a third of the call
                self.__dict__.update(zip(names, args))  # noqa: B905
                if post:
                    self.__post_init__()
            else:
                _slow_init(self, type(self).__record__, args, kwargs)

    return __init__


@reprlib.recursive_repr()
def _repr(self: Any) -> str:
    spec: _Spec = type(self).__record__
    shown = ", ".join(f"{name}={getattr(self, name)!r}" for name in spec.shown)
    return f"{type(self).__qualname__}({shown})"


def _eq(self: Any, other: Any) -> Any:
    if other.__class__ is self.__class__:
        key = type(self).__record__.compared
        return key(self) == key(other)
    return NotImplemented


def _hash(self: Any) -> int:
    return hash(type(self).__record__.hashed(self))


def _setattr(self: Any, name: str, value: Any) -> None:
    spec: _Spec = type(self).__record__
    if type(self) is spec.cls or name in spec.every:
        raise FrozenInstanceError(f"cannot assign to field {name!r}")
    super(spec.cls, self).__setattr__(name, value)


def _delattr(self: Any, name: str) -> None:
    spec: _Spec = type(self).__record__
    if type(self) is spec.cls or name in spec.every:
        raise FrozenInstanceError(f"cannot delete field {name!r}")
    super(spec.cls, self).__delattr__(name)


_METHODS = {
    "__repr__": _repr,
    "__eq__": _eq,
    "__setattr__": _setattr,
    "__delattr__": _delattr,
}


def frozen(cls: T) -> T:
    """``@dataclass(frozen=True)``, without compiling its methods (see the module)."""
    own = cls.__dict__
    if "__setattr__" in own or "__delattr__" in own:
        raise TypeError(f"cannot overwrite attribute __setattr__ in class {cls.__name__}")
    for name, method in _METHODS.items():
        if name not in own:
            setattr(cls, name, method)
    # __hash__ as dataclass sets it for eq and frozen: the fields', unless the class has its own
    # (a __hash__ of None that Python set because the class wrote __eq__ is not its own)
    class_hash = own.get("__hash__", MISSING)
    if class_hash is MISSING or (class_hash is None and "__eq__" in own):
        cls.__hash__ = _hash  # type: ignore[assignment]
    cls = dataclass(cls, init=False, repr=False, eq=False)
    spec = cls.__record__ = _Spec(cls)  # type: ignore[attr-defined]
    if "__init__" not in own:
        cls.__init__ = _initializer(spec)  # type: ignore[misc]
    return cls


class once:  # noqa: N801 - a decorator, named as functools.cached_property is
    """functools.cached_property without its lock (Python 3.11 takes one at every first read,
    and a class's batch makes a verdict per answer): the value, worked out at the first read,
    is put in the instance's ``__dict__``, where every later read finds it."""

    def __init__(self, func: Any) -> None:
        self.func, self.__doc__, self.name = func, func.__doc__, func.__name__

    def __get__(self, obj: Any, owner: Any = None) -> Any:
        if obj is None:
            return self
        value = obj.__dict__[self.name] = self.func(obj)
        return value
