"""``raysolve bench``: what accuracy costs, measured on this machine in one run.

numpy and the numeric package are imported only when the command runs, so a plain solve never
loads them.
"""

from __future__ import annotations

import io
import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console

from ..fileout import refuse_existing, write_atomic
from .common import friendly

if TYPE_CHECKING:
    from rich.table import Table

KINDS = ("plane", "box", "sphere", "reflect", "reflect-sphere")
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
    "n",
)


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


def run(problems: int, rays: int, seed: int, progress=None) -> list[dict]:
    """Every row of the study, as dicts (see :class:`solver.numeric.study.Row`)."""
    import numpy as np

    from ..numeric import benchrun

    rng = np.random.default_rng(seed)
    rows = []
    task = progress.add_task("measuring", total=len(KINDS) * 8) if progress else None

    def tick() -> None:
        if progress:
            progress.advance(task)

    for kind in KINDS:
        if progress:
            progress.update(task, description=f"{kind}: notes' problems")
        rows += [
            r.as_dict() for r in benchrun.problem_rows(kind, "notes", benchrun.notes_problems(kind))
        ]
        tick()
        if progress:
            progress.update(task, description=f"{kind}: hard cases")
        rows += [
            r.as_dict() for r in benchrun.problem_rows(kind, "hard", benchrun.hard_problems(kind))
        ]
        tick()
        if progress:
            progress.update(task, description=f"{kind}: {problems} random problems")
        rows += [r.as_dict() for r in benchrun.random_rows(kind, problems, rays, rng, tick)]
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


def table(rows: list[dict], title: str) -> Table:
    from rich.table import Table

    t = Table(title=title)
    for col in COLUMNS:
        t.add_column(col, justify="left" if col in ("kind", "workload", "mode") else "right")
    for r in rows:
        t.add_row(
            r["kind"],
            r["workload"],
            r["mode"],
            _time(r["seconds_per_solve"]),
            r.get("note") or _num(r["rays_per_second"], "{:.3g}"),  # "not installed (…)"
            _num(r["max_rel_error"]),
            _num(r["wrong_decisions"], "{:d}"),
            _num(r["fallbacks"], "{:d}"),
            str(r["problems"]),
        )
    return t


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
        problems: Annotated[int, typer.Option(help="Random problems per kind.")] = 10_000,
        rays: Annotated[
            int, typer.Option(help="Rays for the rays-per-second figures.")
        ] = 1_000_000,
        seed: Annotated[int, typer.Option(help="Seed of the random workload.")] = 4,
        as_json: Annotated[bool, typer.Option("--json", help="Print the rows as JSON.")] = False,
        plot_file: Annotated[
            Path | None, typer.Option("--plot", help="Draw error against time (log–log) to FILE.")
        ] = None,
        force: Annotated[bool, typer.Option("--force", help="Overwrite the --plot file.")] = False,
    ) -> None:
        """Measure time and accuracy of exact, adaptive and float modes on this machine.

        Example: raysolve bench --problems 10000 --rays 1000000 --plot cost.png
        """
        from rich.progress import Progress

        if problems < 100 or rays < 1:
            raise typer.BadParameter("--problems must be at least 100 and --rays at least 1")
        refuse_existing(plot_file, force=force)  # before the long run
        err = Console(stderr=True)
        quiet = as_json or not err.is_terminal  # no bar when stderr is piped
        with Progress(console=err, transient=True, disable=quiet) as progress:
            rows = run(problems, rays, seed, progress)
        info = machine()
        if as_json:
            typer.echo(
                json.dumps(
                    {"machine": info, "problems": problems, "rays": rays, "rows": rows}, indent=2
                )
            )
        else:
            title = (
                f"raysolve bench — {info['cores']} cores, {info['cpu']}, Python {info['python']}"
            )
            Console().print(table(rows, title))
        if plot_file is not None:
            try:
                plot(rows, plot_file, force)
            except ImportError as e:
                raise typer.BadParameter(
                    "--plot needs matplotlib: pip install 'raysolve[plot]'"
                ) from e
