"""Sentences of the command line read from templates/*.toml (solver.words.message), not written
in the code: an argument that is not UTF-8 (cli/common.py), a batch file read in another
encoding (cli/check.py), one output named twice (fileout). Each asserted as it is printed."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.cli.common import _undecodable
from solver.words import wording

runner = CliRunner()
NOT_UTF8 = "which is not UTF-8: raysolve reads UTF-8 text"


@pytest.mark.parametrize(
    ("args", "said"),
    [
        (
            ["plane", "--ray", "a\udcffb"],
            "a\\xffb given for --ray has the byte 0xff at character 2",
        ),
        (
            ["exercise", "show", "x\ud800"],
            "x\\ud800 of argument 3 has a lone surrogate at character 2",
        ),
        (["-o", "\udc80"], "\\x80 of argument 2 has the byte 0x80 at character 1"),
    ],
)
def test_an_argument_that_is_not_utf8_is_said_in_the_templates_words(args, said):
    assert _undecodable(args) == f"the text {said}, {NOT_UTF8}"
    assert _undecodable(["plane", "--ray", "(1, 0, 0)"]) is None


def test_the_sentences_are_the_templates():
    messages = wording()["messages"]
    assert messages["argument-not-utf8"] == (
        "the text {text} {given} has {what} at character {at}, " + NOT_UTF8
    )
    assert messages["batch-read-as"] == "note: {file} is not UTF-8, so it was read as {encoding}"
    assert messages["output-twice"] == "{path} would be written twice: {fix}"


def test_check_says_in_one_line_which_encoding_it_read_a_batch_in(tmp_path):
    path = tmp_path / "answers.csv"
    path.write_bytes("student,exercise,answer\nbéa,plane-example,x = 1\n".encode("cp1252"))
    report = tmp_path / "r.csv"
    result = runner.invoke(app, ["check", "--batch", str(path), "--report", str(report)])
    assert result.exit_code == 1, result.output  # the answer is not right: the batch still ran
    assert result.stderr.splitlines() == [
        f"note: {path} is not UTF-8, so it was read as Windows-1252 (cp1252)"
    ]
