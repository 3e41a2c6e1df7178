"""The bench's JSON rows as the Markdown table docs/accuracy.md carries.

python benchmarks/to_markdown.py benchmarks/baseline.json [--workload near-tie]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.cli.bench import COLUMNS, _num, _share, _time  # noqa: E402


def markdown(data: dict) -> str:
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in data["rows"]:
        cells = (
            r["kind"],
            r["workload"],
            r["mode"],
            _time(r["seconds_per_solve"]),
            r.get("note") or _num(r["rays_per_second"], "{:.3g}"),
            _num(r["max_rel_error"]),
            _num(r["wrong_decisions"], "{:d}"),
            _num(r["fallbacks"], "{:d}"),
            _share(r.get("certified")),
            str(r["problems"]),
        )
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    data = json.loads(Path(sys.argv[1]).read_text())
    if len(sys.argv) > 3 and sys.argv[2] == "--workload":
        data = dict(data, rows=[r for r in data["rows"] if r["workload"] == sys.argv[3]])
    print(markdown(data))
