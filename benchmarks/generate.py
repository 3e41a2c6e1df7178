"""``raysolve generate --all --format html`` with and without diagrams: wall and CPU seconds.

    python benchmarks/generate.py [--runs 3]

Target (issue 14): with diagrams ≤ 1.5 s. Each diagram is projected and written as SVG by
raysolve itself (solver/render/plot.py); benchmarks/diagrams.py measures the same commands as
ratios to ``import sympy`` (issue 24). The CPU figure (user + system of the child) is
the one to compare on a shared machine; the difference between the two commands is what the
diagrams cost. The time limit is turned off (RAYSOLVE_TIME_LIMIT=0) so that a loaded machine
measures instead of stopping.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(args: list[str], out: Path) -> tuple[float, float]:
    env = dict(os.environ, RAYSOLVE_TIME_LIMIT="0")
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    out.unlink(missing_ok=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    cmd = [sys.executable, "-m", "solver", "generate", "--all", "--format", "html", "-o", str(out)]
    subprocess.run([*cmd, *args], env=env, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "worked.html"
        _run([], out)  # .pyc files, file cache
        rows = {"with diagrams": [], "--no-diagrams": []}
        for _ in range(args.runs):
            rows["with diagrams"].append(_run([], out))
            rows["--no-diagrams"].append(_run(["--no-diagrams"], out))
    load = os.getloadavg()
    print(f"{args.runs} runs each, alternating; load average {load[0]:.2f} {load[1]:.2f}")
    for name, runs in rows.items():
        walls, cpus = [w for w, _ in runs], [c for _, c in runs]
        print(
            f"{name:14} wall best {min(walls):5.2f} s median {statistics.median(walls):5.2f} s"
            f"   cpu median {statistics.median(cpus):5.2f} s"
        )


if __name__ == "__main__":
    main()
