"""Time the scene renderer (not a test): the sample scene at 320×240, assembled from the effects
the scene calls for versus every effect on every hit; and a matte-only scene both ways. Then the
many-object scenes of ``speed.py`` (``--objects``), each at ``--many-size``: CPU time of loading
the file (the first load in this process, before the parser's cache knows its equations), of
the first picture (the tracer's set-up, its float forms and bounding boxes, included) and of a
picture once set up (best of ``--repeat``).

    python benchmarks/bench_scene.py [--size 320x240] [--repeat 5] [--objects 100,1000]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # run from a checkout

from solver.resources import exercises_dir  # noqa: E402
from solver.scene import Counts, load_scene, parse_scene, parse_size  # noqa: E402
from solver.scene.picture import render  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from speed import scene_text  # noqa: E402  (the scenes speed.py times)

MATTE = """
name = "matte only"
[camera]
eye = "(0, 1, 6)"
look_at = "(0, 1, 0)"
[[object]]
plane = "y = 0"
[[object]]
sphere = "(x + 1)^2 + (y - 1)^2 + z^2 = 1"
[[object]]
sphere = "(x - 1.2)^2 + (y - 0.8)^2 + (z - 1.5)^2 = 0.64"
[[object]]
box = "(-0.5, 0, -3) to (0.5, 1, -2)"
"""


def best_of(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def cpu(fn) -> float:
    start = time.process_time()
    fn()
    return time.process_time() - start


def many(counts: list[int], size: tuple[int, int], repeat: int) -> None:
    """Load and draw speed.py's scenes of ``counts`` objects: CPU seconds of each step."""
    with tempfile.TemporaryDirectory() as tmp:
        for n in counts:
            path = Path(tmp) / f"objects-{n}.toml"
            path.write_text(scene_text(n))
            load = cpu(lambda p=path: load_scene(p))
            sc = load_scene(path)
            first = cpu(lambda sc=sc: render(sc, size))
            again = min(cpu(lambda sc=sc: render(sc, size)) for _ in range(repeat))
            print(
                f"  {n} objects at {size[0]}x{size[1]}: load {load:6.3f} s (first), "
                f"first picture {first:6.3f} s, then {again:6.3f} s (CPU, best of {repeat})"
            )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--objects", default="100,1000", help="speed.py's scenes, comma-separated")
    ap.add_argument("--many-size", default="128x96", help="their picture's size")
    args = ap.parse_args()
    size = parse_size(args.size)
    scenes = {
        "sample (mirror, glass+fresnel, box, plane, 1 light, 4 bounces)": load_scene(
            exercises_dir() / "scenes" / "sample.toml"
        ),
        "matte only, no light": parse_scene(MATTE),
    }
    print(f"{size[0]}x{size[1]}, best of {args.repeat}")
    for name, sc in scenes.items():
        for everything in (False, True):
            counts = Counts()
            render(sc, size, counts, everything)
            seconds = best_of(
                lambda sc=sc, e=everything: render(sc, size, Counts(), e), args.repeat
            )
            label = "every effect on every hit" if everything else "only the effects called for"
            effects = {k: v for k, v in counts.effects().items() if v}
            print(
                f"  {name:<62} {label:<28} {seconds:6.3f} s  "
                f"intersection tests {counts['intersection']:>9}  {effects}"
            )
    counts = [int(n) for n in args.objects.split(",") if n]
    if counts:
        print("speed.py's scenes of many objects (a floor, spheres and boxes, a few mirrors):")
        many(counts, parse_size(args.many_size), args.repeat)


if __name__ == "__main__":
    main()
