"""docs/accuracy.md, written from the bench's own JSON: no figure on the page is typed by hand.

    python benchmarks/accuracy_page.py --run -o docs/accuracy.md          # the default plan
    python benchmarks/accuracy_page.py --run --quick -o /tmp/accuracy.md  # the --quick plan
    python benchmarks/accuracy_page.py results.json -o docs/accuracy.md   # a saved run

``--run`` runs ``raysolve bench --json`` in this process (with the load average before and after,
and the versions of the libraries that did the work); a saved file is read as it is. Every
number on the page (the plan, the machine, the load, the summary's ranges and ratios, the
near-tie rungs, the table) is computed here from that JSON.
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import sys
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.to_markdown import markdown  # noqa: E402
from solver.cli.bench import _time  # noqa: E402

LIBRARIES = ("numpy", "sympy", "mpmath", "numba")

INTRO = """# What accuracy costs

*This page is written by `benchmarks/accuracy_page.py` from one run of `raysolve bench --json`;
every figure on it comes from that run's JSON. Regenerate it with
`python benchmarks/accuracy_page.py --run -o docs/accuracy.md`.*

raysolve solves every problem exactly by default. `--mode float` solves it in float64 with the
stable formulas (Ray Tracing Gems ch. 7 for spheres, and the same cancellation-free discriminant
across the axis for cylinders; a slab test safe for 0, −0.0 and rays lying in a face), and says
which of its decisions were within float64's rounding (`mode.uncertain` in the JSON: there its
answer is a best guess). `--mode adaptive` solves it in float64 *with a rigorous error bound on
every number*: where a decision (hit or miss, tangent, which root is first, which face, front or
back, parallel or not, ahead or behind) lies within the bound, that problem climbs a ladder:
the same case analysis in mpmath intervals at {ladder} bits (`mode-adaptive-intervals`, the JSON's
`mode.rung`), and the exact engine only where no interval decides
(`mode-adaptive-fallback-<reason>`). Adaptive's decisions are the exact engine's. An exact tie of
binary numbers is an exact zero in the intervals, so they decide it too; one in decimals (a
tenth is no binary fraction) falls to the exact engine. The exact engine itself decides a sign
with intervals at {precisions} bits before it asks sympy for a proof (only a true zero needs the
proof).
"""

READING = """How to read it. *time / solve* is the median over problems of the best of a few
single-problem runs (sympy's cache emptied before each exact, adaptive and `f64 (solve)` run).
`adaptive` and `f64 (solve)` in that column are one problem through `solve_in_mode`, building the
same result objects and working as the exact engine; `f64 stable`, `f64 naive` and `f32 stable`
are the bare kernels. *rays / s* is one call over the plan's rays. *max rel. error* is against
exact, over the problems whose decisions agree with exact; *wrong* counts wrong decisions;
*fallbacks* counts problems adaptive's float64 bounds handed up; *certified* is the share of
near-tie rays adaptive's float64 intervals decided, and on a `rung …` row the share that rung
decided (its *n* the rays, its *time / solve* what one of them cost there). Each kernel is
scored on what it computes: the box's naive slab test returns t only, so it is scored on hit or
miss, touch and the sign of t, not on faces. The reference is exact (inputs are doubles, so
rationals): rational arithmetic for every decision, mpmath at 60 digits for square roots.
"""

ELSEWHERE = """Other measurements print their own figures when run, and are not quoted here:
`python benchmarks/targets.py` (the three vectorised float64 paths, more repeats and rays than
the bench), `python benchmarks/bench_embree.py` (Embree on triangulated spheres) and, with
numba installed, the bench's `f64 numba` rows. What the hard cases show is asserted by
`tests/test_hard_cases.py` and `tests/test_float_uncertain_props.py`.
"""


def _libraries() -> dict[str, str | None]:
    out: dict[str, str | None] = {}
    for name in LIBRARIES:
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = None
    return out


def run_bench(quick: bool) -> dict:
    """``raysolve bench [--quick] --json`` in this process, with the libraries' versions."""
    from typer.testing import CliRunner

    from solver.cli.app import app

    got = CliRunner().invoke(app, ["bench", "--json", *(["--quick"] if quick else [])])
    if got.exit_code != 0:
        raise SystemExit(got.output)
    data = json.loads(got.stdout)
    data["libraries"] = _libraries()
    return data


def _rows(data: dict, **match) -> list[dict]:
    return [r for r in data["rows"] if all(r.get(k) == v for k, v in match.items())]


def _span(xs: list[float], show) -> str:
    xs = sorted(x for x in xs if x is not None)
    if not xs:
        return "–"
    return show(xs[0]) if show(xs[0]) == show(xs[-1]) else f"{show(xs[0])}–{show(xs[-1])}"


def _ratio(x: float) -> str:
    return f"{x:.2f}×"


def setup(data: dict) -> str:
    from solver.numeric.study import rays_per_second

    plan, m = data["plan"], data["machine"]
    best = inspect.signature(rays_per_second).parameters["repeats"].default
    libs = data.get("libraries") or {}
    shown = ", ".join(f"{k} {v}" for k, v in libs.items() if v) or "not recorded"
    load = m.get("load") or []
    loads = " and ".join(f"{x:.2f}" for x in load) if load else "not recorded"
    return (
        f"Measured by one run of `raysolve bench --json` with the plan {plan['problems']} random "
        f"problems and {plan['ties']} near-tie problems per kind, {plan['rays']} rays for each "
        f"rays-per-second figure (the best of {best} runs, the paths interleaved), each single "
        f"problem the best of {plan['repeats']} runs from cold, the slow engines timed on "
        f"{plan['sample']} problems, seed {data['seed']}; "
        f"{'with' if plan['geometry'] else 'without'} sympy.geometry. The machine: "
        f"{m['cores']} cores, {m['cpu']}, Python {m['python']}; {shown}. The 1-minute load "
        f"average was {loads} (before and after the run); other sessions' work moves single "
        "times, while interleaving keeps the ratios of the vectorised paths steadier.\n"
    )


def summary(data: dict) -> str:
    exact = [r["seconds_per_solve"] for r in _rows(data, mode="exact")]
    lines = [f"- exact: {_span(exact, _time)} a problem (median per workload and kind);"]
    ratios_naive, ratios_adaptive = [], []
    for kind in dict.fromkeys(r["kind"] for r in data["rows"]):
        got = {r["mode"]: r for r in _rows(data, kind=kind, workload="random")}
        stable, naive, ada = (
            got.get(k, {}).get("rays_per_second") for k in ("f64 stable", "f64 naive", "adaptive")
        )
        if stable and naive:
            ratios_naive.append((kind, naive / stable))
        if stable and ada:
            ratios_adaptive.append((kind, stable / ada))
    per_ray = [1 / r["rays_per_second"] for r in _rows(data, mode="f64 stable", workload="random")]
    lines.append(f"- f64 stable: {_span(per_ray, _time)} a ray vectorised;")
    lines.append(
        "- its time against the naive formulas' (stable/naive): "
        + ", ".join(f"{k} {_ratio(x)}" for k, x in ratios_naive)
        + ";"
    )
    lines.append(
        "- adaptive's time against the stable path's (adaptive/stable): "
        + ", ".join(f"{k} {_ratio(x)}" for k, x in ratios_adaptive)
        + ";"
    )
    ada = _rows(data, mode="adaptive")
    wrong = sum(r["wrong_decisions"] or 0 for r in ada)
    n = sum(r["problems"] for r in ada)
    falls = sum(r["fallbacks"] or 0 for r in _rows(data, mode="adaptive", workload="random"))
    randoms = sum(r["problems"] for r in _rows(data, mode="adaptive", workload="random"))
    lines.append(
        f"- adaptive: {wrong} wrong decisions in {n} problems over every workload; "
        f"{falls} fallbacks in {randoms} random problems."
    )
    climbed = _rows(data, workload="near-tie")
    up = {
        name: sum(r["problems"] for r in climbed if r["mode"] == f"rung {name}")
        for name in ("float64", "exact")
    }
    between = sum(
        r["problems"] for r in climbed if r["mode"].startswith("rung interval-")
    )  # fmt: skip
    if between or up["exact"]:
        lines[-1] = lines[-1].removesuffix(".") + ";"
        lines.append(
            f"- adaptive's ladder on the near ties: {up['float64']} rays decided by float64's "
            f"bounds, {between} by the interval rungs, {up['exact']} by the exact engine."
        )
    return "In short, from this run:\n\n" + "\n".join(lines) + "\n"


def rungs(data: dict) -> str:
    """The near-tie workload: how often each rung of adaptive decides and what each costs."""
    head = (
        "| kind | float64 intervals decide | handed up | intervals: rays / s "
        "| exact: time / problem | exact's signs, by rung | every answer right: time / problem |"
        "\n|---|---|---|---|---|---|---|"
    )
    out = [head]
    for kind in dict.fromkeys(r["kind"] for r in _rows(data, workload="near-tie")):
        got = {r["mode"]: r for r in _rows(data, kind=kind, workload="near-tie")}
        ada, exact, both = got.get("adaptive"), got.get("exact"), got.get("adaptive + exact")
        if not ada:
            continue
        n, falls = ada["problems"], ada["fallbacks"] or 0
        out.append(
            f"| {kind} | {n - falls} of {n} ({ada['certified']:.1%}) | {falls} of {n} "
            f"| {ada['rays_per_second']:.3g} | {_time(exact and exact['seconds_per_solve'])} "
            f"| {_signs(exact)} | {_time(both and both['seconds_per_solve'])} |"
        )
    return (
        "**The near-tie workload.** Every near-tie ray sits on, or a hair from, the edge of a "
        "decision. Adaptive decides with float64 intervals where they exclude the tie and hands "
        "the rest up its ladder (the next table). The exact engine, timed here on rays float64 "
        "handed up, decides its own signs by rational arithmetic (p + q√m too), then by "
        f"intervals at {_bits()} bits, then by proof (its signs counted by rung on the problems "
        "it was timed on); *every answer right* is float64's kernel with the exact engine for "
        "every ray handed up, no interval rung between:\n\n" + "\n".join(out) + "\n"
    )


def ladder(data: dict) -> str:
    """The near-tie workload up adaptive's ladder: each rung's share and cost (solver/numeric/
    rungs.py's rows)."""
    from solver.numeric.rungs import RUNGS

    head = "| kind | " + " | ".join(RUNGS) + " | every rung: time / ray | wrong |"
    out = [head, "|---" * (len(RUNGS) + 3) + "|"]
    wrong = n_all = 0
    for kind in dict.fromkeys(r["kind"] for r in _rows(data, workload="near-tie")):
        got = {r["mode"]: r for r in _rows(data, kind=kind, workload="near-tie")}
        cells = [got.get(f"rung {r}") for r in RUNGS]
        total = got.get("ladder (every rung)")
        if total is None or None in cells:
            continue
        bad = sum(c["wrong_decisions"] or 0 for c in cells)
        wrong, n_all = wrong + bad, n_all + total["problems"]
        shown = [
            f"{c['problems']} ({c['certified']:.1%}), {_time(c['seconds_per_solve'])}"
            if c["problems"]
            else "0"
            for c in cells
        ]
        out.append(
            f"| {kind} | " + " | ".join(shown) + f" | {_time(total['seconds_per_solve'])} | {bad} |"
        )
    if len(out) == 2:
        return ""
    return (
        "**Adaptive's ladder on the near-tie workload.** Each near-tie ray that float64's "
        "bounds cannot decide climbs the ladder; a cell is the rays that rung decided (their "
        "share) and what one of them cost there (float64: the kernel's time a ray; an interval "
        "rung: the median time to its answer, the rungs below it included; exact: the median "
        "exact solve from cold plus the rungs it climbed first). The decided rays are scored "
        f"against the exact reference: {wrong} wrong decisions in {n_all} rays.\n\n"
        + "\n".join(out)
        + "\n"
    )


def _signs(row: dict | None) -> str:
    """How many of the exact engine's signs each rung decided (rational, p + q√m, an interval
    at so many bits, a proof) on the problems it was timed on."""
    rungs = (row or {}).get("rungs")
    if not rungs:
        return "–"
    return ", ".join(f"{k} {v}" for k, v in rungs.items())


def _bits() -> str:
    from solver.core.scalar import PRECISIONS

    return ", ".join(str(p) for p in PRECISIONS[:-1]) + f" and {PRECISIONS[-1]}"


def _ladder_bits() -> str:
    from solver.core.intervals import PRECISIONS

    return ", ".join(str(p) for p in PRECISIONS[:-1]) + f" and {PRECISIONS[-1]}"


def page(data: dict) -> str:
    parts = [
        INTRO.format(precisions=_bits(), ladder=_ladder_bits()),
        "## The run\n",
        setup(data),
        "```console\n$ python benchmarks/accuracy_page.py --run -o docs/accuracy.md\n```\n",
        summary(data),
        rungs(data),
        ladder(data),
        "## Every row\n",
        READING,
        markdown(data) + "\n",
        "## Elsewhere\n",
        ELSEWHERE,
    ]
    return "\n".join(parts)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", nargs="?", help="a saved run of raysolve bench --json")
    parser.add_argument("--run", action="store_true", help="run the bench now")
    parser.add_argument("--quick", action="store_true", help="with --run: the --quick plan")
    parser.add_argument("-o", "--output", default="-", help="the page (default: stdout)")
    parser.add_argument("--save", help="with --run: also write the run's JSON here")
    args = parser.parse_args()
    if args.run:
        data = run_bench(args.quick)
        if args.save:
            Path(args.save).write_text(json.dumps(data, indent=1) + "\n")
    elif args.json:
        data = json.loads(Path(args.json).read_text())
    else:
        parser.error("give a saved run's JSON or --run")
    text = page(data)
    if args.output == "-":
        sys.stdout.write(text)
    else:
        Path(args.output).write_text(text)


if __name__ == "__main__":
    os.environ.setdefault("RAYSOLVE_COMMAND_LIMIT", "0")
    main()
