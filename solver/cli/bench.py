"""``raysolve bench``: what accuracy costs, measured on this machine in one run.

numpy and the numeric package are imported only when the command runs, so a plain solve never
loads them.
"""

from __future__ import annotations

import io
import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.box import Box
from rich.console import Console  # noqa: F401

from ..fileout import check_outputs, write_atomic
from ..words import ascii_text
from .common import PlainOpt, console, err_console, friendly

if TYPE_CHECKING:
    from rich.console import Group

#: the columns of the bench table, in the terminal and in the README (benchmarks/to_markdown.py)
COLUMNS = (
    "kind",
    "workload",
    "mode",
    "time / solve",
    "rays / s",
    "max rel. error",
    "wrong",
    "fallbacks",
    "certified",
    "n",
)


@dataclass(frozen=True)
class Plan:
    """How much the bench measures: random problems and near-tie problems per kind, rays for
    the rays-per-second figures, and how many problems the slow engines are timed on."""

    problems: int = 2_000
    rays: int = 250_000
    ties: int = 1_000
    sample: int = 10
    geometry: bool = True  # time sympy.geometry's plane intersection (about 0.5 s a problem)
    repeats: int = 3  # a single random problem's time: the best of this many runs


QUICK = Plan(problems=200, rays=20_000, ties=200, sample=3, geometry=False, repeats=1)


def machine() -> dict:
    """Cores and CPU model, as the README quotes them."""
    import platform

    model = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(
                line.split(":", 1)[1].strip() for line in f if line.startswith("model name")
            )
    except (OSError, StopIteration):
        pass
    return {
        "cores": os.cpu_count(),
        "cpu": model,
        "python": platform.python_version(),
        "numba": _version("numba"),
    }


def _version(package: str) -> str | None:
    """An installed package's version, without importing it (None when it is not installed)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(package)
    except PackageNotFoundError:
        return None


def run(plan: Plan, seed: int, progress=None) -> list[dict]:
    """Every row of the study, as dicts (see :class:`solver.numeric.study.Row`)."""
    import numpy as np

    from ..numeric import benchrun, study, ties

    rng = np.random.default_rng(seed)
    rows = []
    total = len(study.KINDS) * 8 + len(ties.KINDS)
    task = progress.add_task("measuring", total=total) if progress else None

    def step(what: str | None = None) -> None:
        if progress and what is None:
            progress.advance(task)
        elif progress:
            progress.update(task, description=what)

    for kind in study.KINDS:  # each kind's entry is in solver/numeric/kinds
        step(f"{kind}: notes' problems")
        rows += [
            r.as_dict()
            for r in benchrun.problem_rows(
                kind, "notes", benchrun.notes_problems(kind), plan.geometry
            )
        ]
        step()
        step(f"{kind}: hard cases")
        rows += [
            r.as_dict()
            for r in benchrun.problem_rows(
                kind, "hard", benchrun.hard_problems(kind), plan.geometry
            )
        ]
        step()
        step(f"{kind}: {plan.problems} random problems")
        rows += [
            r.as_dict()
            for r in benchrun.random_rows(
                kind, plan.problems, plan.rays, rng, step, plan.sample, plan.geometry, plan.repeats
            )
        ]
        if kind in ties.KINDS:
            step(f"{kind}: {plan.ties} near ties")
            rows += [r.as_dict() for r in ties.rows(kind, plan.ties, rng, plan.sample)]
            step()
    return rows


def _time(s: float | None) -> str:
    if s is None:
        return "–"
    for unit, scale in (("s", 1), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if s >= scale:
            return f"{s / scale:.3g} {unit}"
    return f"{s * 1e9:.3g} ns"


def _num(x: float | None, fmt: str = "{:.1e}") -> str:
    return "–" if x is None else fmt.format(x)


#: the terminal table's headers (one table per kind, rows grouped by workload), on two lines
#: where that keeps the table within 80 columns
HEADERS = (
    "mode",
    "time\n/ solve",
    "rays / s",
    "max rel.\nerror",
    "wrong",
    "fall-\nbacks",
    "certified",
    "n",
)
_ASCII_HEAD = Box("    \n    \n -- \n    \n    \n    \n    \n    \n", ascii=True)


def _cells(r: dict) -> list[str]:
    """A row's figures as the table shows them (the mode indented under its workload)."""
    return [
        "  " + r["mode"],
        _time(r["seconds_per_solve"]),
        _num(r["rays_per_second"], "{:.3g}"),
        _num(r["max_rel_error"]),
        _num(r["wrong_decisions"], "{:d}"),
        _num(r["fallbacks"], "{:d}"),
        _share(r.get("certified")),
        str(r["problems"]),
    ]


def table(rows: list[dict], title: str, plain: bool = False) -> Group:
    """The rows as one table per kind, each workload's rows under its name: about 80 columns
    wide. ``plain``: ASCII only (µs as us, – as -)."""
    from rich import box
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    spell = ascii_text if plain else str
    parts: list[Any] = [Text(spell(title))]  # Text: a CPU's name or a note is not markup
    kinds = list(dict.fromkeys(r["kind"] for r in rows))
    for kind in kinds:
        t = Table(
            title=kind,
            title_justify="left",
            box=_ASCII_HEAD if plain else box.SIMPLE_HEAD,
            show_edge=False,
            pad_edge=False,
            padding=(0, 1, 0, 0),  # with the column divider, two spaces between columns
        )
        for col in HEADERS:
            t.add_column(col, justify="left" if col == "mode" else "right")
        mine = [r for r in rows if r["kind"] == kind]
        notes = [f"{r['mode']}: {r['note']}" for r in mine if r.get("note")]  # not installed
        if notes:
            t.caption, t.caption_justify = Text(spell("; ".join(notes))), "left"
        workloads = list(dict.fromkeys(r["workload"] for r in mine))
        for n, workload in enumerate(workloads):
            t.add_row(workload, *[""] * (len(HEADERS) - 1), style=None if plain else "bold")
            group = [r for r in mine if r["workload"] == workload]
            for k, r in enumerate(group):
                last = k == len(group) - 1 and n < len(workloads) - 1
                t.add_row(*(spell(c) for c in _cells(r)), end_section=last)
        parts += ["", t]
    return Group(*parts)


