"""A batch streams its rows: the report written as they are checked is the report of the batch
that keeps them, and memory per row does not grow with the rows (#26)."""

from __future__ import annotations

import json
import tracemalloc

from solver.check.settings import NO_COURSE
from solver.classwork.batch import run_batch, stream_batch
from solver.classwork.report import (
    gradebook_csv,
    report_csv,
    report_csv_lines,
    report_json,
    report_json_chunks,
    summary,
)

ANSWERS = {
    "plane-example": ['"(5/3, 0, -4/3), behind"', '"(1.67, 0, -1.33), front"', "=1+1", ""],
    "box-exercise": ['"enters (2, 1, 0) leaves (5, 4, 3)"', '"(5, 4, 3), (2, 1, 0)"'],
    "sphere-example": ['"(-1, 2, 0)"', '"(-2, 1, 0), (-1, 2, 0)"'],
    "nope-7": ['"(0, 2, 1)"'],
}


def _class(rows: int, students: int = 7) -> bytes:
    """``rows`` answers of ``students`` students, repeated: right, wrong, not read, missing,
    bad (an unknown exercise, an open quote, too many cells)."""
    names = list(ANSWERS)
    out = ["student,exercise,answer"]
    for i in range(rows):
        ex = names[i % len(names)]
        answers = ANSWERS[ex]
        out.append(f"s{i % students},{ex},{answers[(i // len(names)) % len(answers)]}")
    out.insert(5, 'bad,plane-example,"(1, 2')
    out.insert(9, "odd,plane-example,(1, 0, 0),x")
    return ("\n".join(out) + "\n").encode()


def test_the_streamed_report_is_the_kept_batchs_report_byte_for_byte() -> None:
    data = _class(120)
    kept = run_batch(data, batch_seconds=0)
    batch, rows = stream_batch(data, batch_seconds=0)
    assert batch.rows == [] and not batch.kept
    assert "".join(report_csv_lines(batch, rows)) == report_csv(kept)
    assert batch.rows == []  # nothing was kept
    assert gradebook_csv(batch) == gradebook_csv(kept)
    assert summary(batch) == summary(kept)
    assert batch.exit_code == kept.exit_code == 2
    batch, rows = stream_batch(data, batch_seconds=0)
    text = "".join(report_json_chunks(batch, rows))
    assert text == report_json(kept)
    assert json.loads(text)["summary"]["rows"] == 122


def test_an_empty_batch_streams_the_same_json() -> None:
    data = b"student,exercise,answer\n"
    batch, rows = stream_batch(data)
    assert "".join(report_json_chunks(batch, rows)) == report_json(run_batch(data))


def test_the_attempts_rule_is_the_same_streamed() -> None:
    """Repeated answers counted by each rule from the per-pair aggregates, as from the rows."""
    data = _class(60, students=3)
    for rule in ("best", "last", "first", "mean"):
        course = type(NO_COURSE)(**{**vars(NO_COURSE), "attempts": rule})
        kept = run_batch(data, course=course, batch_seconds=0)
        batch, rows = stream_batch(data, course=course, batch_seconds=0)
        for _ in rows:
            pass
        assert kept.repeated > 0
        assert summary(batch) == summary(kept)
        assert gradebook_csv(batch) == gradebook_csv(kept)


def _peak(rows: int) -> int:
    data = _class(rows)
    tracemalloc.start()
    try:
        batch, found = stream_batch(data, batch_seconds=0)
        written = sum(len(line) for line in report_csv_lines(batch, found))
        assert written > rows * 20
        gradebook_csv(batch)
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_memory_per_row_does_not_grow_with_the_rows() -> None:
    """Ten times the rows of the same class: the peak grows by the file's text alone (about
    40 bytes a row here), not by rows kept (about 600 bytes a row when they were)."""
    _peak(200)  # the checker's caches warmed
    small, large = _peak(2_000), _peak(20_000)
    per_row = (large - small) / 18_000
    assert per_row < 150, f"{per_row:.0f} bytes a row"


def test_a_line_break_of_unicode_in_a_cell_stays_in_its_json_line() -> None:
    """U+0085 and U+2028 are line breaks to str.splitlines: the streamed JSON indents at \\n
    alone, so the report is still json.dumps' own."""
    data = 'student,exercise,answer\nx\u0085y,plane-example,"\u2028(1, 0, 0)"\n'.encode()
    batch, rows = stream_batch(data)
    text = "".join(report_json_chunks(batch, rows))
    assert text == report_json(run_batch(data))
    assert json.loads(text)["rows"][0]["cells"]["student"] == "x\u0085y"


def test_json_on_stdout_streamed_is_print_jsons_document(tmp_path, capsys) -> None:
    """``check --batch --json``: the rows spooled to a file, the document printed from it is
    byte for byte print_json's of the kept batch."""
    from solver.classwork.report import report_object
    from solver.cli.batchjson import Spool
    from solver.cli.common import print_json

    data = _class(40) + "ann,plane-example,\u202e(1; 0)\n".encode()
    batch, rows = stream_batch(data, batch_seconds=0)
    spool = Spool()
    for _ in spool.tee(rows):
        pass
    spool.print(batch)
    streamed = capsys.readouterr().out
    print_json(report_object(run_batch(data, batch_seconds=0)))
    assert streamed == capsys.readouterr().out
    assert "\\u202e" in streamed and json.loads(streamed)["summary"]["rows"] == 43
