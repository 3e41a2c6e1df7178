"""The diagrams' cost: ``generate --all --format html`` with and without diagrams as ratios to
``python -c "import sympy"``, the size of the HTML, and the milliseconds of one diagram.

    python benchmarks/diagrams.py [--runs 7]

Targets (issue 24): with diagrams ≤ 3× ``import sympy``; ≤ 300 KB of HTML. The three commands
are run interleaved, round after round, and each round's CPU time (user + system of the child)
is divided by that round's ``import sympy``, so a load that comes and goes touches both sides of
a ratio; the median ratio is the figure, the smallest in brackets. In process, each of the
catalogue's diagrams is drawn as SVG (and as PNG, with matplotlib) and timed by CPU. The time
limit is turned off (RAYSOLVE_TIME_LIMIT=0) so that a loaded machine measures instead of
stopping.
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _env() -> dict[str, str]:
    env = dict(os.environ, RAYSOLVE_TIME_LIMIT="0")
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _cpu(cmd: list[str]) -> float:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(
        cmd, env=_env(), check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _machine() -> str:
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, Python {platform.python_version()}"


def _in_process() -> tuple[float, float, int]:
    """Median CPU ms of one SVG diagram and of one PNG, over the catalogue; PNG skipped (0)
    without matplotlib. Returns (svg ms, png ms, number of diagrams)."""
    sys.path.insert(0, str(ROOT))
    from solver import catalogue
    from solver.render import plot

    sols = [catalogue.get(i).solve() for i in catalogue.catalogue()]
    plot.solution_svg(sols[0])  # the first draw loads numpy's and the printer's caches
    svg, png = [], []
    for s in sols:
        t = time.process_time()
        plot.solution_svg(s, titled=False)
        svg.append(time.process_time() - t)
    try:
        plot.solution_png(sols[0])
        for s in sols:
            t = time.process_time()
            plot.solution_png(s, titled=False)
            png.append(time.process_time() - t)
    except ImportError:
        png = [0.0]
    return 1000 * statistics.median(svg), 1000 * statistics.median(png), len(sols)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "worked.html"
        gen = [sys.executable, "-m", "solver", "generate", "--all", "--format", "html"]
        commands = {
            "import sympy": [sys.executable, "-c", "import sympy"],
            "generate --all --format html": [*gen, "-o", str(out), "--force"],
            "  the same, --no-diagrams": [*gen, "-o", str(out), "--force", "--no-diagrams"],
        }
        for cmd in commands.values():  # .pyc files, the file cache
            _cpu(cmd)
        size_with = (_cpu(commands["generate --all --format html"]), out.stat().st_size)[1]
        load_before = os.getloadavg()
        times: dict[str, list[float]] = {name: [] for name in commands}
        for _ in range(args.runs):
            for name, cmd in commands.items():
                times[name].append(_cpu(cmd))
        load_after = os.getloadavg()
        _cpu(commands["  the same, --no-diagrams"])
        size_without = out.stat().st_size
    svg_ms, png_ms, n = _in_process()
    print(f"machine: {_machine()}")
    print(
        f"load average before {load_before[0]:.2f} {load_before[1]:.2f}, "
        f"after {load_after[0]:.2f} {load_after[1]:.2f}; {args.runs} interleaved rounds, CPU time"
    )
    base = times["import sympy"]
    print(f"{'import sympy':30} {statistics.median(base):6.3f} s  1.00×")
    for name in list(commands)[1:]:
        ratios = [t / b for t, b in zip(times[name], base, strict=True)]
        print(
            f"{name:30} {statistics.median(times[name]):6.3f} s  "
            f"{statistics.median(ratios):.2f}× (min {min(ratios):.2f}×)"
        )
    print(f"HTML with diagrams {size_with / 1000:.0f} KB, without {size_without / 1000:.0f} KB")
    print(
        f"one diagram in process (median of {n}): SVG {svg_ms:.1f} ms CPU, PNG {png_ms:.1f} ms CPU"
    )


if __name__ == "__main__":
    main()
