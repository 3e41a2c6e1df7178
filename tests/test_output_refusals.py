"""One check before any file is written, solver.fileout.check_outputs, and so one sentence for a
refused output from every command: generate, practice (-o and --answers), tutor --transcript,
export moodle. A document's diagrams are checked by it too, said as the document's diagram."""

from __future__ import annotations

import os

import pytest
from typer.testing import CliRunner

from solver import fileout
from solver.cli.app import app
from solver.fileout import OutputError, OutputExists, check_outputs

runner = CliRunner()


def run(*args: str):
    return runner.invoke(app, list(args), input="quit\n")


@pytest.fixture
def here(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def refused(result, message: str) -> None:
    assert (result.exit_code, result.stdout, result.stderr) == (
        2,
        "",
        f"raysolve: error: {message}\n",
    )


#: every command that writes a file, with the option naming it
COMMANDS = {
    "generate": ("generate", "plane-example", "-o"),
    "practice -o": ("practice", "plane", "--seed", "1", "-o"),
    "practice --answers": ("practice", "plane", "--seed", "1", "--answers"),
    "tutor": ("tutor", "plane-example", "--transcript"),
    "export": ("export", "moodle", "plane-example", "-o"),
}


@pytest.mark.parametrize("command", COMMANDS.values(), ids=COMMANDS.keys())
def test_a_missing_folder_is_the_same_sentence_from_every_command(here, command):
    refused(run(*command, "nowhere/out.html"), NOWHERE)
    assert list(here.iterdir()) == []


NOWHERE = "cannot write nowhere/out.html: the folder nowhere does not exist"


@pytest.mark.parametrize("command", COMMANDS.values(), ids=COMMANDS.keys())
def test_a_folder_that_cannot_be_written_is_the_same_sentence_from_every_command(
    here, monkeypatch, command
):
    (here / "locked").mkdir()
    real = os.access
    monkeypatch.setattr(
        fileout.os, "access", lambda p, mode: os.path.basename(p) != "locked" and real(p, mode)
    )
    refused(
        run(*command, "locked/out.html"),
        "cannot write locked/out.html: the folder locked cannot be written to",
    )
    assert list((here / "locked").iterdir()) == []


@pytest.mark.parametrize("command", COMMANDS.values(), ids=COMMANDS.keys())
def test_an_existing_file_is_the_same_sentence_from_every_command(here, command):
    (here / "mine.html").write_text("mine", encoding="utf-8")
    refused(run(*command, "mine.html"), "mine.html already exists; pass --force to overwrite it")
    assert (here / "mine.html").read_text(encoding="utf-8") == "mine"


def test_a_transcript_on_a_device_or_a_folder_is_refused_as_any_output(here):
    refused(
        run("tutor", "plane-example", "--transcript", "/dev/null", "--force"),
        "/dev/null is a device, not a regular file: raysolve replaces only regular files, even "
        "with --force",
    )
    (here / "adir").mkdir()
    refused(
        run("tutor", "plane-example", "--transcript", "adir"),
        "adir is a folder, not a file: give a file name such as adir/out.jsonl",
    )


# ----- a document's diagrams: checked by check_outputs, said as the document's -----------------

DIAGRAM = ("plane-example", "sphere-example")


def test_a_diagram_in_the_way_names_the_document_it_belongs_to(here):
    pytest.importorskip("matplotlib")
    (here / "w-fig1.png").write_bytes(b"mine")
    said = "w-fig1.png, where w.md's diagram goes, already exists; pass --force to overwrite it"
    refused(run("generate", *DIAGRAM, "-o", "w.md"), said)
    refused(run("practice", "sphere", "--seed", "1", "--answers", "w.md"), said)
    assert sorted(p.name for p in here.iterdir()) == ["w-fig1.png"]
    assert (here / "w-fig1.png").read_bytes() == b"mine"
    (here / "w-fig1.png").unlink()
    (here / "w-fig1.png").mkdir()
    refused(
        run("generate", *DIAGRAM, "-o", "w.md", "--force"),
        "w-fig1.png, where w.md's diagram goes, is a folder: move it, or give the document "
        "another name",
    )


# ----- check_outputs itself -------------------------------------------------------------------


def test_check_outputs_refuses_one_file_named_twice_by_any_of_its_names(here):
    (here / "sub").mkdir()
    os.symlink("a.md", "link.md")
    for other in ("a.md", "./a.md", "sub/../a.md", "link.md"):
        with pytest.raises(OutputError) as info:
            check_outputs("a.md", other)
        assert (
            str(info.value) == f"{other} would be written twice: give each file a name of its own"
        )
    with pytest.raises(OutputError) as info:
        check_outputs("a.md", None, "sub/../a.md", options="-o or --answers")
    assert str(info.value) == "sub/../a.md would be written twice: rename -o or --answers"
    check_outputs("a.md", "sub/a.md", None)  # two files: nothing to refuse


def test_check_outputs_says_twice_before_it_says_exists(here):
    (here / "a.md").write_text("mine", encoding="utf-8")
    with pytest.raises(OutputError, match=r"^a\.md would be written twice"):
        check_outputs("a.md", "a.md")
    with pytest.raises(OutputExists) as info:
        check_outputs("a.md")
    assert str(info.value) == "a.md already exists; pass --force to overwrite it"


def test_check_outputs_suggests_each_paths_own_ending(here):
    (here / "adir").mkdir()
    (here / "bdir").mkdir()
    with pytest.raises(OutputError) as info:
        check_outputs(None, "bdir", ending=(".md", ".txt"))
    assert str(info.value) == "bdir is a folder, not a file: give a file name such as bdir/out.txt"
    with pytest.raises(OutputError) as info:
        check_outputs("adir", "bdir", ending=".tex")
    assert str(info.value) == "adir is a folder, not a file: give a file name such as adir/out.tex"


def test_a_write_refused_by_the_system_says_why_in_the_templates_words(here):
    err = PermissionError(13, "Permission denied")
    assert (
        str(fileout._os_error(fileout.Path("x.md"), err)) == "cannot write x.md: permission denied"
    )
    odd = OSError(5, "Input/output error")
    assert (
        str(fileout._os_error(fileout.Path("x.md"), odd)) == "cannot write x.md: Input/output error"
    )


# ----- generate: the format decided once, from --format or -o's ending, the suggestion its own --

ENDINGS = ".md, .markdown, .tex, .html, .htm"
A_FOLDER = "adir is a folder, not a file: give a file name such as adir/out"
X_FOLDER = "x.md is a folder, not a file: give the name of a file, not of a folder"
NO_ENDING = (
    f"the file new has no ending raysolve writes ({ENDINGS}): give --format md, tex or html, or "
    "one of those endings"
)
NOT_TEX = (
    "--format html does not match the file new.tex, whose ending .tex means LaTeX: leave out "
    "--format or change the ending"
)
MINE = "mine.tex already exists; pass --force to overwrite it"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["-o", "adir"], A_FOLDER + ".html"),
        (["-f", "tex", "-o", "adir"], A_FOLDER + ".tex"),
        (["-o", "x.md"], X_FOLDER),
        (["-f", "html", "-o", "x.md"], X_FOLDER),
        (["-o", "new"], NO_ENDING),
        (["-f", "html", "-o", "new.tex"], NOT_TEX),
        (["-o", "mine.tex"], MINE),
        (["-f", "md", "-o", "mine.tex"], MINE),
    ],
)
def test_generate_decides_the_format_once_and_checks_the_file_first(here, args, message):
    (here / "adir").mkdir()
    (here / "x.md").mkdir()
    (here / "mine.tex").write_text("mine", encoding="utf-8")
    refused(run("generate", "plane-example", *args), message)
    assert sorted(p.name for p in here.iterdir()) == ["adir", "mine.tex", "x.md"]
    assert list((here / "adir").iterdir()) == list((here / "x.md").iterdir()) == []


