"""Reading a class's answers file: the bytes decoded (UTF-8, else what spreadsheets write), the
header checked (the three columns there, no name twice), and every row kept, however odd.

A file that is not UTF-8 is read as UTF-16 or UTF-32 (with a byte-order mark, or known by its
zero bytes without one), Windows-1252 (cp1252) or Latin-1, and says which. The encoding is the
file's: a UTF-8 file with a row in another encoding keeps UTF-8 and reports that row bad,
rather than reading every name wrongly. Each record is read on its own, so a quote left open
costs its row, not the rest of the file; a cell longer than :data:`MAX_CELL` characters does
not stop the batch either: its row is reported bad.
"""

from __future__ import annotations

import csv
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

from ..errors import RaysolveError
from ..words import message

REQUIRED = ("student", "exercise", "answer")
#: the longest cell a row may have (csv's own default limit): a longer one makes its row bad
MAX_CELL = 131_072
#: the lines one record may span (a quoted answer with line breaks in it); a quote still open
#: after them was never closed, and costs its own row only
MAX_RECORD_LINES = 20
#: the bytes and the rows of one batch file (``check --batch``): a million answers
MAX_BATCH_BYTES = 256 * 2**20
MAX_ROWS = 1_000_000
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
    #: rows that cannot be read as the rest of the file (an open quote, another encoding)
    problems: dict[int, str] = field(default_factory=dict)


def decode(data: bytes) -> tuple[str, str]:
    """The text of a batch file and the name of the encoding it was read in (a UTF-16 file,
    what a spreadsheet's "Unicode text" is, is known by its byte-order mark)."""
    text, name, _ = decode_rows(data)
    return text, name


def decode_rows(data: bytes) -> tuple[str, str, dict[int, str]]:
    """The text of a batch file, the name of its encoding, and the lines (1-based) that are
    not in it: in a UTF-8 file, each line that is not UTF-8 is read as Windows-1252 so that it
    can be shown, and reported (its row is bad), instead of the whole file being read as
    Windows-1252 and every UTF-8 name garbled."""
    wide = _wide(data)
    if wide is not None:
        codec, name = wide
        try:
            return data.decode(codec), name, {}
        except UnicodeDecodeError:
            pass
    try:
        return data.decode("utf-8-sig"), "UTF-8", {}
    except UnicodeDecodeError:
        pass
    lines = data.split(b"\n")
    good = [ln for ln in lines if not ln.isascii() and _utf8(ln)]
    if good:  # some lines are UTF-8 beyond ASCII: the file is UTF-8, the others are wrong
        bad: dict[int, str] = {}
        out = []
        for n, ln in enumerate(lines, 1):
            if _utf8(ln):
                out.append(ln.decode("utf-8-sig" if n == 1 else "utf-8"))
                continue
            out.append(ln.decode("cp1252", errors="replace"))
            bad[n] = _not_utf8(ln)
        return "\n".join(out), "UTF-8", bad
    for codec, name in ENCODINGS[1:]:
        try:
            return data.decode(codec), name, {}
        except UnicodeDecodeError:
            continue
    raise AssertionError("latin-1 decodes every byte")  # pragma: no cover


def _utf8(line: bytes) -> bool:
    try:
        line.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return True


def _not_utf8(line: bytes) -> str:
    try:
        line.decode("utf-8")
    except UnicodeDecodeError as err:
        where, byte = err.start + 1, line[err.start]
    return (
        f"this row is not UTF-8 like the rest of the file (the byte 0x{byte:02x} at byte "
        f"{where}; Windows-1252 or Latin-1?), so its names and answer cannot be trusted: save "
        "the file again as UTF-8"
    )


#: byte-order marks, longest first (UTF-32's begins like UTF-16's)
_BOMS = (
    (b"\xff\xfe\x00\x00", "utf-32", "UTF-32"),
    (b"\x00\x00\xfe\xff", "utf-32", "UTF-32"),
    (b"\xff\xfe", "utf-16", "UTF-16"),
    (b"\xfe\xff", "utf-16", "UTF-16"),
)


