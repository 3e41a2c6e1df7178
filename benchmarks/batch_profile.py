"""Where a distinct answer's time goes in ``check --batch``: a cProfile of N all-different answers
(``bench_check.distinct_csv``) through ``run_batch``, split into reading the answer, marking it,
the feedback's sentences, the row's time limit, the tally and the rest of the batch's loop.

Not a test. Run ``python benchmarks/batch_profile.py [N]`` (default 2000); it prints each part's
share of the batch's time under the profiler (which slows small calls most: read the shares, not
the milliseconds) and the Python calls made per answer, a figure the machine's load does not move.
"""

from __future__ import annotations

import cProfile
import pstats
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_check import POOL, class_csv, distinct_csv  # noqa: E402

from solver.classwork.batch import run_batch  # noqa: E402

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


if __name__ == "__main__":
    main()
