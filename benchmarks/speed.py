"""Issue 24's speed targets, all measured in one interleaved run as ratios to ``import sympy``.

    python benchmarks/speed.py [--runs 7] [--rows 1000,10000] [--skip REGEX] [--before DIR] [--json]

Every figure is CPU time (user + system of the child, ``RUSAGE_CHILDREN``), so the other work on
a shared machine counts as little as it can; each round runs every command once, in turn, so a
change of load touches them all alike. The table gives the median over ``--runs`` rounds (the
minimum in brackets) and the ratio of the medians to ``python -c "import sympy"`` of the same
run. Three kinds of figure:

- a whole command (``python -m solver …``), its CPU time / ``import sympy``'s;
- ``render 1000 objects in-process``: a child loads a scene of 1000 spheres and boxes, renders it
  once at 64×48 and reports the CPU time of the render alone, / ``import sympy``'s;
- ``check --batch``: a child marks N all-different answers through ``run_batch`` and reports
  the CPU milliseconds per distinct answer (not a ratio: the target is ≤ 0.2 ms, the same at
  every N) and the memory the process grew by per row (its peak RSS after / before, KB per row);
  ", streamed" takes the rows one by one and keeps none, as the command does
  (``stream_batch``), so its memory is what checking keeps, not the rows the caller asked for.

``--before DIR`` runs each whole command of another copy (a checkout of an earlier commit) right
after this copy's, in the same rounds, so a before/after comparison sees the same load; and each
``check --batch`` child through that copy's own ``benchmarks/speed.py`` (its code, its rows).

PYTHONDONTWRITEBYTECODE is dropped from the children's environment and everything runs once
before timing, so the .pyc files exist, as after ``pip install``.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import os
import random
import re
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
RAYSOLVE = [PY, "-m", "solver"]
QUESTION = "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere x² + y² + z² = 5."

#: name → (command, target ratio to import sympy)
COMMANDS: dict[str, tuple[list[str], float | None]] = {
    "import sympy": ([PY, "-c", "import sympy"], None),
    "--version": ([*RAYSOLVE, "--version"], 0.3),
    "--help": ([*RAYSOLVE, "--help"], 0.3),
    "exercise list": ([*RAYSOLVE, "exercise", "list", "--plain"], 0.3),
    "plane": (
        [*RAYSOLVE, "plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0"],
        1.1,
    ),
    "box": (
        [
            *RAYSOLVE,
            "box",
            "--ray",
            "(9, 0, 0) + t(-1, 0.5, -0.5)",
            "--box",
            "x=0, x=5, y=0, y=4, z=0, z=-2",
        ],
        1.1,
    ),
    "sphere": (
        [
            *RAYSOLVE,
            "sphere",
            "--ray",
            "(-3, 0, 0) + t(1, 1, 0)",
            "--sphere",
            "x^2 + y^2 + z^2 = 5",
        ],
        1.1,
    ),
    "reflect": (
        [*RAYSOLVE, "reflect", "--direction", "(1/√6, 1/√6, 2/√6)", "--mirror", "y = 4"],
        1.1,
    ),
    "check ID ANSWER": ([*RAYSOLVE, "check", "plane-example", "(5/3, 0, -4/3), behind"], 1.1),
    'solve "QUESTION"': ([*RAYSOLVE, "solve", QUESTION], 1.1),
    "sphere --json": (
        [
            *RAYSOLVE,
            "sphere",
            "--ray",
            "(-3, 0, 0) + t(1, 1, 0)",
            "--sphere",
            "x^2 + y^2 + z^2 = 5",
            "--json",
        ],
        1.1,
    ),
}
RENDER_TARGETS = {"render 100 objects, command 128x96": 1.5, "render 1000 objects in-process": 2.0}
BATCH_TARGET_MS = 0.2


def scene_text(n: int, seed: int = 24) -> str:
    """A scene of ``n`` objects: a floor and ``n - 1`` spheres and boxes (a few mirrors), one
    light."""
    rng = random.Random(seed)
    out = [
        f'name = "{n} objects"',
        "max_bounces = 2",
        "[camera]",
        'eye = "(0, 6, 30)"',
        'look_at = "(0, 0, 0)"',
        "width = 1.2",
        "[[object]]",
        'plane = "y = -1"',
    ]
    for i in range(n - 1):
        x, y, z = rng.randint(-200, 200) / 10, rng.randint(0, 60) / 10, rng.randint(-200, 100) / 10
        out.append("[[object]]")
        if i % 3:
            r = rng.randint(2, 6) / 10
            out.append(f'sphere = "(x - {x})^2 + (y - {y})^2 + (z - {z})^2 = {r * r:.4f}"')
        else:
            s = rng.randint(2, 8) / 10
            out.append(f'box = "({x}, {y}, {z}) to ({x + s:.1f}, {y + s:.1f}, {z + s:.1f})"')
        if i % 17 == 0:
            out.append('material = "mirror"')
    out += ["[[light]]", 'position = "(5, 20, 20)"']
    return "\n".join(out) + "\n"


def _child_env(root: Path = ROOT) -> dict[str, str]:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = str(root) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _cpu(cmd: list[str], env: dict[str, str]) -> tuple[float, str]:
    """(child CPU seconds, its stdout) of one run, in the folder of the copy it runs (``-m``
    puts the current folder first on the path)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    cwd = env["PYTHONPATH"].split(os.pathsep)[0]
    done = subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, text=True, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode not in (0, 1):
        raise SystemExit(f"{cmd} failed ({done.returncode}): {done.stderr[-500:]}")
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), done.stdout


