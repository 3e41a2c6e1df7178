"""The issue's speed targets, measured robustly: best of N interleaved runs over 10⁶ rays.

    python benchmarks/targets.py [--rays 1000000] [--repeats 7]

The same interleaved best-of-N timing as ``raysolve bench`` (study.rays_per_second), with
more repeats and only the three vectorised float64 paths. Prints one line per
kind: rays per second of float64 stable, naive and adaptive, and the two ratios of time.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.numeric import study  # noqa: E402


def measure(kind: str, rays: int, repeats: int, seed: int = 4) -> dict:
    big = study.big_batch(kind, rays, np.random.default_rng(seed))
    runs = {
        "stable": lambda: study.float_mode("stable", big),
        "naive": lambda: study.float_mode("naive", big),
        "adaptive": lambda: study.adaptive_mode(big),
    }
    return study.rays_per_second(runs, rays, repeats)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rays", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(
        f"{'kind':<15}{'stable /s':>12}{'naive /s':>12}{'adaptive /s':>13}"
        f"{'stable/naive':>14}{'adaptive/stable':>17}"
    )
    for kind in study.KINDS:
        r = measure(kind, args.rays, args.repeats)
        print(
            f"{kind:<15}{r['stable']:>12.3g}{r['naive']:>12.3g}{r['adaptive']:>13.3g}"
            f"{r['naive'] / r['stable']:>13.2f}×{r['stable'] / r['adaptive']:>16.2f}×"
        )
    print(f"load average after:  {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
