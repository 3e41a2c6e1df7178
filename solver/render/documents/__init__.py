"""Worked solutions as documents: Markdown, LaTeX and HTML, laid out by Jinja2 templates.

Every format shows the same Derivation with the same sentences, in the same order, as the
terminal view; the maths is printed by :mod:`solver.printing` (LaTeX for tex and md, MathML for
html). Diagrams come from :mod:`solver.render.plot`, imported only when one is drawn: SVG
in HTML (numpy only), PNG in Markdown (drawn with matplotlib).

    render_document(items, "html")            -> the text of the document
    write_document(text, "out.html", force)   -> writes it atomically (never over a file unasked)
    emit_solution(solution, "md")             -> one solved problem, to stdout text or a file
"""

from __future__ import annotations

import base64
import io
import re
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path
from typing import Any

from jinja2 import Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

from ...core.results import Solution
from ...errors import RaysolveError, xml_safe
from ...fileout import check_outputs, write_all
from ...resources import templates_dir
from .model import ItemView, item_view
from .text import FORMATS, TEXT

__all__ = [
    "FORMATS",
    "DocItem",
    "emit_solution",
    "diagrams_available",
    "document_files",
    "exercise_item",
    "render_document",
    "save_plot",
    "solution_item",
    "write_document",
]

# Markdown figures are PNG data URIs with this alt text; write_document turns them into files.
_MD_FIGURE = re.compile(r"!\[(Diagram[^\]]*)\]\(data:image/png;base64,([A-Za-z0-9+/=]+)\)")


@dataclass(frozen=True)
class DocItem:
    """One worked solution in a document: a heading, the question, the solved problem, and the
    catalogue's errata (``solver.catalogue.Erratum``) and notes. Empty strings are left out.
    ``answer`` is a one-line answer (a sentence template and its values, as a practice key
    gives one), shown after the working."""

    heading: str
    question: str
    solution: Solution
    errata: tuple = ()
    notes: tuple = ()
    id: str | None = None
    answer: tuple[str, dict] | None = None
    working: Any = None  # a checked working (solver.check.working.WorkingCheck), shown in html


def exercise_item(ex: Any) -> DocItem:
    """A catalogue exercise (or a practice problem, which is one too) as a DocItem."""
    return DocItem(
        heading=f"§{ex.section} {ex.title}",
        question=ex.question,
        solution=ex.solve(),
        errata=tuple(ex.errata),
        notes=tuple(ex.notes),
        id=ex.id,
    )


def solution_item(solution: Solution) -> DocItem:
    """A typed-in problem: no heading or question beyond the working's own title."""
    return DocItem(heading="", question="", solution=solution)


class UnknownFormat(RaysolveError):
    pass


def _check_format(fmt: str) -> None:
    if fmt not in FORMATS:
        raise UnknownFormat(f"unknown format {fmt!r}; use one of {', '.join(FORMATS)}")


@cache
def _environment(fmt: str) -> Environment:
    """One Jinja2 environment per format: HTML autoescapes; LaTeX uses << >> and <% %> so that
    TeX's own braces never need escaping."""
    options: dict[str, Any] = {
        "loader": FileSystemLoader(str(templates_dir())),
        "undefined": StrictUndefined,
        "trim_blocks": True,
        "lstrip_blocks": True,
        "keep_trailing_newline": True,
        "autoescape": fmt == "html",
    }
    if fmt == "tex":
        options |= {
            "block_start_string": "<%",
            "block_end_string": "%>",
            "variable_start_string": "<<",
            "variable_end_string": ">>",
            "comment_start_string": "<#",
            "comment_end_string": "#>",
        }
    return Environment(**options)


def _figure(solution: Solution, fmt: str) -> dict[str, str] | None:
    """The diagram for one solution as the format embeds it, or None where there is none."""
    if fmt == "tex" or not diagrams_available(fmt):
        return None
    from .. import plot  # only when a picture is asked for (matplotlib only for a PNG)

    if not plot.can_plot(solution):
        return None
    if fmt == "html":
        return {"svg": Markup(plot.solution_svg(solution, titled=False))}
    png = plot.solution_png(solution, titled=False)
    return {"png": base64.b64encode(png).decode("ascii")}


def _views(items: list[DocItem], fmt: str, diagrams: bool, done=None) -> list[ItemView]:
    views = []
    for i, item in enumerate(items):
        views.append(item_view(item, fmt, i, _figure(item.solution, fmt) if diagrams else None))
        if done is not None:  # a progress bar: a diagram takes a second or two
            done(i + 1)
    return _unique_ids(views) if fmt == "html" else views


_SVG_ID = re.compile(r'<title id="(rs[0-9a-f]+)-title">')


def _unique_ids(views: list[ItemView]) -> list[ItemView]:
    """No two HTML ids alike in one page: an exercise given twice (or two with the same
    picture) gets ``plane-example-2`` and its picture's ids ``rs1a2b3c4d-2-title``."""
    used: set[str] = set()

    def fresh(ident: str) -> str:
        new, n = ident, 1
        while new in used:
            n += 1
            new = f"{ident}-{n}"
        used.add(new)
        return new

    out = []
    for view in views:
        figure = view.figure
        svg = (figure or {}).get("svg")
        m = _SVG_ID.search(svg or "")
        if m and (new := fresh(m[1])) != m[1]:
            figure = {**figure, "svg": Markup(svg.replace(f"{m[1]}-", f"{new}-"))}
        out.append(replace(view, anchor=fresh(view.anchor), figure=figure))
    return out


