"""A batch file read one row at a time: its header checked and its rows counted in a first
pass that keeps nothing, then each row given with its cells and its error, if any (what
:func:`~solver.classwork.batchio.read_table` reads, without a list of the rows)."""

from __future__ import annotations

import csv
from collections.abc import Iterator
from dataclasses import dataclass

from . import batchio  # its limits read when used (a test may lower them)
from .batchio import BatchError, _header, more_cells, record_cells, records, too_long


@dataclass(frozen=True)
class Opened:
    """A batch file's columns (with 'extra' when a row has more cells than the header), how
    many rows it has, and its rows, read one at a time as (line, cells, error or None)."""

    columns: list[str]
    count: int
    rows: Iterator[tuple[int, dict[str, str], str | None]]


def open_table(text: str, encoding: str = "UTF-8", problems: dict[int, str] | None = None):
    """The batch file's header checked and its rows counted (one pass that keeps nothing), and
    its rows to read one at a time: what :func:`read_table` reads, without keeping the rows."""
    limit = csv.field_size_limit()
    csv.field_size_limit(max(limit, 1 << 30))  # a long cell is a bad row, not a failed batch
    try:
        text = text.lstrip("\ufeff")
        columns, count, overflow = _scan(text)
    except csv.Error as err:
        raise BatchError(f"the batch file cannot be read as CSV: {err}") from None
    finally:
        csv.field_size_limit(limit)
    width = len(columns)
    if overflow and "extra" not in columns:
        columns = [*columns, "extra"]
    return Opened(columns, count, _stream(text, width, dict(problems or {})))


def _scan(text: str) -> tuple[list[str], int, bool]:
    found = records(text)
    columns = _header(found, text)
    count, overflow = 0, False
    for _, line, cells, _ in found:
        if not cells:  # a blank line
            continue
        if count >= batchio.MAX_ROWS:
            raise BatchError(
                f"the batch file has more than {batchio.MAX_ROWS:,} rows (the limit is passed "
                f"at line {line}); split the class into smaller files"
            )
        count += 1
        overflow = overflow or len(cells) > len(columns)
    return columns, count, overflow


def _stream(text: str, width: int, problems: dict[int, str]):
    limit = csv.field_size_limit()
    found = records(text)
    csv.field_size_limit(max(limit, 1 << 30))
    try:
        columns = _header(found, text)
    finally:
        csv.field_size_limit(limit)
    while True:
        csv.field_size_limit(max(limit, 1 << 30))
        try:
            item = next(found, None)
        finally:
            csv.field_size_limit(limit)
        if item is None:
            return
        first, line, cells, whole = item
        if not cells:
            continue
        said, clean, longest = record_cells(columns, first, line, cells, whole, problems)
        if said is None and longest > batchio.MAX_CELL:
            said = too_long(longest)
        if said is None and len(cells) > width:
            said = more_cells(cells, width)
        yield first, clean, said  # a row is named by the line its record starts on
