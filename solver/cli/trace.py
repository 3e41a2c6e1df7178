"""``raysolve trace SCENE`` and ``raysolve render SCENE -o image.png``: parse, call, print."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated

import typer

from ..errors import RaysolveError, shown
from .common import JsonOpt, PlainOpt, console, err_console, friendly, print_json
from .lean import imported_then_frozen
from .options import Mode
from .streams import print_wrapped

TRACE_EXAMPLE = (
    "Examples: raysolve trace glass-slab (a shipped scene, by name) ; "
    "raysolve trace my-scene.toml --pixel 200,150 --json"
)
RENDER_EXAMPLE = "Example: raysolve render sample -o sample.png --size 320x240"


SceneArg = Annotated[
    Path,
    typer.Argument(
        help="A scene file (TOML), or a shipped scene by name: sample, two-mirrors, ..."
    ),
]
SizeOpt = Annotated[
    str | None,
    typer.Option("--size", help="The picture's size WIDTHxHEIGHT (default: the scene's)."),
]


def _pixel(text: str) -> tuple[int, int]:
    m = re.fullmatch(r"\s*(\d+)\s*,\s*(\d+)\s*", text)
    if not m:
        raise RaysolveError(
            f"a pixel is written X,Y (from the top left), such as 160,120, not {text!r}"
        )
    return int(m[1]), int(m[2])


def register(app: typer.Typer) -> None:
    @app.command(epilog=TRACE_EXAMPLE)
    @friendly
    def trace(
        scene: SceneArg,
        pixel: Annotated[
            str | None, typer.Option("--pixel", help="Trace the camera's ray through pixel X,Y.")
        ] = None,
        size: SizeOpt = None,
        mode: Annotated[
            Mode, typer.Option("--mode", help="exact (default), float, or adaptive.")
        ] = Mode.exact,
        json: JsonOpt = False,
        plain: PlainOpt = False,
    ) -> None:
        """Follow one ray through a scene exactly, with the working of every effect on its way."""
        with imported_then_frozen():
            from ..render.scene import TraceView, trace_json
            from ..scene import load_scene, parse_size
            from ..scene.trace import pixel_ray, trace

        sc = load_scene(scene)
        extra: dict = {"scene": sc.name}
        if pixel is not None:
            x, y = _pixel(pixel)
            w, h = parse_size(size) if size else sc.size
            ray = pixel_ray(sc, x, y, (w, h))
            extra |= {"pixel": [x, y], "size": [w, h]}
        elif sc.ray is None:
            raise RaysolveError(f"{sc.source} has no ray: give --pixel X,Y to trace a camera ray")
        else:
            ray = sc.ray
        result = trace(sc, ray, mode.value)
        if result.rung:  # adaptive: the rung of the ladder that decided, and those that could not
            extra |= {
                "rung": result.rung,
                "ladder": [
                    {"rung": r, "segment": e.segment, "decision": e.decision}
                    for r, e in result.ladder
                ],
            }
        if result.fallback is not None:
            err = result.fallback
            extra |= {
                "fallback": [{"segment": err.segment, "decision": err.decision}],
                "mode": "adaptive",
            }
            if not json:
                err_console().print(
                    f"adaptive: the error bounds cannot certify {err.decision} on segment "
                    f"{err.segment + 1}, so the path is traced exactly",
                    markup=False,
                )
        elif mode is not Mode.exact:
            _show_float(result, mode.value, extra, json, plain)
            return
        if json:
            print_json(trace_json(result, **({"mode": "exact"} | extra)))
            return
        console(plain).print(TraceView(result.derivation, plain=plain), crop=False)

    @app.command(epilog=RENDER_EXAMPLE)
    @friendly(seconds=0)  # float64 pixels, no exact algebra: a big picture may take its time
    def render(
        scene: SceneArg,
        output: Annotated[
            Path,
            typer.Option("--output", "-o", help="The picture: .png, .ppm (.jpg … with Pillow)."),
        ],
        size: SizeOpt = None,
        force: Annotated[
            bool, typer.Option("--force", help="Overwrite the file if it exists.")
        ] = False,
        everything: Annotated[
            bool,
            typer.Option(
                "--every-effect",
                help="Run every effect on every hit, needed or not (for timing comparisons).",
            ),
        ] = False,
        json: JsonOpt = False,
    ) -> None:
        """Draw the scene through its camera with the float path (numpy), as a picture."""
        import time

        with imported_then_frozen():
            from ..fileout import check_outputs, write_atomic
            from ..limits import check_render, counted_render
            from ..render.image import image_bytes, image_format
            from ..scene import load_scene, parse_size
            from ..scene.effects import Counts, effects_for
            from ..scene.picture import render as draw
            from ..scene.png import to_rgb8
            from ..scene.reader import SceneError
            from .progress import progress

        sc = load_scene(scene)
        if sc.camera is None:  # said as every scene error is, before any work
            raise SceneError(scene.name, None, "the scene has no [camera], so it cannot be drawn")
        w, h = parse_size(size) if size else sc.size
        check_render(sc, (w, h))  # pixels × bounces × objects, before any work
        check_outputs(output, force=force, ending=".png")
        kind = image_format(output)  # .jpg gets JPEG bytes, or a refusal before drawing
        counts = counted_render(Counts(), sc, (w, h))  # the rays traced, Fresnel splits too
        start = time.perf_counter()
        with progress("rendering", h, "rows", quiet=json) as done:
            image = draw(sc, (w, h), counts, everything, done)
        seconds = time.perf_counter() - start
        write_atomic(output, image_bytes(to_rgb8(image), kind), force=force)
        summary = {
            "kind": "render",
            "scene": sc.name,
            "output": str(output),
            "size": [w, h],
            "seconds": round(seconds, 3),
            "effects": list(effects_for(sc)),
            "effect_counts": counts.effects(),
        }
        if json:
            print_json(summary)
            return
        counted = ", ".join(f"{k} {v}" for k, v in counts.effects().items() if v)
        print_wrapped(
            f"wrote {shown(str(output))} ({w}x{h}) in {seconds:.2f} s; "
            f"effects computed: {counted or 'none'}"
        )


def _show_float(ft, mode: str, extra: dict, as_json: bool, plain: bool) -> None:
    from ..render.scene import float_json

    if as_json:
        print_json(float_json(ft, mode, **extra))
        return
    out = console(plain)
    out.print(
        f"{mode} trace of {shown(str(extra.get('scene')))}: {len(ft.segments)} segment(s)",
        markup=False,
    )
    for s in ft.segments:
        point = ", ".join(f"{c:.6g}" for c in _floats(s.point)) if s.hit else ""
        hit = (
            f"{shown(s.hit.name)} at t = {float(_value(s.t)):.6g}, P = ({point})"
            + (f" +/- {s.point_bound:.1g}" if s.point_bound is not None else "")
            if s.hit
            else "nothing"
        )
        direction = ", ".join(f"{c:.6g}" for c in _floats(s.direction))
        out.print(f"  {s.index + 1}. along ({direction}): {hit}; {s.effect}", markup=False)
    colour = ", ".join(f"{float(c):.6g}" for c in ft.colour)
    out.print(f"colour ({colour})", markup=False)
    if mode == "adaptive":
        out.print(
            "every decision was certified by rigorous error bounds: no exact fallback needed",
            markup=False,
        )
        if extra.get("ladder"):  # decided by a finer rung than float64's
            out.print(f"(decided by the {extra['rung']} rung of the ladder)", markup=False)


def _value(x):
    return getattr(x, "v", x)


def _floats(v) -> list[float]:
    """A record's vector as floats: a float array's, or a bounded row's values."""
    values = getattr(v, "values", None)
    return [float(c) for c in (values() if callable(values) else v)]
