"""How fast the tutor answers: the first verdict of a session, and each later line's, warm.

    python benchmarks/tutor_speed.py [--runs 7] [--json]

First verdict: ``raysolve tutor ID --plain`` is started with one line of working on its standard
input; the time is from starting it to its first verdict on standard output, as a ratio of
``python -c "import sympy"`` timed in the same round (round-robin, so a change of load on a shared
machine touches both alike). Target (issue 22): ≤ 1.5×.

Warm: in one process, a session per catalogue exercise; every line of the worked solution after
the first is timed through ``Tutor.answer`` (the judge, the step it reaches, the answer marked).
Target: ≤ 20 ms a line (the median, and the 95th percentile is printed beside it).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
FIRST_TARGET = 1.5
WARM_TARGET_MS = 20.0
SESSIONS = {
    "plane-example": "x = 1 + t, y = 0, z = -2t\n",
    "sphere-example": "(-3 + t)^2 + t^2 + 0^2 = 5\n",
}


def _env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = str(ROOT)
    return env


def _import_sympy() -> float:
    start = time.perf_counter()
    subprocess.run([PY, "-c", "import sympy"], check=True, env=_env())
    return time.perf_counter() - start


def _first_verdict(exercise_id: str, line: str) -> float:
    """Seconds from starting the tutor to its first verdict line on stdout."""
    start = time.perf_counter()
    child = subprocess.Popen(
        [PY, "-m", "solver", "tutor", exercise_id, "--plain"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        cwd=ROOT,
        env=_env(),
    )
    assert child.stdin is not None and child.stdout is not None
    child.stdin.write(line)
    child.stdin.flush()
    elapsed = float("nan")
    for out in child.stdout:
        if out[:1].isdigit():  # "1 follows: …"
            elapsed = time.perf_counter() - start
            break
    child.stdin.close()
    child.wait()
    return elapsed


def _warm() -> list[float]:
    sys.path.insert(0, str(ROOT))
    from solver import catalogue
    from solver.api import Tutor

    times = []
    for exercise_id in catalogue.catalogue():
        tutor = Tutor(exercise_id)
        lines = [s.text for s in tutor.plan]
        tutor.answer(lines[0])
        for line in lines[1:]:
            start = time.perf_counter()
            tutor.answer(line)
            times.append(time.perf_counter() - start)
            if tutor.done:
                break
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    for exercise_id, line in SESSIONS.items():  # once untimed: the .pyc files exist
        _first_verdict(exercise_id, line)
    sympy_times: list[float] = []
    first: dict[str, list[float]] = {k: [] for k in SESSIONS}
    for _ in range(args.runs):
        sympy_times.append(_import_sympy())
        for exercise_id, line in SESSIONS.items():
            first[exercise_id].append(_first_verdict(exercise_id, line))
    sympy_median = statistics.median(sympy_times)
    warm = sorted(_warm())
    warm_ms = statistics.median(warm) * 1000
    p95_ms = warm[int(0.95 * (len(warm) - 1))] * 1000
    report = {
        "import sympy (s)": round(sympy_median, 3),
        "first verdict": {
            k: {
                "median (s)": round(statistics.median(v), 3),
                "ratio": round(statistics.median(v) / sympy_median, 2),
                "target": FIRST_TARGET,
            }
            for k, v in first.items()
        },
        "warm line (ms)": {
            "lines": len(warm),
            "median": round(warm_ms, 2),
            "p95": round(p95_ms, 2),
            "max": round(warm[-1] * 1000, 2),
            "target": WARM_TARGET_MS,
        },
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(f"import sympy: {sympy_median:.3f} s (median of {args.runs})")
    for k, v in report["first verdict"].items():
        ok = "ok" if v["ratio"] <= FIRST_TARGET else "OVER"
        print(f"first verdict, {k}: {v['median (s)']:.3f} s = {v['ratio']}x import sympy ({ok})")
    w = report["warm line (ms)"]
    ok = "ok" if w["median"] <= WARM_TARGET_MS else "OVER"
    print(
        f"warm line: median {w['median']} ms, p95 {w['p95']} ms, max {w['max']} ms "
        f"over {w['lines']} lines ({ok}, target {WARM_TARGET_MS} ms)"
    )


if __name__ == "__main__":
    main()
