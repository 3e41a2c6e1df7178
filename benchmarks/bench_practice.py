"""Practice sets: the time per problem as a set grows (each problem is drawn once, and a set
keeps the inputs it took, so problem n costs the same at any n).

    python benchmarks/bench_practice.py [KIND] [LEVEL]

prints, for sets of 10, 50 and 200 problems (fresh seeds), the CPU milliseconds per problem.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from solver.practice import practice_set  # noqa: E402
from solver.practice.build import forget  # noqa: E402


def main(argv: list[str]) -> None:
    kind = argv[0] if argv else "plane"
    level = argv[1] if len(argv) > 1 else "notes"
    print(f"practice {kind} --level {level}: CPU ms per problem")
    for count in (10, 50, 200, 1000):
        forget()
        start = time.process_time()
        practice_set(kind, level, 900 + count, count)
        spent = time.process_time() - start
        print(f"  {count:4d} problems  {1000 * spent / count:7.2f} ms/problem")


if __name__ == "__main__":
    main(sys.argv[1:])