# ----- the children that measure inside themselves ---------------------------------------------


def child_render(path: str) -> None:
    import time

    from solver.scene import load_scene
    from solver.scene.picture import render

    sc = load_scene(Path(path))
    render(sc, (8, 6))  # first-use costs (numpy's, the forms') out of the figure
    start = time.process_time()
    render(sc, (64, 48))
    print(json.dumps({"cpu_s": time.process_time() - start}))


def child_batch(rows: int, streamed: bool = False) -> None:
    """``run_batch`` of ``rows`` all-different answers (every row kept, as the library's caller
    gets them), or, ``streamed``, the rows taken one by one and dropped, as the command writes
    its report (``stream_batch``): CPU ms per distinct answer, peak memory grown per row."""
    import time

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from bench_check import POOL, class_csv, distinct_csv

    from solver.classwork.batch import run_batch, stream_batch

    rng = random.Random(1)
    run_batch(class_csv(len(POOL), rng))  # solve each exercise once
    text = distinct_csv(rows, rng)
    cells = list(csv.reader(io.StringIO(text)))[1:]
    distinct = len({(exercise, answer.strip()) for _, exercise, answer in cells})
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    start = time.process_time()
    if streamed:
        _, taken = stream_batch(text)
        for _row in taken:
            pass
    else:
        run_batch(text)
    cpu = time.process_time() - start
    grown = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss
    print(json.dumps({"ms": 1e3 * cpu / distinct, "kb_per_row": grown / rows}))


# ----- the run -----------------------------------------------------------------------------------


#: the suffix of a figure of the other copy (``--before``)
BEFORE = " (before)"