@pytest.mark.parametrize(
    ("name", "start"),
    [("w.md", "## §1.1"), ("w.tex", "\\documentclass"), ("w.htm", "<!DOCTYPE html>")],
)
def test_generate_writes_the_format_of_the_files_ending(here, name, start):
    result = run("generate", "plane-example", "--no-diagrams", "-o", name)
    assert (result.exit_code, result.stderr) == (0, f"wrote {name}\n")
    assert (here / name).read_text(encoding="utf-8").startswith(start)


def test_generate_help_says_where_the_default_format_comes_from():
    result = runner.invoke(app, ["generate", "--help"], env={"COLUMNS": "200"})
    said = " ".join(result.output.replace("│", " ").split())
    assert "default: -o FILE's ending (.md, .tex, .html), html on stdout." in said


# ----- check --batch: --report and --gradebook checked by the same check, before the batch ------

ROWS = "student,exercise,answer\nada,plane-example,x = 1\n"
TWICE = "r.csv would be written twice: rename --report or --gradebook"  # Paths: ./ is dropped
NO_G = "cannot write nowhere/g.csv: the folder nowhere does not exist"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--report", "r.csv", "--gradebook", "./r.csv"], TWICE),
        (["--report", "r.csv", "--gradebook", "nowhere/g.csv"], NO_G),
        (["--gradebook", "mine.csv"], "mine.csv already exists; pass --force to overwrite it"),
    ],
)
def test_a_batchs_outputs_are_refused_before_the_batch(here, args, message):
    (here / "a.csv").write_text(ROWS, encoding="utf-8")
    (here / "mine.csv").write_text("mine", encoding="utf-8")
    refused(run("check", "--batch", "a.csv", *args), message)
    assert sorted(p.name for p in here.iterdir()) == ["a.csv", "mine.csv"]


SOLVE = ("plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z = 3")


def test_a_solving_commands_outputs_are_checked_before_the_working_is_printed(here):
    """--plot and --output went through refuse_existing alone: one file named by both was
    written as the plot, then refused as the document ("a.svg already exists"), leaving the
    plot behind; now nothing is written. A missing folder gets the same sentence as before."""
    refused(
        run(*SOLVE, "--plot", "no/x.svg"), "cannot write no/x.svg: the folder no does not exist"
    )
    refused(
        run(*SOLVE, "--plot", "a.svg", "--output", "a.svg", "--format", "md"),
        "a.svg would be written twice: rename --plot or --output",
    )
    assert not (here / "a.svg").exists()
    ok = run(*SOLVE, "--plot", "p.svg", "--output", "w.md", "--format", "md")
    assert ok.exit_code == 0 and (here / "p.svg").is_file() and (here / "w.md").is_file()