def _share(x: float | None) -> str:
    return "–" if x is None else f"{100 * x:.1f}%"


def plot(rows: list[dict], path: Path, force: bool = False) -> None:
    """Error against time per ray, log–log, one point per kind and mode (random workload)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    for r in rows:
        if r["workload"] != "random" or r["max_rel_error"] is None:
            continue
        cost = 1 / r["rays_per_second"] if r["rays_per_second"] else r["seconds_per_solve"]
        if not cost:
            continue
        err = r["max_rel_error"] or 1e-50  # exact: 0 on a log axis
        ax.scatter(cost, err)
        ax.annotate(f"{r['kind']} {r['mode']}", (cost, err), fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("seconds per ray (vectorised) or per solve")
    ax.set_ylabel("max relative error against exact (exact, 0, plotted at 1e-50)")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format=path.suffix.lstrip(".").lower() or "png")
    write_atomic(path, buf.getvalue(), force=force)  # never over a file without --force


def register(app: typer.Typer) -> None:
    """Add the ``bench`` command to the app."""

    @app.command()
    @friendly(seconds=0)  # a benchmark runs as long as it is asked to
    def bench(
        problems: Annotated[
            int | None, typer.Option(help=f"Random problems per kind [default: {Plan.problems}].")
        ] = None,
        rays: Annotated[
            int | None,
            typer.Option(help=f"Rays for the rays-per-second figures [default: {Plan.rays}]."),
        ] = None,
        ties: Annotated[
            int | None,
            typer.Option(help=f"Near-tie problems per kind [default: {Plan.ties}]."),
        ] = None,
        quick: Annotated[
            bool,
            typer.Option(
                "--quick",
                help=f"A small run (about 5 s): {QUICK.problems} problems, {QUICK.rays} rays, "
                f"{QUICK.ties} near ties per kind.",
            ),
        ] = False,
        seed: Annotated[int, typer.Option(help="Seed of the random workload.")] = 4,
        as_json: Annotated[bool, typer.Option("--json", help="Print the rows as JSON.")] = False,
        plain: PlainOpt = False,
        compare: Annotated[
            Path | None,
            typer.Option(
                "--compare",
                metavar="FILE",
                help="Compare with a saved run of 'raysolve bench --json' "
                "(benchmarks/baseline.json).",
            ),
        ] = None,
        plot_file: Annotated[
            Path | None, typer.Option("--plot", help="Draw error against time (log–log) to FILE.")
        ] = None,
        force: Annotated[bool, typer.Option("--force", help="Overwrite the --plot file.")] = False,
    ) -> None:
        """Measure time and accuracy of exact, adaptive and float modes on this machine.

        Example: raysolve bench --quick --compare benchmarks/baseline.json
        """
        from rich.progress import Progress

        base = QUICK if quick else Plan()
        plan = Plan(
            problems=base.problems if problems is None else problems,
            rays=base.rays if rays is None else rays,
            ties=base.ties if ties is None else ties,
            sample=base.sample,
            geometry=base.geometry,
            repeats=base.repeats,
        )
        if plan.problems < 100 or plan.rays < 1 or plan.ties < 10:
            raise typer.BadParameter(
                "--problems must be at least 100, --rays at least 1 and --ties at least 10"
            )
        check_outputs(plot_file, force=force)  # before the long run
        baseline = _read_baseline(compare) if compare is not None else None
        err = err_console()
        load_before = _load()
        quiet = as_json or not err.is_terminal  # no bar when stderr is piped
        with Progress(console=err, transient=True, disable=quiet) as progress:
            rows = run(plan, seed, progress)
        info = machine()
        info["load"] = [load_before, _load()]
        result = {"machine": info, "plan": asdict(plan), "seed": seed}
        result |= {"problems": plan.problems, "rays": plan.rays, "rows": rows}
        if as_json:
            typer.echo(json.dumps(result, indent=2))
        else:
            title = (
                f"raysolve bench — {info['cores']} cores, {info['cpu']}, Python {info['python']}"
            )
            console(plain).print(table(rows, title, plain))
        if baseline is not None:
            from ..numeric.benchjson import compare_table

            (err if as_json else console(plain)).print(
                compare_table(baseline, result, str(compare))
            )
        if plot_file is not None:
            try:
                plot(rows, plot_file, force)
            except ImportError as e:
                raise typer.BadParameter(
                    "--plot needs matplotlib: pip install 'raysolve[plot]'"
                ) from e


def _load() -> float | None:
    try:
        return os.getloadavg()[0]
    except OSError:
        return None


def _read_baseline(path: Path) -> dict:
    """A saved bench JSON, read before the run (so a bad file fails at once)."""
    from ..errors import RaysolveError
    from ..numeric.benchjson import compare_table, read_baseline

    data = read_baseline(path)
    try:  # its shape, before the long run: compared with itself, as it will be with the run
        compare_table(data, data, str(path))
    except (KeyError, TypeError, AttributeError, ValueError, IndexError) as err:
        raise RaysolveError(
            f"--compare: {path} is not a saved raysolve bench --json: its rows have the wrong "
            f"shape ({type(err).__name__}: {str(err)[:80]}); save one with raysolve bench --json"
        ) from None
    return data
