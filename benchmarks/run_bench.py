"""Run ``raysolve bench`` from a checkout (the same command, on its own Typer app).

python benchmarks/run_bench.py bench --json > benchmarks/baseline.json
python benchmarks/to_markdown.py benchmarks/baseline.json
"""

from __future__ import annotations

import sys
from pathlib import Path

import typer

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.cli.bench import register  # noqa: E402

app = typer.Typer(add_completion=False)


@app.callback()
def _root() -> None:
    """raysolve benchmarks."""


register(app)

if __name__ == "__main__":
    app()
