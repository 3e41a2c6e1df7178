"""Documents keep every letter (LaTeX sets it, or refuses the run before writing); a command
checks every destination before it writes or prints; scene names are text; the Moodle export's
feedback prints vectors in the notes' forms."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from typer.testing import CliRunner

from solver import catalogue
from solver.cli.app import app
from solver.render.documents import exercise_item, render_document
from solver.render.documents.text import TexUnsupported, tex_text

runner = CliRunner()


def run(*args: str, input: str | None = None):
    return runner.invoke(app, list(args), input=input)


def refused(result, message: str) -> None:
    assert (result.exit_code, result.stdout, result.stderr) == (
        2,
        "",
        f"raysolve: error: {message}\n",
    )


@pytest.fixture
def here(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


# ----- F1: LaTeX keeps every letter ---------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "tex"),
    [
        ("Along x with v₁ < 0", "Along x with $v_{1} < 0$"),
        ("x² + y² = r²", "$x^{2} + y^{2} = r^{2}$"),
        ("P₀ = (2, 10, 15) and ab₁₂", "$P_{0} = (2, 10, 15)$ and ab$_{12}$"),
        # a formula in the words is one formula, in maths italic as the working sets it
        ("ahead of the ray's start (t > 0): the", "ahead of the ray's start $(t > 0)$: the"),
        ("R = 2(n·L)n − L, and n·v < 0", r"$R = 2(n\cdot L)n - L$, and $n\cdot v < 0$"),
        ("behind (t = 1, then x) = 3 (", r"behind ($t = 1$, then x) = 3 ("),
        ("Zoë O'Neil is a student", "Zoë O'Neil is a student"),
        ("λάμδα Ω ε", r"$\lambda\acute{\alpha}\mu\delta\alpha$ $\Omega$ $\varepsilon$"),
        ("Łukasz Żółw", r"\L{}ukasz \.{Z}ó\l{}w"),
        ("Zoë Ørsted Straße", "Zoë Ørsted Straße"),  # Latin-1: utf8 inputenc reads it
        ("ą ș ǎ ő ệ ĩ", r"\k{a} \textcommabelow{s} \v{a} \H{o} \d{\^{e}} \~{\i}"),
        ("e\u0301 x\u0302", r"é \^{x}"),  # combining accents: composed, or as commands
        ("✓ — “a”", r"$\checkmark$ --- ``a''"),
        ("50% & $5 #1 ~_^\\{}", r"50\% \& \$5 \#1 \~{}\_\^{}\textbackslash{}\{\}"),
        ("a\x1bb\u202e", r"a\textbackslash{}x1bb\textbackslash{}u202e"),
        ("a\xa0b", "a~b"),
    ],
)
def test_tex_text_sets_every_letter(text, tex):
    assert tex_text(text) == tex


@pytest.mark.parametrize(
    ("text", "char"),
    [("東京", "'東' (U+6771)"), ("Пётр", "'П' (U+041F)"), ("😀", "'😀' (U+1F600)")],
)
def test_tex_text_refuses_what_pdflatex_cannot_set(text, char):
    with pytest.raises(TexUnsupported) as err:
        tex_text(text)
    assert str(err.value) == (
        f"LaTeX (pdflatex) cannot set {char} with the packages raysolve loads (Latin letters, "
        "Greek and the notes' symbols): write Markdown or HTML instead"
    )


def test_the_catalogue_note_keeps_its_subscript():
    text = render_document([exercise_item(catalogue.get("box-example-1"))], "tex")
    assert "Along x with $v_{1} < 0$" in text and "v?" not in text


def test_a_practice_sheet_prints_the_id_check_reads_back(here):
    result = run(
        "practice", "sphere", "--count", "1", "--seed", "5", "--student", "Łukasz Żółw",
        "--format", "tex", "-o", "pl.tex", "--answers", "key.tex",
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    sheet = (here / "pl.tex").read_text(encoding="utf-8")
    assert r"\texttt{practice-sphere-notes-s5-1-\l{}ukasz-\.{z}ó\l{}w}" in sheet
    assert (
        r"\title{Practice: a ray and a sphere, notes level, seed 5, for \L{}ukasz \.{Z}ó\l{}w}"
        in sheet
    )
    key = (here / "key.tex").read_text(encoding="utf-8")
    assert r"\texttt{practice-sphere-notes-s5-1-\l{}ukasz-\.{z}ó\l{}w}" in key
    # the id as the PDF shows it is the id check reads
    checked = run("check", "practice-sphere-notes-s5-1-łukasz-żółw", "(0, 0, 0)")
    assert "not a student tag" not in checked.output and "Łukasz" not in checked.output
    assert checked.exit_code in (0, 1), checked.output


@pytest.mark.parametrize(
    "args",
    [
        ["practice", "sphere", "--student", "李雷", "--format", "tex", "-o", "s.tex"],
        ["practice", "sphere", "--student", "李雷", "-o", "s.md", "--answers", "k.tex"],
        ["practice", "sphere", "--student", "李雷", "--format", "tex"],
        ["generate", "plane-example", "--title", "東京", "-o", "w.tex"],
    ],
)
def test_a_name_latex_cannot_set_refuses_the_run_before_anything(here, args):
    refused(
        run(*args),
        "LaTeX (pdflatex) cannot set '李' (U+674E) with the packages raysolve loads (Latin "
        "letters, Greek and the notes' symbols): write Markdown or HTML instead"
        if "李雷" in args
        else "LaTeX (pdflatex) cannot set '東' (U+6771) with the packages raysolve loads (Latin "
        "letters, Greek and the notes' symbols): write Markdown or HTML instead",
    )
    assert list(here.iterdir()) == []


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed")
def test_names_in_every_script_latex_sets_compile(tmp_path):
    from solver.practice import practice_set
    from solver.practice.sheet import render_sheet

    title = "Łukasz Żółw ✓ λάμδα v₁ ệ ș ą ǎ ő đ ŋ œ x² Zoë"
    problems = practice_set("sphere", "notes", 5, 1, "Łukasz Żółw")
    (tmp_path / "key.tex").write_text(
        render_document([exercise_item(p) for p in problems], "tex", title=title), "utf-8"
    )
    (tmp_path / "sheet.tex").write_text(render_sheet(problems, "tex", title), "utf-8")
    for name in ("key", "sheet"):
        done = subprocess.run(
            ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", name],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert done.returncode == 0, done.stdout[-2000:]
        log = (tmp_path / f"{name}.log").read_text(errors="replace")
        assert "Missing character" not in log and "not set up for use" not in log


# ----- F3, F12: every destination checked before anything is written or printed -------------


PLANE = ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0"]
NO_K = "cannot write nowhere/k.md: the folder nowhere does not exist"
TWICE = "rename -o or --answers"
FOLDER = "adir is a folder, not a file: give a file name such as adir/out"
FIG = (
    "w-fig1.png, where w.md's diagram goes, is a folder: move it, or give the document another name"
)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["-o", "good.md", "--answers", "nowhere/k.md"], NO_K),
        (["--answers", "nowhere/k.md"], NO_K),
        (["-o", "nowhere/k.md", "--answers", "k.md"], NO_K),
        (["-o", "adir"], FOLDER + ".txt"),
        (["--format", "md", "-o", "adir"], FOLDER + ".md"),
        (["--answers", "adir"], FOLDER + ".txt"),
        (["--answers", "w.md", "--force"], FIG),
        (["-o", "x-fig1.png", "--answers", "x.md"], "x-fig1.png would be written twice: " + TWICE),
    ],
)  # fmt: skip
def test_practice_checks_every_destination_first(here, args, message):
    (here / "adir").mkdir()
    (here / "w-fig1.png").mkdir()
    refused(run("practice", "sphere", "--seed", "1", "--count", "2", *args), message)
    assert sorted(p.name for p in here.iterdir()) == ["adir", "w-fig1.png"]


def test_practice_json_checks_the_key_before_it_prints(here):
    result = run("practice", "sphere", "--json", "--answers", "nowhere/k.md")
    assert (result.exit_code, result.stderr) == (2, f"raysolve: error: {NO_K}\n")
    assert '"problems"' not in result.stdout


def test_practice_writes_the_sheet_and_key_together(here):
    (here / "k.md").write_text("mine", encoding="utf-8")
    refused(
        run("practice", "sphere", "--seed", "1", "--count", "1", "-o", "s.md", "--answers", "k.md"),
        "k.md already exists; pass --force to overwrite it",
    )
    assert sorted(p.name for p in here.iterdir()) == ["k.md"]
    args = ["--seed", "1", "--count", "1", "-o", "s.md", "--answers", "k.md", "--force"]
    result = run("practice", "sphere", *args)
    assert result.exit_code == 0, result.output
    assert result.stderr == (
        "Problems written to s.md\nAnswer key with worked solutions written to k.md\n"
    )
    assert sorted(p.name for p in here.iterdir()) == ["k-fig1.png", "k.md", "s.md"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["generate", "plane-example", "-o", "adir"], FOLDER + ".html"),
        (["generate", "plane-example", "-f", "md", "-o", "adir"], FOLDER + ".md"),
        (
            ["generate", "plane-example", "-o", "a.md.d"],
            "a.md.d is a folder, not a file: give the name of a file, not of a folder",
        ),
        (["export", "moodle", "--all", "-o", "adir"], FOLDER + ".xml"),
        (["render", "sample", "-o", "adir"], FOLDER + ".png"),
        (["generate", "plane-example", "sphere-example", "-o", "w.md", "--force"], FIG),
        ([*PLANE, "--plot", "adir"], FOLDER + ".png"),
        ([*PLANE, "--format", "tex", "--output", "adir"], FOLDER + ".tex"),
        ([*PLANE, "--format", "html", "--output", "x.html", "--plot", "adir"], FOLDER + ".png"),
    ],
)
def test_a_folder_in_the_way_is_said_with_a_name_that_would_do(here, args, message):
    (here / "adir").mkdir()
    (here / "a.md.d").mkdir()
    (here / "w-fig1.png").mkdir()
    refused(run(*args), message)


def test_a_suggested_name_is_one_the_command_takes(here):
    (here / "adir").mkdir()
    assert run("generate", "plane-example", "--no-diagrams", "-o", "adir/out.html").exit_code == 0
    assert run("render", "sample", "--size", "8x6", "-o", "adir/out.png").exit_code == 0


def test_render_without_a_camera_names_the_file(here):
    (here / "flat.toml").write_text(
        'ray = "(0, 0, 5) + t(0, 0, -1)"\n[[object]]\nplane = "z = 0"\n', encoding="utf-8"
    )
    refused(
        run("render", "flat.toml", "-o", "x.png"),
        "flat.toml: the scene has no [camera], so it cannot be drawn",
    )


# ----- F4: export moodle --student, the same rule as practice --student ---------------------


@pytest.mark.parametrize(
    "command", [["practice", "sphere"], ["export", "moodle", "--practice", "sphere"]]
)
@pytest.mark.parametrize("name", ["!!!", "", "  "])
def test_a_student_name_with_no_letter_is_refused_by_both(command, name):
    result = run(*command, "--count", "1", "--seed", "1", "--student", name)
    assert result.exit_code == 2
    assert result.stderr.startswith(
        "raysolve: error: Invalid value for '--student': a student's name needs at least one "
        "letter or digit"
    )
    assert result.stdout == ""


def test_export_student_goes_with_practice():
    refused(
        run("export", "moodle", "plane-example", "--student", "Ada Byron"),
        "--student goes with --practice KIND (a student's own variant of a practice set); "
        "exercises are the same for every student",
    )


def test_export_student_names_the_students_own_variant():
    args = ["--practice", "sphere", "--count", "1", "--seed", "1", "--student", "Ada Byron"]
    result = run("export", "moodle", *args)
    assert result.exit_code == 0
    assert "practice-sphere-notes-s1-1-ada-byron" in result.stdout


# ----- F5: Moodle feedback in the notes' forms ----------------------------------------------


def test_moodle_feedback_prints_vectors_as_the_notes_do():
    result = run("export", "moodle", "--practice", "reflect", "--seed", "5", "--count", "3")
    assert result.exit_code == 0
    assert "sqrt(" not in result.stdout and "*sqrt" not in result.stdout
    assert (
        "#(0, −11/(5√5), 2/(5√5)) is −R, the reflected direction reversed: "
        "R = 2(n·L)n − L = (0, 11/(5√5), −2/(5√5))."
    ) in result.stdout


# ----- F9, F10, F11: scene names are text; encodings said as they are -----------------------

SCENE = 'ray = "(0, 0, 5) + t(0, 0, -1)"\n[[object]]\nname = "{obj}"\nplane = "z = 0"\n'


def test_a_name_ending_in_digits_is_text(here):
    (here / "week3.toml").write_text(SCENE.format(obj="ball2"), encoding="utf-8")
    out = run("trace", "week3.toml").stdout
    assert "through the scene week3" in out
    assert "ball2 is matte" in out
    assert "₂" not in out and "₃" not in out


def test_a_byte_order_mark_is_dropped(here):
    (here / "bom.toml").write_bytes(b"\xef\xbb\xbf" + SCENE.format(obj="ball").encode())
    result = run("trace", "bom.toml", "--plain")
    assert result.exit_code == 0
    assert result.stdout.startswith(
        "Trace the ray P = (0, 0, 5) + t(0, 0, -1) through the scene bom"
    )


def test_a_latin1_file_is_said_to_be_not_utf8_with_its_name(here):
    (here / "sub").mkdir()
    (here / "sub" / "café.toml").write_bytes(SCENE.format(obj="caf\xe9").encode("latin-1"))
    refused(
        run("trace", "sub/café.toml"),
        "café.toml:3: this text is not UTF-8 (byte 0xE9): save the file as UTF-8, which TOML "
        "requires",
    )


def test_a_default_light_name_does_not_stutter(here):
    (here / "lit.toml").write_text(
        SCENE.format(obj="floor") + '[[light]]\nposition = "(0, 0, -4)"\n'
        '[[light]]\nname = "lamp"\nposition = "(0, 0, 0)"\n',
        encoding="utf-8",
    )
    out = run("trace", "lit.toml", "--plain").stdout
    assert "Light 1 is behind the surface" in out
    assert "Lamp is" not in out and "The light lamp is at the point itself" in out
    assert "light light" not in out.lower()


# ----- F2: the doc's errata table says what the tool says -----------------------------------


def test_every_erratum_is_in_the_catalogue_doc_as_the_tool_states_it():
    from pathlib import Path

    rows = [
        r.split(" | ")
        for r in (Path(__file__).parent.parent / "docs" / "catalogue.md")
        .read_text(encoding="utf-8")
        .splitlines()
        if r.startswith("| `")
    ]
    for ex in catalogue.catalogue().values():
        for erratum in ex.errata:
            mine = [r for r in rows if r[0] == f"| `{ex.id}`"]
            assert any(r[2].startswith(erratum.correct) for r in mine), (ex.id, erratum.correct)


# ----- F17: one id per element of an HTML page ----------------------------------------------


def test_an_exercise_given_twice_gets_ids_of_its_own():
    import re

    page = run("generate", "plane-example", "plane-example", "sphere-example", "-f", "html").stdout
    ids = re.findall(r' id="([^"]+)"', page)
    assert len(ids) == len(set(ids))
    assert [i for i in ids if not i.startswith("rs")] == [
        "plane-example",
        "plane-example-2",
        "sphere-example",
    ]
    assert 'href="#plane-example-2"' in page


M = '<math xmlns="http://www.w3.org/1998/Math/MathML">'


def test_a_formula_of_the_words_is_maths_in_every_format():
    """'(t > 0)' and 'when t =' were text beside the working's maths in every document."""
    from solver.render.documents.text import filled, html_text, md_text

    sentence = "vₓ = {v} > 0, so (t > 0) when t = {t}; a <b>bold</b> A heading."
    assert filled(sentence, {"v": 5, "t": 3}, "tex") == (
        r"$v_{x} = 5 > 0$, so $(t > 0)$ when $t = 3$; a $<$b$>$bold$<$/b$>$ A heading."
    )
    assert filled(sentence, {"v": 5, "t": 3}, "md") == (
        r"$v_{x} = 5 > 0$, so $(t > 0)$ when $t = 3$; a \<b>bold\</b> A heading."
    )
    assert str(filled(sentence, {"v": 5, "t": 3}, "html")) == (
        f"{M}<msub><mi>v</mi><mi>x</mi></msub><mo>=</mo><mn>5</mn><mo>&gt;</mo><mn>0</mn></math>"
        f", so {M}<mrow><mo>(</mo><mi>t</mi><mo>&gt;</mo><mn>0</mn><mo>)</mo></mrow></math>"
        f" when {M}<mi>t</mi><mo>=</mo><mn>3</mn></math>; a &lt;b&gt;bold&lt;/b&gt; A heading."
    )
    assert md_text("‖v‖ = √14") == r"$\Vert v\Vert  = \sqrt{14}$"
    # a long formula is cut after a comma or an operator: a browser never breaks inside <math>
    long = str(html_text("R = (−27/(19√14), −65/(19√14), −10/(19√14))"))
    assert long.count("<math") == 3 and long.startswith(f"{M}<mi>R</mi><mo>=</mo><mo>(</mo>")
