"""A warm typed-in solve: ``solve_text`` (parse + solve) of a plane, a box and a sphere.

    python benchmarks/warm_solve.py [--repeats 7] [--json]

Three figures per kind, each the best of ``--repeats`` rounds of CPU time (µs per problem; CPU
time, so that other work on a shared machine does not count):

- ``same text``: the same typed text solved again and again (the parse cache hits);
- ``new text``: a different problem each time (numbers drawn afresh, so neither the parse
  cache nor sympy's own cache has seen it), split into parse and solve; no text is drawn twice
  in a run, across the kinds too (each kind has its own seed, and a repeat is drawn again), so
  the box and sphere figures are not helped by the plane run's parse cache;
- ``parse share``: parse / (parse + solve) of the new-text figure.

Targets (issue 24): fresh text ≤ 0.3 / 0.4 / 0.8 ms for a plane / box / sphere (docs/speed.md).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver import api, core  # noqa: E402

SOLVERS = {"plane": core.solve_plane, "box": core.solve_box, "sphere": core.solve_sphere}
FIELD = {"plane": "plane", "box": "box", "sphere": "sphere"}
NOTES = {
    "plane": ("(1, 0, 0) + t(1, 0, -2)", "x + 2y - z - 3 = 0"),
    "box": ("(9, 0, 0) + t(-1, 0.5, -0.5)", "x=0, x=5, y=0, y=4, z=0, z=-2"),
    "sphere": ("(-3, 0, 0) + t(1, 1, 0)", "x^2 + y^2 + z^2 = 5"),
}


#: every ray and shape text drawn in this run: none is handed out twice
SEEN: set[str] = set()


def fresh(kind: str, rng: random.Random) -> tuple[str, str]:
    """A problem of ``kind`` in the notes' style with numbers not seen before in this run."""
    for _ in range(10_000):
        ray, obj = _draw(kind, rng)
        if ray not in SEEN and obj not in SEEN:
            SEEN.update((ray, obj))
            return ray, obj
    raise SystemExit(f"warm_solve: no new {kind} text left to draw; use fewer --repeats")


def _draw(kind: str, rng: random.Random) -> tuple[str, str]:
    a, b, c = (rng.randint(-9, 9) for _ in range(3))
    d, e, f = (rng.randint(1, 9) for _ in range(3))
    ray = f"({a}, {b}, {c}) + t({d}, -{e}, {f}/2)"
    if kind == "plane":
        return ray, f"{d}x + {e}y - {f}z - {a + b} = 0"
    if kind == "box":
        return ray, f"x = {a - 20}, x = {d + 20}, y = {b - 20}, y = {e + 20}, z = {c - 20}, z = {f}"
    g, h = rng.randint(0, 9), rng.randint(0, 9)  # without them only 729 spheres can be drawn
    return ray, f"(x - {d})^2 + (y + {e})^2 + (z - {g})^2 = {f * f + 3 + h}"


def _best(run: Callable[[], float], repeats: int) -> float:
    return min(run() for _ in range(repeats))


def measure(kind: str, repeats: int, n: int = 200, seed: int = 1) -> dict[str, float]:
    ray, obj = NOTES[kind]
    field = FIELD[kind]
    api.solve_text(kind, ray=ray, **{field: obj})  # warm: imports, sympy's first-use costs

    def same() -> float:
        start = time.process_time()
        for _ in range(n):
            api.solve_text(kind, ray=ray, **{field: obj})
        return (time.process_time() - start) / n

    rng = random.Random(seed)
    rounds = [[fresh(kind, rng) for _ in range(n)] for _ in range(repeats)]
    parse_times, solve_times = [], []
    for problems in rounds:
        start = time.process_time()
        parsed = [(api.read("ray", r), api.read(field, o)) for r, o in problems]
        mid = time.process_time()
        for r, o in parsed:
            SOLVERS[kind](r, o)
        end = time.process_time()
        parse_times.append((mid - start) / n)
        solve_times.append((end - mid) / n)
    parse_s, solve_s = min(parse_times), min(solve_times)
    return {
        "same_text_us": _best(same, repeats) * 1e6,
        "new_text_us": (parse_s + solve_s) * 1e6,
        "new_parse_us": parse_s * 1e6,
        "new_solve_us": solve_s * 1e6,
        "parse_share": parse_s / (parse_s + solve_s),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    figures = {kind: measure(kind, args.repeats, seed=i + 1) for i, kind in enumerate(NOTES)}
    load = os.getloadavg()
    if args.json:
        print(json.dumps({"load": load, "kinds": figures}, indent=2))
        return
    print(f"best of {args.repeats}; load average {load[0]:.2f} {load[1]:.2f}; µs per problem")
    print(f"{'kind':8} {'same text':>10} {'new text':>9} {'parse':>8} {'solve':>8} {'parse %':>8}")
    for kind, f in figures.items():
        print(
            f"{kind:8} {f['same_text_us']:10.0f} {f['new_text_us']:9.0f} {f['new_parse_us']:8.0f}"
            f" {f['new_solve_us']:8.0f} {f['parse_share'] * 100:7.0f}%"
        )


if __name__ == "__main__":
    main()
