"""``check --batch --json`` without keeping the rows: each row's part of the JSON document is
kept in a temporary file as it is checked, and the document printed from it at the end, as
:func:`~solver.cli.common.print_json` prints the whole (JSON's escapes for a terminal that
cannot show a character, and for characters Python does not print)."""

from __future__ import annotations

import json
import sys
import tempfile
from collections.abc import Iterator
from typing import IO, Any

from ..errors import json_shown
from .streams import _encodable, state


class Spool:
    """The rows' JSON items, one a line, in a temporary file."""

    def __init__(self) -> None:
        self.file: IO[str] = tempfile.TemporaryFile("w+", encoding="utf-8")  # noqa: SIM115

    def tee(self, rows: Iterator[Any]) -> Iterator[Any]:
        """``rows``, each one's item kept as it goes by."""
        from ..classwork.report import row_item

        for row in rows:
            self.file.write(json.dumps(row_item(row), ensure_ascii=False) + "\n")
            yield row

    def items(self) -> Iterator[dict[str, Any]]:
        self.file.seek(0)
        for line in self.file:
            yield json.loads(line)

    def print(self, batch: Any) -> None:
        """The batch's JSON document on standard output, byte for byte what ``print_json``
        prints of :func:`~solver.classwork.report.report_object`."""
        from ..classwork.report import json_chunks

        state["printed"] = True
        ascii_only = any(_encodable(c, sys.stdout) != c for c in json_chunks(batch, self.items()))
        for chunk in json_chunks(batch, self.items()):
            if ascii_only:  # what ensure_ascii=True writes: every other character escaped
                chunk = "".join(c if c.isascii() else json.dumps(c)[1:-1] for c in chunk)
            else:
                chunk = json_shown(chunk)
            sys.stdout.write(chunk)
        self.file.close()
