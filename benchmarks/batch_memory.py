"""Memory of ``raysolve check --batch`` against the number of rows: a class of 50 students
answering 5 exercises again and again (a few right and wrong answers each), checked in a child
process with a CSV report and a gradebook; prints the child's peak resident memory, and the
bytes per row over the smallest batch's. A streamed batch keeps its tally (students ×
exercises), not its rows, so the bytes per row stay near 0.

    python benchmarks/batch_memory.py            # 10k, 50k and 200k rows
    python benchmarks/batch_memory.py 2000 20000 # other sizes
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ANSWERS = {
    "plane-example": ['"(5/3, 0, -4/3), behind"', '"(1.67, 0, -1.33), front"', "=1+1", ""],
    "box-exercise": ['"enters (2, 1, 0) leaves (5, 4, 3)"', '"(5, 4, 3), (2, 1, 0)"'],
    "sphere-example": ['"(-1, 2, 0)"', '"(-2, 1, 0), (-1, 2, 0)"'],
    "normal-example-1": ['"(5, 0, 0)"', '"(5, 0, 1)"'],
    "sphere-exercise-9": ['"(0, 2, 1)"'],
}


def class_csv(rows: int) -> str:
    """``rows`` answers: student i % 50, the exercises in turn, their answers in turn."""
    out = ["student,exercise,answer"]
    names = list(ANSWERS)
    for i in range(rows):
        ex = names[i % len(names)]
        answers = ANSWERS[ex]
        out.append(f"s{i % 50:02d},{ex},{answers[(i // len(names)) % len(answers)]}")
    return "\n".join(out) + "\n"


def peak_of_child(rows: int, folder: Path) -> tuple[int, float]:
    """The peak resident memory (bytes) and wall seconds of one batch run in a child."""
    batch = folder / f"class{rows}.csv"
    batch.write_text(class_csv(rows), encoding="utf-8")
    args = [sys.executable, "-m", "solver", "check", "--batch", str(batch), "--plain"]
    args += ["--report", str(folder / f"r{rows}.csv"), "--gradebook", str(folder / f"g{rows}.csv")]
    args += ["--force", "--budget", "0"]
    start = time.perf_counter()
    child = subprocess.Popen(
        args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=_env()
    )
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    seconds = time.perf_counter() - start
    if child.returncode not in (0, 1, 2):
        sys.exit(f"the batch of {rows} rows failed ({child.returncode}): {child.stderr.read()}")
    return usage.ru_maxrss * 1024, seconds  # ru_maxrss is in KiB on Linux


def _env() -> dict[str, str]:
    env = dict(os.environ, COLUMNS="100")
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def main(sizes: list[int]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        results = [(n, *peak_of_child(n, Path(tmp))) for n in sizes]
    base_rows, base_peak, _ = results[0]
    print(f"{'rows':>9} {'peak RSS (MB)':>14} {'bytes/row over first':>21} {'seconds':>8}")
    for n, peak, seconds in results:
        extra = (peak - base_peak) / (n - base_rows) if n != base_rows else 0.0
        print(f"{n:>9,} {peak / 2**20:>14.1f} {extra:>21.1f} {seconds:>8.1f}")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [10_000, 50_000, 200_000])
