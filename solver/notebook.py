"""Jupyter shows a :class:`~solver.core.results.Solution` as its worked solution.

The methods are attached here, outside the core, so that ``solver.core`` imports sympy alone;
the renderer is imported only when a notebook asks for a picture of a solution.
"""

from __future__ import annotations

from .core.results import Solution


def _markdown(self: Solution) -> str:
    from .render.documents import fragment

    return fragment(self, "md")


def _latex(self: Solution) -> str:
    from .render.documents import fragment

    return fragment(self, "tex")


def _html(self: Solution) -> str:
    from .render.documents import fragment

    return fragment(self, "html", diagrams=True)


Solution._repr_markdown_ = _markdown  # type: ignore[attr-defined]
Solution._repr_latex_ = _latex  # type: ignore[attr-defined]
Solution._repr_html_ = _html  # type: ignore[attr-defined]
