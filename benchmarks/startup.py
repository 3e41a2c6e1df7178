"""Start-up of the ``raysolve`` command, as a ratio of ``python -c "import sympy"``.

    python benchmarks/startup.py [--runs 15] [--json]

Each command runs ``--runs`` times, round-robin with the others (so a change of load on a
shared machine touches every command alike); the figures are the best and the median wall
time, the median CPU time (user + system) of the child, and each ratio to ``import sympy``
taken within the same run. Targets (issue 14): a solving command ≤ 1.2×; ``--version``,
``--help`` and ``exercise list`` ≤ 0.5× (they import no sympy at all).

PYTHONDONTWRITEBYTECODE is removed from the children's environment and each command runs
once before timing, so the package's .pyc files exist, as they do after ``pip install``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
RAYSOLVE = [PY, "-m", "solver"]

COMMANDS: dict[str, list[str]] = {
    "import sympy": [PY, "-c", "import sympy"],
    "--version": [*RAYSOLVE, "--version"],
    "--help": [*RAYSOLVE, "--help"],
    "exercise list": [*RAYSOLVE, "exercise", "list", "--plain"],
    "plane": [
        *RAYSOLVE,
        "plane",
        "--ray",
        "(1, 0, 0) + t(1, 0, -2)",
        "--plane",
        "x + 2y - z - 3 = 0",
        "--plain",
    ],
    "sphere --json": [
        *RAYSOLVE,
        "sphere",
        "--ray",
        "(-3, 0, 0) + t(1, 1, 0)",
        "--sphere",
        "x^2 + y^2 + z^2 = 5",
        "--json",
    ],
}
TARGETS = {
    "--version": 0.5,
    "--help": 0.5,
    "exercise list": 0.5,
    "plane": 1.2,
    "sphere --json": 1.2,
}


def _child_env() -> dict[str, str]:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _once(cmd: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(wall seconds, child CPU seconds) of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def measure(runs: int) -> dict[str, dict[str, float]]:
    env = _child_env()
    for cmd in COMMANDS.values():  # writes the .pyc files; warms the file cache
        _once(cmd, env)
    walls: dict[str, list[float]] = {name: [] for name in COMMANDS}
    cpus: dict[str, list[float]] = {name: [] for name in COMMANDS}
    for _ in range(runs):
        for name, cmd in COMMANDS.items():
            wall, cpu = _once(cmd, env)
            walls[name].append(wall)
            cpus[name].append(cpu)
    base_wall = statistics.median(walls["import sympy"])
    base_cpu = statistics.median(cpus["import sympy"])
    return {
        name: {
            "best_s": min(walls[name]),
            "median_s": statistics.median(walls[name]),
            "cpu_s": statistics.median(cpus[name]),
            "ratio_wall": statistics.median(walls[name]) / base_wall,
            "ratio_cpu": statistics.median(cpus[name]) / base_cpu,
        }
        for name in COMMANDS
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=15)
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = ap.parse_args()
    figures = measure(args.runs)
    load = os.getloadavg()
    if args.json:
        print(json.dumps({"load": load, "runs": args.runs, "commands": figures}, indent=2))
        return
    print(f"{args.runs} runs each, round-robin; load average {load[0]:.2f} {load[1]:.2f}")
    print(f"{'command':16} {'best':>8} {'median':>8} {'cpu':>8} {'×sympy':>7} {'cpu×':>6} target")
    for name, f in figures.items():
        target = TARGETS.get(name)
        mark = (
            ""
            if target is None
            else f"≤ {target}× " + ("ok" if f["ratio_wall"] <= target else "missed")
        )
        print(
            f"{name:16} {f['best_s'] * 1e3:6.0f}ms {f['median_s'] * 1e3:6.0f}ms "
            f"{f['cpu_s'] * 1e3:6.0f}ms {f['ratio_wall']:6.2f}× {f['ratio_cpu']:5.2f}× {mark}"
        )


if __name__ == "__main__":
    main()
