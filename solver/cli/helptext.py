"""typer's help renderer, loaded without markdown-it and without rich's tracebacks.

``typer.rich_utils`` imports ``rich.markdown`` (and with it markdown-it, about 0.15×
``import sympy``) only to render help written in Markdown, which raysolve never asks for: its
markup mode is "rich". It imports ``rich.traceback`` (and with it pygments and ``rich.pretty``,
about half of what ``--help`` did after start-up) only for typer's pretty tracebacks, which
raysolve turns off. For ``--help`` the renderer is loaded with a stand-in for each module, whose
class loads the real one if it is ever used (issues 14 and 24).
"""

from __future__ import annotations

import sys
import types
from typing import Any


class _Markdown:
    """Stands in for ``rich.markdown.Markdown`` in ``typer.rich_utils``; making one makes the
    real one."""

    def __new__(cls, *args: Any, **kwargs: Any) -> Any:
        from rich.markdown import Markdown

        return Markdown(*args, **kwargs)


class _Traceback:
    """Stands in for ``rich.traceback.Traceback`` in ``typer.rich_utils``; making one, or one
    from an exception, makes the real one."""

    def __new__(cls, *args: Any, **kwargs: Any) -> Any:
        from rich.traceback import Traceback

        return Traceback(*args, **kwargs)

    @staticmethod
    def from_exception(*args: Any, **kwargs: Any) -> Any:
        from rich.traceback import Traceback

        return Traceback.from_exception(*args, **kwargs)


_STAND_INS = {"rich.markdown": ("Markdown", _Markdown), "rich.traceback": ("Traceback", _Traceback)}


def load_help_renderer() -> None:
    """Import ``typer.rich_utils`` with the stand-ins for the modules not loaded yet (none if it
    is loaded already); afterwards ``import rich.markdown`` or ``rich.traceback`` loads the real
    module as usual."""
    if "typer.rich_utils" in sys.modules:
        return
    made = {}
    for name, (attr, cls) in _STAND_INS.items():
        if name not in sys.modules:
            made[name] = sys.modules[name] = types.ModuleType(name)
            setattr(made[name], attr, cls)
    try:
        import typer.rich_utils  # noqa: F401
    finally:
        import rich

        for name, stand_in in made.items():
            del sys.modules[name]
            short = name.split(".")[1]
            if getattr(rich, short, None) is stand_in:
                delattr(rich, short)


def wants_help(args: list[str]) -> bool:
    """Whether these arguments show help (``--help`` anywhere, or no arguments at all)."""
    return not args or "--help" in args
