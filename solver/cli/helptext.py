"""typer's help renderer, loaded without markdown-it.

``typer.rich_utils`` imports ``rich.markdown`` (and with it markdown-it, about 0.15×
``import sympy``) only to render help written in Markdown, which raysolve never asks for: its
markup mode is "rich". For ``--help`` the renderer is loaded with a stand-in for that module,
whose ``Markdown`` would load the real one if it were ever made (issue 14).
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


def load_help_renderer() -> None:
    """Import ``typer.rich_utils`` with the stand-in, if neither it nor ``rich.markdown`` is
    loaded yet; afterwards ``import rich.markdown`` loads the real module as usual."""
    if "typer.rich_utils" in sys.modules or "rich.markdown" in sys.modules:
        return
    stand_in = types.ModuleType("rich.markdown")
    stand_in.Markdown = _Markdown  # type: ignore[attr-defined]
    sys.modules["rich.markdown"] = stand_in
    try:
        import typer.rich_utils  # noqa: F401
    finally:
        del sys.modules["rich.markdown"]
        import rich

        if getattr(rich, "markdown", None) is stand_in:
            del rich.markdown  # type: ignore[attr-defined]


def wants_help(args: list[str]) -> bool:
    """Whether these arguments show help (``--help`` anywhere, or no arguments at all)."""
    return not args or "--help" in args