def measure(runs: int, rows: list[int], skip: str = "", before: Path | None = None) -> dict:
    env = _child_env()
    tmp = Path(tempfile.mkdtemp(prefix="raysolve-speed-"))
    big, small = tmp / "objects-1000.toml", tmp / "objects-100.toml"
    big.write_text(scene_text(1000))
    small.write_text(scene_text(100))
    picture = tmp / "out.png"
    jobs: dict[str, list[str]] = {name: cmd for name, (cmd, _) in COMMANDS.items()}
    jobs["render 100 objects, command 128x96"] = [
        *RAYSOLVE,
        "render",
        str(small),
        "-o",
        str(picture),
        "--size",
        "128x96",
        "--force",
    ]
    here = [PY, str(Path(__file__).resolve()), "--child"]
    jobs["render 1000 objects in-process"] = [*here, "render", str(big)]
    for n in rows:
        jobs[f"check --batch {n} rows"] = [*here, "batch", str(n)]
        jobs[f"check --batch {n} rows, streamed"] = [*here, "stream", str(n)]
    if skip:
        jobs = {k: v for k, v in jobs.items() if k == "import sympy" or not re.search(skip, k)}
    envs = dict.fromkeys(jobs, env)
    if before is not None:  # the same commands of another copy, each right after this one's
        paired: dict[str, list[str]] = {}
        for name, cmd in jobs.items():
            paired[name] = cmd
            if cmd[:3] == RAYSOLVE:
                paired[name + BEFORE] = cmd
                envs[name + BEFORE] = _child_env(before)
            elif cmd[3:4] in (["batch"], ["stream"]):  # the other copy's own child measures it
                paired[name + BEFORE] = [PY, str(before / "benchmarks" / "speed.py"), *cmd[2:]]
                envs[name + BEFORE] = _child_env(before)
        jobs = paired
    cpu: dict[str, list[float]] = {name: [] for name in jobs}
    inner: dict[str, list[dict]] = {name: [] for name in jobs}
    for name, cmd in jobs.items():  # the .pyc files; the file cache
        _cpu(cmd, envs[name])
    for _ in range(runs):
        for name, cmd in jobs.items():
            seconds, out = _cpu(cmd, envs[name])
            cpu[name].append(seconds)
            if "--child" in cmd:
                inner[name].append(json.loads(out.strip().splitlines()[-1]))
    for name in jobs:
        if name == "render 1000 objects in-process":  # the render alone, measured inside
            cpu[name] = [f["cpu_s"] for f in inner[name]]
    base = statistics.median(cpu["import sympy"])
    table: dict[str, dict] = {}
    for name in jobs:
        if name.startswith("check --batch"):
            ms = [f["ms"] for f in inner[name]]
            kb = [f["kb_per_row"] for f in inner[name]]
            table[name] = {
                "ms_per_answer": statistics.median(ms),
                "ms_min": min(ms),
                "kb_per_row": statistics.median(kb),
                "target_ms": BATCH_TARGET_MS,
            }
            if name + BEFORE in jobs:  # round by round, as the commands' ratios below
                theirs = [f["ms"] for f in inner[name + BEFORE]]
                pairs = zip(ms, theirs, strict=True)
                table[name]["paired"] = statistics.median(a / b for a, b in pairs)
            continue
        mine = name.removesuffix(BEFORE)
        target = COMMANDS[mine][1] if mine in COMMANDS else RENDER_TARGETS[mine]
        table[name] = {
            "cpu_s": statistics.median(cpu[name]),
            "ratio": statistics.median(cpu[name]) / base,
            "ratio_min": min(cpu[name]) / base,
            "target": target,
        }
        if name + BEFORE in jobs:  # round by round, this copy's run over the other's, just after
            pairs = zip(cpu[name], cpu[name + BEFORE], strict=True)
            table[name]["paired"] = statistics.median(a / b for a, b in pairs)
    return table


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--rows", default="1000,10000", help="check --batch sizes, comma-separated")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--skip", default="", help="leave out the figures whose name matches")
    ap.add_argument(
        "--before",
        type=Path,
        help="another copy of raysolve (a checkout): its commands too, interleaved with these",
    )
    ap.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        what, value = args.child
        sys.path.insert(0, str(ROOT))
        if what == "render":
            child_render(value)
        else:
            child_batch(int(value), streamed=what == "stream")
        return
    table = measure(args.runs, [int(n) for n in args.rows.split(",") if n], args.skip, args.before)
    load = os.getloadavg()
    if args.json:
        print(json.dumps({"load": load, "runs": args.runs, "table": table}, indent=2))
        return
    print(
        f"{args.runs} rounds, interleaved; CPU time; median (min); "
        f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}"
    )
    print(f"{'what':38} {'CPU':>9} {'× sympy':>15}  target")
    for name, f in table.items():
        if "ms_per_answer" in f:
            ok = "ok" if f["ms_per_answer"] <= f["target_ms"] else "missed"
            print(
                f"{name:38} {f['ms_per_answer']:6.3f} ms/answer ({f['ms_min']:.3f}) "
                f"{f['kb_per_row']:6.2f} KB/row  ≤ {f['target_ms']} ms {ok}"
            )
            continue
        mark = (
            ""
            if f["target"] is None
            else f"≤ {f['target']} " + ("ok" if f["ratio"] <= f["target"] else "missed")
        )
        print(
            f"{name:38} {f['cpu_s'] * 1e3:7.0f}ms {f['ratio']:6.2f} ({f['ratio_min']:.2f})  {mark}"
        )
    paired = {name: f["paired"] for name, f in table.items() if "paired" in f}
    if paired:
        print("this copy / --before, the median of the rounds' ratios (each pair back to back):")
        print("  " + ", ".join(f"{name} {r:.2f}" for name, r in paired.items()))


if __name__ == "__main__":
    main()
