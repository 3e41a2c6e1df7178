"""The one kind of console raysolve prints on (issue 26), apart from :mod:`solver.cli.streams`
so that rich is imported only when something is printed through a console (issue 24)."""

from __future__ import annotations

from typing import Any

from rich.console import Console
from rich.segment import Segment

from ..errors import shown
from .terminal import FALLBACK_HEIGHT, FALLBACK_WIDTH, _size


class SafeConsole(Console):
    """A rich console that never interprets markup and never sends a control character it did
    not make itself: every piece of text is passed through :func:`~solver.errors.shown` as it
    is written, so an escape sequence or bidi override from a file is shown as ``\\x1b`` or
    ``\\u202e`` however it got into the output. Its width is sane whatever COLUMNS says."""

    def __init__(self, **kwargs: Any) -> None:
        kwargs.setdefault("markup", False)
        kwargs.setdefault("highlight", False)
        kwargs.setdefault("emoji", False)
        if "width" not in kwargs:
            kwargs["width"] = _size("COLUMNS", FALLBACK_WIDTH)
        if "height" not in kwargs:
            kwargs["height"] = _size("LINES", FALLBACK_HEIGHT)
        super().__init__(**kwargs)

    def _render_buffer(self, buffer: Any) -> str:
        return super()._render_buffer(
            seg if seg.control else Segment(shown(seg.text, "\n"), seg.style) for seg in buffer
        )
