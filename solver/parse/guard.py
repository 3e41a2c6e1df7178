"""The parser's entry points' wrappers: sympy's factorisation bug made a LimitError, and each
distinct text parsed once (a bounded cache)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from functools import lru_cache, wraps
from typing import Any, NoReturn, ParamSpec, TypeVar

from ..errors import LimitError, RaysolveError

_P = ParamSpec("_P")
_R = TypeVar("_R")


@contextmanager
def sympy_guard() -> Iterator[None]:
    """Turn sympy 1.14's factorisation bug (sympy#28621, some integers of 19+ digits under √)
    into a LimitError instead of a bare ValueError."""
    try:
        yield
    except ValueError as err:
        _reraised(err)


def sympy_bug(err: ValueError) -> LimitError | None:
    """The LimitError :func:`sympy_guard` makes of ``err`` (None: not sympy's bug)."""
    if isinstance(err, RaysolveError) or "is not a prime factor of" not in str(err):
        return None
    return LimitError(
        "sympy cannot take the square root of a number this large (a known sympy bug): "
        "use smaller numbers"
    )


def _reraised(err: ValueError) -> NoReturn:
    """``err`` raised again: as a LimitError if it is sympy's bug, else as it was (a
    RaysolveError, itself a ValueError, among them)."""
    limit = sympy_bug(err)
    if limit is None:
        raise err
    raise limit from err


def guarded(func: Callable[_P, _R]) -> Callable[_P, _R]:
    """Run ``func`` inside :func:`sympy_guard`."""

    @wraps(func)
    def wrapper(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        try:  # what sympy_guard() does, without a context manager made per call
            return func(*args, **kwargs)
        except ValueError as err:
            _reraised(err)

    return wrapper


PARSE_CACHE_SIZE = 2048  # distinct texts remembered by each entry point


def remembered(func: Callable[..., _R]) -> Callable[..., _R]:
    """Parse each distinct text once: the result for the same arguments comes from a cache.

    Parsing is pure and what it returns is immutable (sympy values, frozen entities, tuples),
    so a checker marking a class's answers, a batch of problems or a REPL asking again pays
    for the parse once. A text that fails raises every time (exceptions are not cached).
    ``variables`` (any iterable) is made a tuple, so that it can be a key.
    """
    cached = lru_cache(maxsize=PARSE_CACHE_SIZE)(func)

    @wraps(func)
    def wrapper(text: str, *args: Any, **kwargs: Any) -> _R:
        if kwargs and "variables" in kwargs:
            kwargs["variables"] = tuple(kwargs["variables"])
        if args:  # most calls give the text alone
            args = tuple(tuple(a) if not isinstance(a, str) else a for a in args)
        try:
            return cached(text, *args, **kwargs)
        except TypeError as err:  # an unhashable argument: parse it without the cache
            if "unhashable" not in str(err):
                raise
            return func(text, *args, **kwargs)

    wrapper.cache_info = cached.cache_info  # type: ignore[attr-defined]
    wrapper.cache_clear = cached.cache_clear  # type: ignore[attr-defined]
    return wrapper
