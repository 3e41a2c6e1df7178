"""How each kind of case in tests/data/hostile/ is run: the text goes to the function a user's
text goes to (the parser for each option, the answer checker, the scene loader, the batch)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from solver import parse

RUNNERS: dict[str, Callable[[str], Any]] = {
    "number": parse.parse_number,
    "vector": parse.parse_vector,
    "ray": parse.parse_ray,
    "plane": parse.parse_plane,
    "box": parse.parse_box,
    "sphere": parse.parse_sphere,
    "expression": parse.parse_expression,
}


def run_case(kind: str, text: str, **extra: str) -> Any:
    """Run one case; raises raysolve's own error when the input is bad."""
    if kind == "answer":
        from solver.check import check_exercise

        return check_exercise(extra.get("exercise", "plane-example"), text)
    if kind == "scene":
        from solver.scene.load import parse_scene

        return parse_scene(text, "scene.toml")
    if kind == "csv":
        from solver.classwork.batch import run_batch

        return run_batch(text)
    return RUNNERS[kind](text)
