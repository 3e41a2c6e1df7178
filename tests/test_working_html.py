# ruff: noqa: E501
"""``raysolve generate ID --format html --working FILE``: the worked solution with the student's
working checked, each line with its verdict and the first wrong one marked; nothing else changes."""

from __future__ import annotations

from html.parser import HTMLParser
from pathlib import Path

from typer.testing import CliRunner

from solver.cli.app import app

NOTES = Path(__file__).parent / "data" / "working"


class _Lines(HTMLParser):
    """The class and the text of every <li> of the working."""

    def __init__(self) -> None:
        super().__init__()
        self.items: list[tuple[str, str]] = []
        self._in: str | None = None
        self._text: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag == "li":
            self._in, self._text = dict(attrs).get("class", ""), []

    def handle_endtag(self, tag):
        if tag == "li" and self._in is not None:
            self.items.append((self._in, "".join(self._text)))
            self._in = None

    def handle_data(self, data):
        if self._in is not None:
            self._text.append(data)


def _generate(*args: str):
    return CliRunner().invoke(app, ["generate", *args, "--no-diagrams"])


def test_each_line_has_its_verdict_and_the_first_wrong_is_marked():
    # under the default rule 4·85 (34/7 cut short) passes, as it does in an answer: line 5, the
    # point P(4·85) worked out from it, is the first wrong line of the notes' working
    result = _generate(
        "reflect-sphere-example-2",
        "--format",
        "html",
        "--working",
        str(NOTES / "reflect-sphere-example-2.txt"),
    )
    assert result.exit_code == 0
    parser = _Lines()
    parser.feed(result.output)
    classes = [c for c, _ in parser.items]
    assert len(classes) == 12
    assert classes[4] == "wrong first"
    assert classes.count("wrong first") == 1
    assert [c for c in classes if c.startswith("wrong")] == ["wrong first", *["wrong"] * 3]
    assert classes[6] == "wrong"
    assert "(2, 10, 15) is the ray's start" in parser.items[6][1]
    assert "Line 5 is the first that goes wrong." in result.output


def test_without_a_working_the_page_is_as_before():
    plain = _generate("plane-example", "--format", "html")
    assert plain.exit_code == 0
    assert "working-check" not in plain.output
    golden = (Path(__file__).parent / "golden" / "plane-example.html").read_text(encoding="utf-8")
    assert "working-check" not in golden


def test_working_needs_one_id_and_html():
    result = _generate(
        "plane-example", "--format", "md", "--working", str(NOTES / "plane-example.txt")
    )
    assert result.exit_code == 2
    assert "--working goes with one exercise id and --format html" in result.output
