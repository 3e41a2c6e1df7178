"""The bench's JSON rows as the Markdown table the README carries."""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.cli.bench import COLUMNS, _num, _time  # noqa: E402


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
            str(r["problems"]),
        )
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown(json.loads(Path(sys.argv[1]).read_text())))