def _wide(data: bytes) -> tuple[str, str] | None:
    """UTF-16 or UTF-32, by its byte-order mark or, without one, by where its zero bytes are
    (a CSV is mostly ASCII: every other byte, or three in four, is zero)."""
    for bom, codec, name in _BOMS:
        if data.startswith(bom):
            return codec, name
    sample = data[:4096]
    if len(sample) < 4 or b"\x00" not in sample:
        return None
    size = len(sample) // 4 * 4
    sample = sample[:size]

    def zeros(start: int, step: int) -> float:
        part = sample[start::step]
        return part.count(0) / max(len(part), 1)

    if zeros(1, 4) > 0.9 and zeros(2, 4) > 0.9 and zeros(3, 4) > 0.9 and zeros(0, 4) < 0.5:
        return "utf-32-le", "UTF-32 (little-endian, no byte-order mark)"
    if zeros(0, 4) > 0.9 and zeros(1, 4) > 0.9 and zeros(2, 4) > 0.9 and zeros(3, 4) < 0.5:
        return "utf-32-be", "UTF-32 (big-endian, no byte-order mark)"
    if zeros(1, 2) > 0.6 and zeros(0, 2) < 0.2:
        return "utf-16-le", "UTF-16 (little-endian, no byte-order mark)"
    if zeros(0, 2) > 0.6 and zeros(1, 2) < 0.2:
        return "utf-16-be", "UTF-16 (big-endian, no byte-order mark)"
    return None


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


def read_table(text: str, encoding: str = "UTF-8", problems: dict[int, str] | None = None) -> Table:
    """The columns and rows of a CSV text with a header row; ``problems`` are lines already
    known to be bad (another encoding), whose rows are reported so."""
    limit = csv.field_size_limit()
    csv.field_size_limit(max(limit, 1 << 30))  # a long cell is a bad row, not a failed batch
    try:
        return _read(text.lstrip("\ufeff"), encoding, dict(problems or {}))
    except csv.Error as err:
        raise BatchError(f"the batch file cannot be read as CSV: {err}") from None
    finally:
        csv.field_size_limit(limit)


#: the error of a row whose double quote is never closed (or stands where CSV allows none)
OPEN_QUOTE = (
    "this row has a double quote that is never closed (or one in the middle of a cell): a cell "
    'is quoted whole, as in "(5/3, 0, -4/3), behind"; the rows after it are read as usual'
)


class _RunsOn(Exception):
    """A record has run past :data:`MAX_RECORD_LINES` lines: its quote was never closed."""


class _Lines:
    """The lines of a CSV text fed to one csv reader, counting where each record begins; the
    lines of the record being read are kept, so that reading can go back to its second line."""

    def __init__(self, source: Iterator[str], back: list[str], start: int) -> None:
        self.source, self.back = source, back  # ``back``: lines to read again, the next last
        self.at = self.begins = start  # the next line to give; the line the record began on
        self.taken: list[str] = []

    def __iter__(self) -> _Lines:
        return self

    def __next__(self) -> str:
        line = self.back.pop() if self.back else next(self.source)
        if self.at - self.begins >= MAX_RECORD_LINES:
            self.back.append(line)
            raise _RunsOn
        self.at += 1
        self.taken.append(line)
        return line

    def done(self) -> None:
        """The record read: the next begins here."""
        self.begins = self.at
        self.taken.clear()


def records(text: str) -> Iterator[tuple[int, int, list[str], bool]]:
    """Each CSV record of ``text`` as (first line, last line, cells, read whole), one at a time
    (the lines are read as they come: no list of them is made).

    A quote left open (the record would run past :data:`MAX_RECORD_LINES` lines, or to the end
    of the file, or into a quote where CSV allows none) makes its first line a record of its
    own, read as far as it goes and marked not whole, and reading goes on at the next line: one
    bad quote costs one row, not the rest of the file.
    """
    source = (m.group() for m in _LINE.finditer(text))  # as io.StringIO(newline="") splits
    back: list[str] = []
    start = 0
    while True:
        feed = _Lines(source, back, start)
        try:
            for cells in csv.reader(feed, strict=True):
                yield feed.begins + 1, feed.at, cells, True
                feed.done()
            return
        except (csv.Error, _RunsOn) as err:
            first = feed.begins
            one_line = feed.at - first <= 1 and "unexpected end of data" not in str(err)
            if not feed.taken:  # pragma: no cover - a record's error comes after its first line
                return
            cells = next(csv.reader([feed.taken[0].rstrip("\r\n")]), [])
            yield first + 1, first + 1, cells, one_line  # a stray quote in one line: csv's way
            back.extend(reversed(feed.taken[1:]))
            start = first + 1


