"""The one reader: what tokenizing costs for plain text (which the front end passes through) and
for the notes' LaTeX (which it respells, keeping each column); what reading a whole field costs
(numbers read into exact Python values, sympy values made only where asked for); and what loading
a scene of 100 objects costs (its equations are read by the same parser).

    python benchmarks/bench_reader.py [--repeats 5]

Figures are the best of ``--repeats`` rounds of CPU time, in µs per text (ms per scene); each
text is new to the caches (a different number of trailing spaces each time, or numbers drawn
afresh, or a scene drawn from another seed).
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from speed import scene_text  # noqa: E402

from solver import parse  # noqa: E402
from solver.parse.tokens import tokenize  # noqa: E402
from solver.scene.load import parse_scene  # noqa: E402

GROUPS = {
    "plain": [
        "(1, 0, 0) + t(1, 0, -2)",
        "x^2 + y^2 + z^2 = 16·5",
        "(1/√6, 1/√6, 2/√6)",
        "x + 2y - z - 3 = 0",
    ],
    "latex": [
        r"\vec{P} = (0, 0, -3) + t \cdot (1, 1, 2)",
        r"\left( \frac{1}{\sqrt{6}}, \frac{-1}{\sqrt{6}}, \frac{2}{\sqrt{6}} \right)",
        r"$x^2 + y^2 + z^2 = 16 \cdot 5$",
        r"\begin{pmatrix} 1 \\ 0 \\ -2 \end{pmatrix}",
    ],
}


def per_text(texts: list[str], rounds: int = 400) -> float:
    start = time.process_time()
    for k in range(rounds):
        for text in texts:
            tokenize(text + " " * (k % 50))
    return (time.process_time() - start) / (rounds * len(texts)) * 1e6


def _field(kind: str, rng: random.Random) -> str:
    a, b, c = (rng.randint(-99, 99) for _ in range(3))
    d, e, f = (rng.randint(1, 99) for _ in range(3))
    if kind == "ray":
        return f"({a}, {b}, {c}) + t({d}, -{e}, {f}/2)"
    if kind == "plane":
        return f"{d}x + {e}y - {f}z - {a} = 0"
    if kind == "box":
        return f"x = {a - 200}, x = {d + 200}, y = {b - 200}, y = {e}, z = {c - 200}, z = {f}"
    return f"(x - {d}.5)^2 + (y + {e})^2 + (z - {f})^2 = {d + e + f}"


READERS: dict[str, Callable[[str], object]] = {
    "ray": parse.parse_ray,
    "plane": parse.parse_plane,
    "box": parse.parse_box,
    "sphere": parse.parse_sphere,
}


def per_field(kind: str, seed: int, n: int = 300) -> float:
    rng = random.Random(seed)
    texts = list(dict.fromkeys(_field(kind, rng) for _ in range(n)))
    read = READERS[kind]
    start = time.process_time()
    for text in texts:
        read(text)
    return (time.process_time() - start) / len(texts) * 1e6


def per_scene(seed: int) -> float:
    text = scene_text(100, seed)
    start = time.process_time()
    parse_scene(text)
    return (time.process_time() - start) * 1e3


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    for name, texts in GROUPS.items():
        best = min(per_text(texts) for _ in range(args.repeats))
        print(f"tokenize {name:6}: {best:7.1f} µs per text")
    parse.parse_ray("(1, 0, 0) + t(1, 0, -2)")  # first-use costs
    for k, kind in enumerate(READERS):
        best = min(per_field(kind, 1000 * k + r) for r in range(args.repeats))
        print(f"read {kind:10}: {best:7.1f} µs per field")
    parse_scene(scene_text(100, 0))
    best = min(per_scene(r + 1) for r in range(args.repeats))
    print(f"load a scene of 100 objects: {best:6.1f} ms")


if __name__ == "__main__":
    main()
