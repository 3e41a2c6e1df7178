"""The bench's JSON kept comparable between commits: read a saved run, compare two runs.

A run (``raysolve bench --json``) is a list of rows keyed by (kind, workload, mode). Comparing
two runs pairs the rows by that key and gives, for each, the ratio of speed (rays per second,
or time per solve inverted: above 1 is faster now) and the change of accuracy (wrong decisions,
largest relative error). Speed moves with the machine and its load, so a ratio is flagged only
beyond ±25%; accuracy does not move with the load, so any new wrong decision, or an error ten
times larger, is flagged. ``benchmarks/baseline.json`` is the committed run to compare with.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import RaysolveError

if TYPE_CHECKING:
    from rich.table import Table

SLOWER, FASTER = 0.8, 1.25  # speed ratios beyond these are flagged
ERROR_GROWTH = 10.0  # an error this many times larger is flagged

Key = tuple[str, str, str]


def read_baseline(path: Path) -> dict[str, Any]:
    """A saved ``raysolve bench --json``; a missing or malformed file is one clear error."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RaysolveError(f"--compare: {path} does not exist") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise RaysolveError(f"--compare: {path} is not a bench JSON file ({err})") from None
    if not isinstance(data, dict) or not isinstance(data.get("rows"), list):
        raise RaysolveError(
            f"--compare: {path} has no 'rows' (save one with raysolve bench --json)"
        )
    return data


def _key(row: dict) -> Key:
    return (row["kind"], row["workload"], row["mode"])


def _speed(row: dict) -> float | None:
    """How fast, higher is better: rays per second, else solves per second."""
    if row.get("rays_per_second"):
        return float(row["rays_per_second"])
    if row.get("seconds_per_solve"):
        return 1.0 / float(row["seconds_per_solve"])
    return None


def compare(baseline: dict, current: dict) -> list[dict[str, Any]]:
    """One entry per row key in either run: the speed ratio (now / then), both accuracies,
    and the flags ``slower``, ``faster``, ``accuracy``, ``new`` or ``gone``."""
    old = {_key(r): r for r in baseline["rows"]}
    new = {_key(r): r for r in current["rows"]}
    out = []
    for key in [*new, *(k for k in old if k not in new)]:
        a, b = old.get(key), new.get(key)
        entry: dict[str, Any] = {"key": key, "ratio": None, "flags": []}
        if a is None or b is None:
            entry["flags"].append("new" if a is None else "gone")
            out.append(entry)
            continue
        sa, sb = _speed(a), _speed(b)
        if sa and sb:
            entry["ratio"] = sb / sa
            if entry["ratio"] < SLOWER:
                entry["flags"].append("slower")
            elif entry["ratio"] > FASTER:
                entry["flags"].append("faster")
        entry["wrong"] = (a.get("wrong_decisions"), b.get("wrong_decisions"))
        entry["error"] = (a.get("max_rel_error"), b.get("max_rel_error"))
        if _worse(a, b):
            entry["flags"].append("accuracy")
        out.append(entry)
    return out


def _worse(a: dict, b: dict) -> bool:
    """Whether ``b`` decides wrongly more often than ``a``, or errs ten times more."""
    wa, wb = a.get("wrong_decisions"), b.get("wrong_decisions")
    counted = wa is not None and wb is not None and a["problems"] and b["problems"]
    if counted and wb / b["problems"] > wa / a["problems"]:
        return True
    ea, eb = a.get("max_rel_error"), b.get("max_rel_error")
    if ea is None or eb is None or math.isnan(ea) or math.isnan(eb):
        return False
    return eb > ERROR_GROWTH * max(ea, 1e-300) and eb > 1e-300


def summary(entries: list[dict]) -> dict[str, Any]:
    """The geometric mean of the speed ratios, and how many rows each flag marks."""
    ratios = [e["ratio"] for e in entries if e["ratio"]]
    mean = math.exp(sum(math.log(r) for r in ratios) / len(ratios)) if ratios else None
    flags: dict[str, int] = {}
    for e in entries:
        for f in e["flags"]:
            flags[f] = flags.get(f, 0) + 1
    return {"speed_ratio_geomean": mean, "rows": len(entries), "flags": flags}


def compare_table(baseline: dict, current: dict, name: str) -> Table:
    """The comparison as a rich table: flagged rows first, then the summary in the caption."""
    from rich.table import Table

    entries = compare(baseline, current)
    s = summary(entries)
    then = baseline.get("machine", {})
    t = Table(
        title=f"against {name} ({then.get('cpu', '?')}, load {then.get('load', '?')})",
        caption=(
            f"speed now / then, geometric mean {_ratio(s['speed_ratio_geomean'])} over "
            f"{s['rows']} rows; flagged: {s['flags'] or 'none'}"
        ),
    )
    for col in ("kind", "workload", "mode", "speed now/then", "wrong then→now", "error then→now"):
        t.add_column(col, justify="left" if col in ("kind", "workload", "mode") else "right")
    t.add_column("flag")
    flagged = [e for e in entries if e["flags"]] + [e for e in entries if not e["flags"]]
    for e in flagged:
        wrong = e.get("wrong", (None, None))
        error = e.get("error", (None, None))
        t.add_row(
            *e["key"],
            _ratio(e["ratio"]),
            f"{_int(wrong[0])}→{_int(wrong[1])}",
            f"{_err(error[0])}→{_err(error[1])}",
            ", ".join(e["flags"]),
        )
    return t


def _ratio(x: float | None) -> str:
    return "–" if x is None else f"{x:.2f}×"


def _int(x: int | None) -> str:
    return "–" if x is None else str(x)


def _err(x: float | None) -> str:
    return "–" if x is None else f"{x:.1e}"