#: a line and its end, as a file opened with ``newline=""`` reads it (\n, \r or \r\n); not
#: io.StringIO, which copies the text at four bytes a character
_LINE = re.compile(r"[^\r\n]*(?:\r\n?|\n)|[^\r\n]+")


def _header(found: Iterator[tuple[int, int, list[str], bool]], text: str) -> list[str]:
    if not text.strip():  # nothing at all, or blank lines only: no header is missing, no row
        raise BatchError(message("batch-empty"))
    columns: list[str] = []
    for _, _, cells, _ in found:
        if cells:  # the header: the first record with anything in it
            columns = list(cells)
            break
    missing = [n for n in REQUIRED if n not in header(columns)]
    if missing:
        raise BatchError(
            f"the batch file needs a header row with the columns {', '.join(REQUIRED)} "
            f"(in any order); it has no {', '.join(missing)} column{_delimiter_hint(text)}"
        )
    _duplicates(columns)
    return columns


def _read(text: str, encoding: str, problems: dict[int, str]) -> Table:
    found = records(text)
    columns = _header(found, text)
    rows = []
    overflow: set[int] = set()
    too_long: dict[int, int] = {}
    bad: dict[int, str] = {}
    width = len(columns)
    for first, line, cells, whole in found:
        if not cells:  # a blank line
            continue
        if len(rows) >= MAX_ROWS:
            raise BatchError(
                f"the batch file has more than {MAX_ROWS:,} rows (the limit is passed at line "
                f"{line}); split the class into smaller files"
            )
        said, clean, longest = record_cells(columns, first, line, cells, whole, problems)
        if len(cells) > width:  # a row is named by the line its record starts on
            overflow.add(first)
        if longest > MAX_CELL:
            too_long[first] = longest
        if said:
            bad[first] = said
        rows.append((first, clean))
    if overflow and "extra" not in columns:
        columns.append("extra")
    return Table(columns, rows, overflow, too_long, encoding, bad)


def record_cells(
    columns: list[str],
    first: int,
    line: int,
    cells: list[str],
    whole: bool,
    problems: dict[int, str] | None,
) -> tuple[str | None, dict[str, str], int]:
    """One record as its row's cells by column: what is wrong with its reading (an encoding
    problem on its lines, an unclosed quote) or None, the cells (missing ones blank, extra ones
    joined in an 'extra' column) and the length of its longest cell."""
    said = _said(problems, first, line) if problems else None
    if not whole:
        said = said or OPEN_QUOTE
    clean = dict(zip(columns, cells, strict=False))
    width = len(columns)
    if len(cells) < width:
        clean.update(dict.fromkeys(columns[len(cells) :], ""))
    elif len(cells) > width:
        clean["extra"] = ",".join(cells[width:])
    return said, clean, max(map(len, clean.values()), default=0)


def _said(problems: dict[int, str], first: int, last: int) -> str | None:
    """The problem known on any line of a record, if any."""
    return next((problems[n] for n in range(first, last + 1) if n in problems), None)


def _delimiter_hint(text: str) -> str:
    """A header split by ';' or tabs (a spreadsheet's export) rather than commas: say so."""
    lines = text.splitlines()
    first = lines[0] if lines else ""
    for sep, name in ((";", "';'"), ("\t", "tabs")):
        if sep in first and "," not in first:
            return f" (its header is split by {name}: save the file as CSV with commas)"
    return ""


def more_cells(cells: list[str], width: int) -> str:
    """The error of a row with more cells than the header's ``width``: how many each has, and
    the advice to quote the answer only when an unquoted comma is the likely cause."""
    if _cut_at_commas(cells, width):
        return message("batch-more-cells-unquoted")
    return message("batch-more-cells", cells=len(cells), width=width)


def _cut_at_commas(cells: list[str], width: int) -> bool:
    """Whether a row's cells look like an answer cut at its unquoted commas: a cell whose
    brackets do not balance ('(5/3', ' -4/3)'), or a cell past the header's that begins with a
    space (', behind', typed by hand). A quoted answer beside one cell too many is neither."""
    if any(c.count(o) != c.count(e) for c in cells for o, e in ("()", "[]", "{}")):
        return True
    return any(c[:1].isspace() for c in cells[width:])


def too_long(length: int) -> str:
    """The error of a row with a cell longer than :data:`MAX_CELL`."""
    return (
        f"a cell of this row has {length:,} characters, more than the {MAX_CELL:,} a cell may "
        "have, so the row is not checked"
    )
