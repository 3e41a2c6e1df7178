"""Where a distinct answer's time goes in ``check --batch``: a cProfile of N all-different answers
(``bench_check.distinct_csv``) through ``run_batch``, split into reading the answer, marking it,
the feedback's sentences, the row's time limit, the tally and the rest of the batch's loop.

Not a test. Run ``python benchmarks/batch_profile.py [N]`` (default 2000); it prints each part's
share of the batch's time under the profiler (which slows small calls most: read the shares, not
the milliseconds) and the Python calls made per answer, a figure the machine's load does not move.
Then, without the profiler, the collector's share of the CPU time of streamed batches of 1,000
and 10,000 distinct answers (``stream_batch``, as the command runs them), timed by
``gc.callbacks``: the part of an answer's cost that grows with the rows the batch keeps alive.
"""

from __future__ import annotations

import cProfile
import gc
import pstats
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_check import POOL, class_csv, distinct_csv  # noqa: E402

from solver.classwork.batch import run_batch, stream_batch  # noqa: E402

#: each part of the work, by the functions whose time (with what they call) is that part's
PARTS = {
    "reading (parse_answer)": [("parse/answer/grammar.py", "parse_answer")],
    "marking (the kind's marker, scoring)": [("check/engine.py", "_mark")],
    "feedback (sentences, expected)": [
        ("check/feedback.py", "sentences"),
        ("check/feedback.py", "expected_text"),
    ],
    "the row's time limit": [
        ("solver/limits.py", "time_limit"),
        ("solver/rowlimits.py", "start"),
        ("solver/rowlimits.py", "stop"),
    ],
    "the tally": [("classwork/rows.py", "add")],
}


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    n -= n % 9  # every kind of row alike
    rng = random.Random(1)
    run_batch(class_csv(len(POOL), rng))  # solve each exercise once
    rows = distinct_csv(2 * n, random.Random(5)).splitlines(keepends=True)
    run_batch(rows[0] + "".join(rows[1 : n + 1]))  # warm: the first answers of each kind
    text = rows[0] + "".join(rows[n + 1 :])
    profile = cProfile.Profile()
    profile.enable()
    run_batch(text)
    profile.disable()
    stats = pstats.Stats(profile)
    entries = stats.stats.items()  # type: ignore[attr-defined]
    whole = next(ct for (_, _, name), (_, _, _, ct, _) in entries if name == "run_batch")
    calls = stats.total_calls  # type: ignore[attr-defined]
    print(f"{n} distinct answers: {calls / n:.0f} Python calls an answer")
    shares = {}
    for part, where in PARTS.items():
        found = sum(
            ct
            for (f, _, name), (_, _, _, ct, _) in entries
            if any(f.endswith(path) and name == fn for path, fn in where)
        )
        shares[part] = found / whole
    marking = shares["marking (the kind's marker, scoring)"] - shares["reading (parse_answer)"]
    shares["marking (the kind's marker, scoring)"] = marking  # _mark reads the answer first
    shares["the batch's loop, the file's rows"] = 1 - sum(shares.values())
    for part, share in shares.items():
        print(f"  {part:40} {100 * share:5.1f} %")


def collector(rows: int) -> None:
    """The CPU time of a streamed batch of ``rows`` distinct answers, and the collector's part."""
    text = distinct_csv(rows, random.Random(1))
    spent, began, count = [0.0], [0.0], [0]

    def timed(phase: str, info: dict) -> None:
        if phase == "start":
            began[0] = time.process_time()
        else:
            spent[0] += time.process_time() - began[0]
            count[0] += 1

    gc.callbacks.append(timed)
    start = time.process_time()
    _, taken = stream_batch(text)
    for _row in taken:
        pass
    cpu = time.process_time() - start
    gc.callbacks.remove(timed)
    print(
        f"  {rows:>6} rows streamed: {1e3 * cpu / rows:.3f} ms an answer, the collector "
        f"{100 * spent[0] / cpu:4.1f} % ({count[0]} collections)"
    )


if __name__ == "__main__":
    main()
    print("the collector, without the profiler:")
    for size in (1000, 10_000):
        collector(size)
