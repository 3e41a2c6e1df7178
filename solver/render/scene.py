"""A scene trace in the terminal (a rich renderable: the tables as tables) and as a JSON object."""

from __future__ import annotations

from collections.abc import Iterator
from functools import partial
from typing import TYPE_CHECKING, Any

import sympy as sp
from rich.console import Console, ConsoleOptions, RenderResult
from rich.table import Table
from rich.text import Text

from ..core.derivation import Derivation, Step
from ..core.working import Listing
from ..errors import shown
from ..printing import fmt, to_sympy_str
from ..words import ascii_text, step_sentence, title
from .prose import Prose
from .terminal import decimal_of, needs_decimal

if TYPE_CHECKING:  # the trace's records only; render does not depend on the tracer
    from ..scene.trace import TraceResult
    from ..scene.tracer import Segment

#: the steps whose listings show as a table, and that table's columns
_TABLES = frozenset({"scene-table", "scene-shadow-ray"})
_HEADS = ("object", "shape", "crossings", "")


class TraceView:
    """Title, then each step's sentence with its maths below; an object table as a table."""

    def __init__(self, derivation: Derivation, plain: bool = False, decimals: bool = True):
        self.derivation = derivation
        self.style = "ascii" if plain else "unicode"
        self.decimals = decimals

    def _show(self, value: Any) -> str:
        return fmt(value, self.style)

    def _sentence(self, text: str) -> str:
        text = shown(text)  # object names come from the scene file
        return ascii_text(text) if self.style == "ascii" else text

    def _line(self, math: Any) -> Text:
        line = Text("    ", no_wrap=True, overflow="ignore")  # maths is never wrapped
        line.append(self._sentence(self._show(math)), style="bold cyan")
        last = getattr(math, "items", [None])[-1] if type(math).__name__ == "Eq" else None
        if self.decimals and last is not None and needs_decimal(last):
            approx = "~" if self.style == "ascii" else "≈"
            line.append(f"   {approx} {decimal_of(last, self.style)}", style="dim")
        return line

    def _table(self, rows: list[Listing]) -> Table:
        table = Table(box=None, padding=(0, 2), show_header=True, header_style="bold")
        for h in _HEADS:
            table.add_column(h)
        for row in rows:
            cells = [self._sentence(self._show(c)) for c in row.items]
            table.add_row(*(cells + [""] * (len(_HEADS) - len(cells))))
        return table

    def items(self) -> Iterator[Any]:
        show = self._show
        yield Prose(self._sentence(title(self.derivation, show)), style="bold underline")
        for step in self.derivation:
            yield Text("")
            yield Prose(self._sentence(step_sentence(step, show)))  # never broken inside maths
            rows = [m for m in step.lines if isinstance(m, Listing)]
            maths = [m for m in step.lines if not isinstance(m, Listing)]
            for math in maths:
                yield self._line(math)
            if rows and step.key in _TABLES:
                yield _Indented(self._table(rows))
            else:
                for math in rows:
                    yield self._line(math)

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        yield from self.items()

    def plain_text(self, width: int = 100) -> str:
        import io

        out = io.StringIO()
        Console(file=out, width=width, no_color=True, highlight=False, _environ={}).print(self)
        return out.getvalue()


class _Indented:
    def __init__(self, inner: Any):
        self.inner = inner

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        from rich.padding import Padding

        yield Padding(self.inner, (0, 0, 0, 4), expand=False)


def _exact(value: Any) -> Any:
    return None if value is None else to_sympy_str(value)


def _float(value: Any) -> Any:
    if value is None:
        return None
    if isinstance(value, tuple | list) or hasattr(value, "x"):
        return [float(sp.N(c, 17)) for c in value]
    return float(sp.N(value, 17))


def _pair(out: dict, name: str, value: Any) -> None:
    out[name] = _exact(tuple(value) if isinstance(value, tuple) else value)
    out[f"{name}_float"] = _float(value)