def _css() -> str:
    return (templates_dir() / "solution.css").read_text(encoding="utf-8")


def render_document(
    items, fmt: str, *, diagrams: bool = True, title: str | None = None, done=None
) -> str:
    """The worked solutions of ``items`` (DocItems) as one document in ``fmt`` (md, tex, html).

    In Markdown a diagram is a PNG data URI; :func:`write_document` turns those into PNG files
    beside the document, which is what GitHub renders. ``done(n)`` is called as each solution is
    laid out (for a progress bar).
    """
    return _render(list(items), fmt, diagrams=diagrams, title=title, standalone=True, done=done)


def _render(
    items: list[DocItem],
    fmt: str,
    *,
    diagrams: bool,
    title: str | None,
    standalone: bool,
    done=None,
) -> str:
    _check_format(fmt)
    template = _environment(fmt).get_template(f"solution.{fmt}.j2")
    doc_title = title if title is not None else _default_title(items)
    text = template.render(
        title=TEXT[fmt](doc_title),
        page_title=TEXT[fmt](doc_title or _page_title(items)),
        items=_views(items, fmt, diagrams, done),
        css=Markup(_css()) if fmt == "html" else "",
        standalone=standalone,
    )
    return xml_safe(text)  # no character XML 1.0 forbids, no terminal escape, in any format


def _default_title(items: list[DocItem]) -> str:
    """No title over a single solution (its heading says it); "Worked solutions" over several."""
    return "" if len(items) == 1 else "Worked solutions"


def _page_title(items: list[DocItem]) -> str:
    """The HTML <title>: the one item's heading, or its problem in words."""
    if len(items) == 1 and items[0].heading:
        return items[0].heading
    return "Worked solution" if len(items) == 1 else "Worked solutions"


def fragment(solution: Solution, fmt: str, diagrams: bool = False) -> str:
    """One solution as a piece of a page (a notebook cell's output): HTML without <html>,
    its CSS scoped to the piece; LaTeX without preamble; Markdown as it is."""
    return _render([solution_item(solution)], fmt, diagrams=diagrams, title="", standalone=False)


def _figure_files(text: str, path: Path) -> tuple[str, list[tuple[Path, bytes]]]:
    """Markdown's embedded PNGs as files beside it (name-figN.png), the links made relative."""
    files: list[tuple[Path, bytes]] = []

    def to_file(m: re.Match) -> str:
        target = path.with_name(f"{path.stem}-fig{len(files) + 1}.png")
        files.append((target, base64.b64decode(m[2])))
        return f"![{m[1]}]({target.name})"

    return _MD_FIGURE.sub(to_file, text), files


def document_files(text_or_bytes: str | bytes, path, force: bool = False) -> list[tuple]:
    """The files a document is written as: itself, then (Markdown) its diagrams, each checked
    like the document (:func:`~solver.fileout.check_outputs`), a diagram's message naming
    the document it belongs to, since the user never named it."""
    target = Path(path)
    files: list[tuple[Path, bytes]] = []
    data = text_or_bytes
    if isinstance(data, str) and target.suffix.lower() in (".md", ".markdown"):
        data, files = _figure_files(data, target)
    check_outputs(target, force=force)
    check_outputs(*(f for f, _ in files), force=force, of=target)
    return [(target, data), *files]


def write_document(text_or_bytes: str | bytes, path, force: bool = False) -> Path:
    """Write a document (or a picture) atomically; an existing file only with ``force``.

    A Markdown document's diagrams are written beside it as ``NAME-figN.png`` and linked by
    relative path, which GitHub, Jupyter and Obsidian all render. The document and its figures
    are written as one (:func:`~solver.fileout.write_all`): an interrupted run leaves none of
    them, so nothing stops the next.
    """
    return write_all(document_files(text_or_bytes, path, force), force=force)[0]


def emit_solution(
    solution: Solution,
    fmt: str,
    output=None,
    force: bool = False,
    diagrams: bool = True,
) -> str | None:
    """One solved problem as a document: the text when ``output`` is None, else written there."""
    text = render_document([solution_item(solution)], fmt, diagrams=diagrams)
    if output is None:
        return text
    write_document(text, output, force)
    return None


def save_plot(solution: Solution, path, force: bool = False) -> Path:
    """``--plot FILE.png|FILE.svg``: the diagram, its format from the suffix, written atomically
    (an existing file only with ``force``)."""
    target = Path(path)
    kind = target.suffix.lower().lstrip(".")
    if kind not in ("png", "svg"):
        raise RaysolveError(f"--plot needs a .png or .svg file name, not {target.name!r}")
    from .. import plot  # only when a picture is asked for (matplotlib only for a PNG)

    if not plot.can_plot(solution):
        raise RaysolveError(f"there is no picture for a {solution.kind} problem")
    buf = io.BytesIO()
    plot.plot_solution(solution, buf, kind)
    return write_document(buf.getvalue(), target, force)


def diagrams_available(fmt: str = "md") -> bool:
    """True when a ``fmt`` document can have its diagrams: always in HTML (SVG, written by
    raysolve itself); in Markdown (PNG) when matplotlib is installed (``raysolve[plot]``)."""
    import importlib.util

    if fmt == "html":
        return True
    return importlib.util.find_spec("matplotlib") is not None
