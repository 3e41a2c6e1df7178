"""How long raysolve takes to check a class: 10,000 answers through the batch path.

Not a test. Run ``python benchmarks/bench_check.py [N]``; it prints the measured figures:

* a class batch, answers drawn from the right forms and the known mistakes of every exercise
  (many students give the same answer, and a batch marks each distinct answer once);
* N answers that are all different (decimals with random digits), so each is parsed and marked.
"""

from __future__ import annotations

import csv
import io
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from solver.check.batch import report_csv, run_batch, summary  # noqa: E402

POOL = {
    "plane-example": ["(5/3, 0, -4/3), behind", "(5/3, 0, -4/3), front", "(1.67, 0, -1.33) back"],
    "plane-exercise-1": ["(15/2, 25/2, 0), front", "(7.5, 12.5, 0), behind", "(8, 12.5, 0) front"],
    "box-exercise": ["enters (5, 4, 3) leaves (2, 1, 0)", "(2, 1, 0), (5, 4, 3)", "(5, 4, 3)"],
    "box-example-1": ["touches at (5, 2, -2)", "misses"],
    "sphere-example": ["(-2, 1, 0), (-1, 2, 0)", "(-1, 2, 0)", "no intersection"],
    "sphere-exercise-i": ["(-0·5, -0·5, -4), (2·5, 2·5, 2)", "(2.5, 2.5, 2)"],
    "sphere-exercise-ii": ["no intersection", "(0, 0, -1)"],
    "reflect-example": ["(1/√6, -1/√6, 2/√6)", "(-1/√6, 1/√6, -2/√6)", "(0.408, -0.408, 0.816)"],
    "reflect-exercise": ["(1/10, -1/√2, 7/10)", "(1/2, -1/√2, 1/2)", "(0.1, -0.707, 0.7)"],
    "reflect-sphere-example-1": [
        "(4, 0, 0), (1/√3, -1/√3, -1/√3)",
        "(4/3, -8/3, -8/3), (1, -1, -1)",
    ],
    "reflect-sphere-example-2": ["(-0.380, -0.914, -0.141)", "(-0.379, -0.379, -0.141)"],
    "normal-example-2": ["(0, 3, 4), (0, 0·6, 0·8)", "(0, -3, -4)"],
}


def class_csv(n: int, rng: random.Random) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["student", "exercise", "answer"])
    ids = list(POOL)
    for i in range(n):
        ex = ids[i % len(ids)]
        w.writerow([f"s{i // len(ids):04d}", ex, rng.choice(POOL[ex])])
    return out.getvalue()


def distinct_csv(n: int, rng: random.Random) -> str:
    """Every answer different: decimals near (and not near) the exact values."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["student", "exercise", "answer"])
    for i in range(n):
        k = rng.randrange(4)
        if k == 0:
            x, z = 5 / 3 + rng.uniform(-0.01, 0.01), -4 / 3 + rng.uniform(-0.01, 0.01)
            w.writerow([f"s{i}", "plane-example", f"({x:.{rng.randint(2, 6)}f}, 0, {z:.4f}), back"])
        elif k == 1:
            a = -2 + rng.uniform(-0.01, 0.01)
            w.writerow([f"s{i}", "sphere-example", f"({a:.5f}, 1, 0), (-1, 2, 0)"])
        elif k == 2:
            r = 0.4082 + rng.uniform(-0.001, 0.001)
            w.writerow([f"s{i}", "reflect-example", f"({r:.5f}, -0.408, 0.816)"])
        else:
            y = 4 + rng.uniform(-0.01, 0.01)
            w.writerow([f"s{i}", "box-exercise", f"(5, {y:.5f}, 3), (2, 1, 0)"])
    return out.getvalue()


def measure(label: str, text: str) -> None:
    start = time.perf_counter()
    batch = run_batch(text)
    marked = time.perf_counter()
    report_csv(batch)
    s = summary(batch)
    done = time.perf_counter()
    n = len(batch.rows)
    print(
        f"{label}: {n} answers, {s['right']} right, {s['checked'] - s['right']} not; "
        f"marking {marked - start:.2f} s ({1e6 * (marked - start) / n:.0f} µs/answer), "
        f"report + summary {done - marked:.2f} s, total {done - start:.2f} s"
    )


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    rng = random.Random(1)
    t0 = time.perf_counter()
    run_batch(class_csv(len(POOL), rng))  # warm-up: solve each exercise once, load the words
    print(f"warm-up (solving the exercises once): {time.perf_counter() - t0:.2f} s")
    measure("class batch (answers repeat)", class_csv(n, rng))
    measure("all-distinct answers", distinct_csv(n, rng))


if __name__ == "__main__":
    main()
