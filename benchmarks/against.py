"""A warm typed-in solve here against another commit, interleaved in one process.

    python benchmarks/against.py [REV] [--repeats 9] [--n 150]

On a shared machine a figure moves with the load, so this takes REV's ``solver`` package
(``git archive``, as ``solver_rev``), and times the same problems through both, round after
round, alternating. It prints each side's best CPU µs per problem and the ratio REV / here:
the ratio is what to quote, as the load touches both sides alike. REV defaults to ``main``.
"""

from __future__ import annotations

import argparse
import importlib
import io
import os
import random
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from warm_solve import FIELD, NOTES, fresh  # noqa: E402


def _extract(rev: str, into: Path) -> str:
    """REV's solver/, templates/ and exercises/ under ``into``, the package renamed."""
    data = subprocess.run(
        [
            "git",
            "-C",
            str(ROOT),
            "archive",
            rev,
            "solver",
            "templates",
            "exercises",
            "pyproject.toml",
        ],
        capture_output=True,
        check=True,
    ).stdout
    with tarfile.open(fileobj=io.BytesIO(data)) as tar:
        tar.extractall(into, filter="data")
    name = "solver_rev"
    (into / "solver").rename(into / name)
    for path in (into / name).rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        if "solver." in text:
            text = text.replace("from solver.", f"from {name}.").replace(
                "import solver.", f"import {name}."
            )
            path.write_text(text, encoding="utf-8")
    return name


def _time(api, kind: str, problems: list[tuple[str, str]]) -> float:
    start = time.process_time()
    for ray, obj in problems:
        api.solve_text(kind, ray=ray, **{FIELD[kind]: obj})
    return (time.process_time() - start) / len(problems)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rev", nargs="?", default="main")
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--n", type=int, default=150)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        name = _extract(args.rev, Path(tmp))
        sys.path.insert(0, tmp)
        theirs = importlib.import_module(f"{name}.api")
        ours = importlib.import_module("solver.api")
        load = os.getloadavg()
        print(f"here vs {args.rev}: best of {args.repeats}, CPU µs per problem; load {load[0]:.2f}")
        print(f"{'kind':8} {'text':5} {args.rev:>9} {'here':>9} {'ratio':>7}")
        for kind in NOTES:
            ray, obj = NOTES[kind]
            for api in (theirs, ours):
                api.solve_text(kind, ray=ray, **{FIELD[kind]: obj})
            rng = random.Random(2)
            for text in ("same", "new"):
                best = {"theirs": float("inf"), "ours": float("inf")}
                for _ in range(args.repeats):
                    if text == "same":
                        problems = [NOTES[kind]] * args.n
                    else:  # each side gets problems neither has seen, drawn alike
                        problems = [fresh(kind, rng) for _ in range(args.n)]
                    best["theirs"] = min(best["theirs"], _time(theirs, kind, problems))
                    if text == "new":
                        problems = [fresh(kind, rng) for _ in range(args.n)]
                    best["ours"] = min(best["ours"], _time(ours, kind, problems))
                print(
                    f"{kind:8} {text:5} {best['theirs'] * 1e6:9.0f} {best['ours'] * 1e6:9.0f} "
                    f"{best['theirs'] / best['ours']:6.2f}×"
                )


if __name__ == "__main__":
    main()
