"""Every output of ``check --batch`` for a fixed set of batches, written to a folder, so two
copies of raysolve (a change and the commit before it) can be compared byte for byte.

Not a test. Run ``python benchmarks/batch_outputs.py OUT`` in each copy (it marks the batches
with that copy's code: run it from the copy's own ``benchmarks/``), then ``diff -r OUT1 OUT2``.
The batches: ``bench_check``'s ``distinct_csv`` (3,000 rows) and ``class_csv`` (2,000), rows
varied from its ``POOL`` and from more answers of every kind (digits bumped, cut, extended,
signs flipped, spacing changed, labels, t values, words), ``tests/data/check/class.csv``, and a
shuffled mix with answers repeating; each with no option and with ``--tolerance 0.01``. For
each: the report CSV, the report JSON, the gradebook, the summary, and every row's verdict as
the library gives it (status, score, codes, every sentence in unicode and ascii, the expected
answer's text, the verdict's JSON).
"""

from __future__ import annotations

import csv
import io
import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_check import POOL, class_csv, distinct_csv  # noqa: E402

from solver.classwork.batch import (  # noqa: E402
    gradebook_csv,
    report_csv,
    report_json,
    run_batch,
    summary,
)

#: more answers of every kind than POOL holds, right and wrong (varied below)
MORE = {
    "plane-example": ["(1.6667, 0, -1.3333), behind", "(5/3, 0, -4/3)", "t = 2/3", "behind"],
    "plane-exercise-1": ["x = 7.5, y = 12.5, z = 0, front", "(7.5, 12.5, 0)", "t = 2.5, front"],
    "box-exercise": ["(2, 1, 0), (5, 4, 3)", "enters (2, 1, 0)", "t = 1, t = 2", "misses"],
    "box-example-1": ["(5, 2, -2)", "touches", "(5, 2, -2), (5, 2, -2)"],
    "sphere-example": ["(-2, 1, 0)", "(-1, 2, 0), (-2, 1, 0)", "t = 1, t = 2", "misses"],
    "sphere-exercise-i": ["t = -0.5, t = 2", "(2.5, 2.5, 2), (-0.5, -0.5, -4)", "t = 2"],
    "sphere-exercise-ii": ["(0, 0, 1)", "touches at (0, 0, -1)", "misses"],
    "reflect-example": ["(0.41, -0.41, 0.82)", "(0.4082, -0.4082, 0.8165)", "(1, -1, 2)"],
    "reflect-exercise": ["(0.1, -0.7071, 0.7)", "(0.10, -0.71, 0.70)", "(1, -7, 7)"],
    "reflect-sphere-example-1": ["(4, 0, 0), (0.577, -0.577, -0.577)", "(4, 0, 0)"],
    "reflect-sphere-example-2": ["(-2, -2, 7), (-0.38, -0.914, -0.141)", "(-0.38, -0.91, -0.14)"],
    "normal-example-2": ["(0, 0.6, 0.8)", "(0, 3, 4)", "(0, 0.60, 0.80), (0, 3, 4)"],
}


def _vary(text: str, rng: random.Random) -> str:
    """The answer with one of its digits bumped, cut, extended, its sign flipped or its spacing
    changed (or as it is)."""
    digits = [i for i, c in enumerate(text) if c.isdigit()]
    how = rng.randrange(7)
    if not digits or how == 0:
        return text
    i = rng.choice(digits)
    if how == 1:
        return text[:i] + str((int(text[i]) + 1) % 10) + text[i + 1 :]
    if how == 2:
        return text[:i] + text[i + 1 :] if len(digits) > 1 else text
    if how == 3:
        return text[: i + 1] + str(rng.randrange(10)) + text[i + 1 :]
    if how == 4:
        return text[:i] + "-" + text[i:] if text[i - 1 : i] != "-" else text[: i - 1] + text[i:]
    if how == 5:
        return text.replace(", ", ",") if ", " in text else text.replace(",", " , ")
    return text[: i + 1] + ".5" + text[i + 1 :] if "." not in text[i:] else text


def varied_csv(n: int, rng: random.Random) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["student", "exercise", "answer"])
    ids = sorted(set(POOL) | set(MORE))
    for i in range(n):
        ex = rng.choice(ids)
        base = rng.choice(POOL.get(ex, []) + MORE.get(ex, []))
        w.writerow([f"s{i % 97}", ex, _vary(base, rng)])
    return out.getvalue()


def batches() -> dict[str, str]:
    rng = random.Random(24)
    found = {
        "distinct": distinct_csv(3000, random.Random(5)),
        "class": class_csv(2000, random.Random(1)),
        "varied": varied_csv(3000, rng),
        "data": (ROOT / "tests/data/check/class.csv").read_text(encoding="utf-8"),
    }
    lines = [ln for k in ("distinct", "class", "varied") for ln in found[k].splitlines()[1:]]
    rng.shuffle(lines)
    found["mixed"] = "student,exercise,answer\n" + "\n".join(lines[:6000]) + "\n"
    return found


def verdict_lines(batch) -> str:
    from solver.check.feedback import expected_text, sentences

    out = []
    for row in batch.rows:
        v = row.verdict
        item = [row.line, row.status, row.error, row.feedback, row.expected]
        if v is not None:
            item += [
                str(v.score),
                v.share,
                list(v.codes),
                sentences(v, "ascii", expected=expected_text(v, "ascii")),
                expected_text(v, "ascii"),
            ]
        out.append(json.dumps(item, ensure_ascii=False))
    return "\n".join(out) + "\n"


def main() -> None:
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    for name, text in batches().items():
        for tol in (None, 0.01):
            tag = f"{name}-{'default' if tol is None else 'tol'}"
            batch = run_batch(text, tol, row_seconds=0, batch_seconds=0)
            (out / f"{tag}.report.csv").write_text(report_csv(batch), encoding="utf-8")
            (out / f"{tag}.report.json").write_text(report_json(batch), encoding="utf-8")
            (out / f"{tag}.gradebook.csv").write_text(gradebook_csv(batch), encoding="utf-8")
            shown = json.dumps(summary(batch), indent=1, ensure_ascii=False, default=str)
            (out / f"{tag}.summary.json").write_text(shown, encoding="utf-8")
            (out / f"{tag}.verdicts.jsonl").write_text(verdict_lines(batch), encoding="utf-8")
    print(f"written to {out}")


if __name__ == "__main__":
    main()
