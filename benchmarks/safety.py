"""What hostile inputs cost now (issue 26): the CPU time to refuse or read each, measured.

    python benchmarks/safety.py [--rows 1000000]

Prints, for each case, the CPU seconds raysolve spends and what it answered:
a 20 MB working line (refused by its size before it is read whole), a batch of N rows read
(record by record, so one unclosed quote costs one row), the same batch with one unclosed
quote at its top, and a branching glass scene stopped by the counted render budget.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from typer.testing import CliRunner  # noqa: E402

from solver.classwork.batchio import read_table  # noqa: E402
from solver.cli.app import app  # noqa: E402

#: the reliability tests' glass corridor: four glass walls round the camera, every hit splits
CORRIDOR = (ROOT / "tests" / "data" / "scenes" / "glass-corridor.toml").read_text("utf-8")


def cpu(fn):
    start = time.process_time()
    out = fn()
    return time.process_time() - start, out


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--rows", type=int, default=1_000_000)
    rows = parser.parse_args().rows
    runner = CliRunner()
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder) / "w.txt"
        work.write_bytes(b"t = 2/3" + b"x" * 20_000_000)
        seconds, result = cpu(
            lambda: runner.invoke(app, ["check", "plane-example", "--working", str(work)])
        )
        print(
            f"20 MB working line: {seconds:.2f} s CPU, exit {result.exit_code}: "
            f"{result.stderr.strip()[:90]}"
        )
        body = "".join(f's{i},plane-example,"(5/3, 0, -4/3), behind"\n' for i in range(rows))
        text = "student,exercise,answer\n" + body
        seconds, table = cpu(lambda: read_table(text))
        print(f"{rows:,}-row batch read: {seconds:.2f} s CPU, {len(table.rows):,} rows")
        broken = "student,exercise,answer\n" + 'ann,plane-example,"(5/3\n' + body
        seconds, table = cpu(lambda: read_table(broken))
        print(
            f"the same after one unclosed quote: {seconds:.2f} s CPU, {len(table.rows):,} rows, "
            f"{len(table.problems)} reported bad"
        )
        scene = Path(folder) / "corridor.toml"
        scene.write_text(CORRIDOR, "utf-8")
        os.environ["RAYSOLVE_RENDER_LIMIT"] = "700000"
        seconds, result = cpu(
            lambda: runner.invoke(
                app, ["render", str(scene), "-o", str(Path(folder) / "p.png"), "--size", "80x60"]
            )
        )
        print(
            f"branching scene at 80x60, limit 700,000 tests (595,200 foreseen): "
            f"{seconds:.2f} s CPU, exit {result.exit_code}: {result.stderr.strip()[:70]}"
        )


if __name__ == "__main__":
    main()
