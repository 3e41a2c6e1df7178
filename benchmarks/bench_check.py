"""How long raysolve takes to check a class: 10,000 answers through the batch path.

Not a test. Run ``python benchmarks/bench_check.py [N]``; it prints the measured figures:

* a class batch, answers drawn from the right forms and the known mistakes of every exercise
  (many students give the same answer, and a batch marks each distinct answer once);
* N answers that are all different (each holds digits no other has), so each is parsed and
  marked: the target is at most 0.2 ms of CPU per distinct answer.
"""

from __future__ import annotations

import csv
import io
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from solver.classwork.batch import report_csv, run_batch, summary  # noqa: E402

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
    """n answers, every one different: each holds a number no other answer has (its digits are
    drawn from the row's own number), near the exact values and far from them, right and wrong,
    across every kind of question."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["student", "exercise", "answer"])
    for i in range(n):
        u = f"{i:07d}"  # seven digits of its own: no two rows share them
        k = i % 9
        near = rng.choice((True, False))
        if k == 0:
            x = f"1.66{u}" if near else f"1.{u}"
            w.writerow([f"s{i}", "plane-example", f"({x}, 0, -1.3333), back"])
        elif k == 1:
            w.writerow([f"s{i}", "sphere-example", f"(-2.00{u}, 1, 0), (-1, 2, 0)"])
        elif k == 2:
            r = f"0.408{u}" if near else f"0.{u}"
            w.writerow([f"s{i}", "reflect-example", f"({r}, -0.408, 0.816)"])
        elif k == 3:
            w.writerow([f"s{i}", "box-exercise", f"(5, 4.00{u}, 3), (2, 1, 0)"])
        elif k == 4:
            w.writerow(
                [f"s{i}", "reflect-sphere-example-2", f"(-2, -2, 7), (-0.37{u}, -0.914, -0.141)"]
            )
        elif k == 5:
            w.writerow([f"s{i}", "plane-exercise-1", f"x = 7.5, y = 12.{u}, z = 0, front"])
        elif k == 6:
            w.writerow([f"s{i}", "sphere-exercise-i", f"t = -0.5, t = 2.{u}"])
        elif k == 7:
            w.writerow([f"s{i}", "normal-example-2", f"(0, 3, 4), (0, 0.6{u}, 0.8)"])
        else:  # right, written its own way: the spaces inside it spell i in base 4
            gaps = [" " * int(d) for d in _base4(i, 7)]
            text = "({}5/3{},{}0{},{}-4/3{}),{}behind".format(*gaps)
            w.writerow([f"s{i}", "plane-example", text])
    return out.getvalue()


def _base4(n: int, width: int) -> str:
    digits = ""
    for _ in range(width):
        n, d = divmod(n, 4)
        digits = str(d) + digits
    return digits


def measure(label: str, text: str) -> None:
    """Mark a batch; print wall-clock and CPU time (CPU does not count other programs' load)."""
    start, cpu = time.perf_counter(), time.process_time()
    batch = run_batch(text)
    marked, marked_cpu = time.perf_counter(), time.process_time()
    report_csv(batch)
    s = summary(batch)
    done, done_cpu = time.perf_counter(), time.process_time()
    n = len(batch.rows)
    distinct = len({(r.exercise, r.answer) for r in batch.rows})
    print(
        f"{label}: {n} answers ({distinct} distinct), {s['right']} right, "
        f"{s['checked'] - s['right']} not, {s['not_read']} not read; "
        f"marking {marked - start:.2f} s wall, "
        f"{marked_cpu - cpu:.2f} s CPU = {1e3 * (marked_cpu - cpu) / distinct:.3f} ms CPU "
        f"per distinct answer; report + summary {done_cpu - marked_cpu:.2f} s CPU, "
        f"total {done - start:.2f} s wall"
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