def segment_json(seg: Segment) -> dict[str, Any]:
    from ..scene.working import verdict

    out: dict[str, Any] = {"index": seg.index, "parent": seg.parent, "bounces": seg.depth}
    _pair(out, "origin", seg.origin)
    _pair(out, "direction", seg.direction)
    _pair(out, "weight", seg.weight)
    out["crossings"] = [
        {
            "object": prim.name,
            "t": [to_sympy_str(c.t) for c in found.items],
            "where": [c.where.value for c in found.items],
            "verdict": verdict(found),
        }
        for prim, found in seg.candidates
    ]
    out["hit"] = seg.hit.name if seg.hit else None
    out["material"] = seg.hit.material.kind if seg.hit else None
    _pair(out, "t", seg.t)
    _pair(out, "point", seg.point)
    _pair(out, "normal", seg.normal)
    out["effect"] = seg.effect
    if seg.shadows:
        out["shadow_rays"] = [
            {
                "light": s.light.name,
                "cast": s.cast,
                "lit": s.cast and s.blocker is None,
                "at_point": s.at_point,
                "blocked_by": s.blocker.name if s.blocker else None,
                "s": _exact(s.s),
                "cos_theta": _exact(s.cos),
                "cos_theta_float": _float(s.cos),
            }
            for s in seg.shadows
        ]
    if seg.fresnel:
        _pair(out, "reflectance", seg.fresnel[0])
        _pair(out, "transmittance", seg.fresnel[1])
    _pair(out, "colour", seg.colour)
    return out


def trace_json(result: TraceResult, steps: bool = True, **extra: Any) -> dict[str, Any]:
    """The path: each segment's origin, direction, hit, point and effect; the effects computed."""
    out: dict[str, Any] = {"kind": "trace", **extra}
    out["segments"] = [segment_json(s) for s in result.segments]
    _pair(out, "colour", result.colour)
    out["effects"] = list(result.effects)
    out["effect_counts"] = result.counts.effects()
    out["intersection_tests"] = result.counts.get("intersection", 0)
    if steps:
        show = partial(fmt, style="ascii")
        out["steps"] = [
            {"key": s.key, "text": step_sentence(s, show), "math": [show(m) for m in s.lines]}
            for s in result.derivation
        ]
    return out


def float_json(result: TraceResult, mode: str, **extra: Any) -> dict[str, Any]:
    """A float or bounded trace: each segment's floats (and, bounded, the bound on its point)."""

    def lst(a):
        if a is None:
            return None
        values = getattr(a, "values", None)
        return [float(x) for x in (values() if callable(values) else a)]

    def num(x):
        return None if x is None else float(getattr(x, "v", x))

    return {
        "kind": "trace",
        "mode": mode,
        **extra,
        "segments": [
            {
                "index": s.index,
                "parent": s.parent,
                "bounces": s.depth,
                "origin_float": lst(s.origin),
                "direction_float": lst(s.direction),
                "weight_float": lst(s.weight),
                "hit": s.hit.name if s.hit else None,
                "t_float": num(s.t),
                "point_float": lst(s.point),
                **({"point_bound": s.point_bound} if s.point_bound is not None else {}),
                "effect": s.effect,
                "colour_float": lst(s.colour),
            }
            for s in result.segments
        ],
        "colour": [str(sp.Float(float(c), 17)) for c in result.colour],
        "colour_float": lst(result.colour),
        "effects": list(result.effects),
        "effect_counts": result.counts.effects(),
        "intersection_tests": result.counts.get("intersection", 0),
        "steps": _float_steps(result, mode),
        "uncertain": [{"segment": i, "decision": w} for i, w in result.uncertain],
    }


def _float_steps(result: TraceResult, mode: str) -> list[dict[str, Any]]:
    """The one step a float or certified trace has: the arithmetic, and (float) each decision
    that was within the rounding."""
    from ..modes import UNCERTAIN

    show = partial(fmt, style="ascii")
    bounds = [s.point_bound for s in result.segments if s.point_bound is not None]
    steps = (
        [Step("mode-float")]
        if mode == "float"
        else [Step("mode-adaptive", {"bound": sp.Float(max(bounds, default=0.0), 17)})]
    )
    steps += [
        Step(f"mode-float-uncertain-{w.split(':')[0]}")
        for w in dict.fromkeys(w for _, w in result.uncertain)
        if w.split(":")[0] in UNCERTAIN
    ]
    return [{"key": s.key, "text": step_sentence(s, show), "math": []} for s in steps]
