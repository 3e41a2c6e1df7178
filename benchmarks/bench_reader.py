"""The one reader's front end: what tokenizing costs for plain text (which the front end passes
through) and for the notes' LaTeX (which it respells, keeping each column).

    python benchmarks/bench_reader.py [--repeats 5]

Figures are the best of ``--repeats`` rounds of CPU time, in µs per text; each text is new to the
front end's cache (a different number of trailing spaces each time).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.parse.tokens import tokenize  # noqa: E402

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


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    for name, texts in GROUPS.items():
        best = min(per_text(texts) for _ in range(args.repeats))
        print(f"tokenize {name:5}: {best:7.1f} µs per text")


if __name__ == "__main__":
    main()
