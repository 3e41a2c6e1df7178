"""Reading a class's answers file: the bytes decoded (UTF-8, else what spreadsheets write), the
header checked (the three columns there, no name twice), and every row kept, however odd.

A file that is not UTF-8 is read as UTF-16 (with its byte-order mark), Windows-1252 (cp1252) or
Latin-1, and says which; a cell
longer than :data:`MAX_CELL` characters does not stop the batch: its row is reported bad.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable
from dataclasses import dataclass

from ..errors import RaysolveError

REQUIRED = ("student", "exercise", "answer")
#: the longest cell a row may have (csv's own default limit): a longer one makes its row bad
MAX_CELL = 131_072
#: the encodings tried, in order, and how each is named in the note that says which was used
ENCODINGS = (
    ("utf-8-sig", "UTF-8"),
    ("cp1252", "Windows-1252 (cp1252)"),
    ("latin-1", "Latin-1 (ISO-8859-1)"),
)


class BatchError(RaysolveError):
    """The batch file as a whole cannot be read (no header, a required column missing)."""


@dataclass(frozen=True)
class Table:
    """A batch file read: its columns, each row as (line, cells), and which rows overflowed
    (more cells than the header) or hold a cell that is too long."""

    columns: list[str]
    rows: list[tuple[int, dict[str, str]]]
    overflow: set[int]
    too_long: dict[int, int]
    encoding: str = "UTF-8"


def decode(data: bytes) -> tuple[str, str]:
    """The text of a batch file and the name of the encoding it was read in (a UTF-16 file,
    what a spreadsheet's "Unicode text" is, is known by its byte-order mark)."""
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return data.decode("utf-16"), "UTF-16"
        except UnicodeDecodeError:
            pass
    for codec, name in ENCODINGS:
        try:
            return data.decode(codec), name
        except UnicodeDecodeError:
            continue
    raise AssertionError("latin-1 decodes every byte")  # pragma: no cover


def header(names: Iterable[str]) -> dict[str, str]:
    """The file's column for each required name (case and spaces ignored)."""
    found: dict[str, str] = {}
    for name in names:
        key = (name or "").strip().lower()
        if key in REQUIRED and key not in found:
            found[key] = name
    return found


def _duplicates(columns: list[str]) -> None:
    """Refuse a header that names a column twice (one would silently hide the other)."""
    seen: dict[str, list[int]] = {}
    for i, name in enumerate(columns, 1):
        key = (name or "").strip().lower()
        if key:
            seen.setdefault(key, []).append(i)
    twice = [(columns[cols[0] - 1], cols) for cols in seen.values() if len(cols) > 1]
    if twice:
        said = "; ".join(
            f"{name!r} (columns {', '.join(map(str, cols[:-1]))} and {cols[-1]})"
            for name, cols in twice
        )
        raise BatchError(
            f"the header names a column more than once: {said}; give each column its own name"
        )


def read_table(text: str, encoding: str = "UTF-8") -> Table:
    """The columns and rows of a CSV text with a header row."""
    limit = csv.field_size_limit()
    csv.field_size_limit(max(limit, 1 << 30))  # a long cell is a bad row, not a failed batch
    try:
        return _read(text.lstrip("\ufeff"), encoding)
    except csv.Error as err:
        raise BatchError(f"the batch file cannot be read as CSV: {err}") from None
    finally:
        csv.field_size_limit(limit)


def _read(text: str, encoding: str) -> Table:
    reader = csv.DictReader(io.StringIO(text, newline=""), restkey="\x00extra")
    columns = list(reader.fieldnames or [])
    missing = [n for n in REQUIRED if n not in header(columns)]
    if missing:
        raise BatchError(
            f"the batch file needs a header row with the columns {', '.join(REQUIRED)} "
            f"(in any order); it has no {', '.join(missing)} column{_delimiter_hint(text)}"
        )
    _duplicates(columns)
    rows = []
    overflow: set[int] = set()
    too_long: dict[int, int] = {}
    for cells in reader:
        line = reader.line_num
        extra = cells.pop("\x00extra", None)
        clean = {k: ("" if v is None else v) for k, v in cells.items()}
        if extra:
            clean["extra"] = ",".join(extra)
            overflow.add(line)
        longest = max((len(v) for v in clean.values()), default=0)
        if longest > MAX_CELL:
            too_long[line] = longest
        rows.append((line, clean))
    if overflow and "extra" not in columns:
        columns.append("extra")
    return Table(columns, rows, overflow, too_long, encoding)


def _delimiter_hint(text: str) -> str:
    """A header split by ';' or tabs (a spreadsheet's export) rather than commas: say so."""
    lines = text.splitlines()
    first = lines[0] if lines else ""
    for sep, name in ((";", "';'"), ("\t", "tabs")):
        if sep in first and "," not in first:
            return f" (its header is split by {name}: save the file as CSV with commas)"
    return ""


#: the error of a row with more cells than the header (an answer's commas not in quotes)
UNQUOTED = (
    "this row has more cells than the header: an answer with commas in it must be in double "
    'quotes, as in "(5/3, 0, -4/3), behind"'
)


def too_long(length: int) -> str:
    """The error of a row with a cell longer than :data:`MAX_CELL`."""
    return (
        f"a cell of this row has {length:,} characters, more than the {MAX_CELL:,} a cell may "
        "have, so the row is not checked"
    )
