"""Worked-solution documents: every step and exact answer in every format, golden files, safe
text, atomic writes, and the ``generate`` command.

Golden files in tests/golden/ are regenerated only on purpose:
    RAYSOLVE_REGOLD=1 pytest tests/test_generate.py
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from solver import catalogue
from solver.catalogue import Erratum
from solver.cli import generate
from solver.core.results import BoxResult, NormalResult, PlaneResult, ReflectResult, SphereResult
from solver.fileout import OutputExists
from solver.printing import fmt as print_fmt
from solver.printing import to_latex
from solver.render.documents import (
    DocItem,
    emit_solution,
    exercise_item,
    render_document,
    write_document,
)
from solver.render.documents.model import item_view, rows
from solver.render.documents.text import md_latex, sentence
from solver.render.terminal import DerivationView

GOLDEN = Path(__file__).parent / "golden"
GOLDEN_IDS = ("plane-example", "box-example-2", "reflect-sphere-example-2")
FORMATS = ("md", "tex", "html")
ALL_IDS = list(catalogue.catalogue())


def _maths(value, fmt: str) -> str:
    if fmt == "html":
        return print_fmt(value, "mathml")
    return md_latex(value) if fmt == "md" else to_latex(value)


def answers(solution) -> list:
    """The exact values a student is asked for, straight from the engine's result."""
    r = solution.result
    if isinstance(r, PlaneResult):
        return [r.hit.t, r.hit.point] if r.hit else []
    if isinstance(r, BoxResult):
        return [v for e in (r.entry, r.exit) if e for v in (e.t, e.point)]
    if isinstance(r, SphereResult):
        return [v for h in r.roots for v in (h.t, h.point)]
    if isinstance(r, ReflectResult):
        return ([r.hit.point] if r.hit else []) + ([r.reflected] if r.reflected else [])
    if isinstance(r, NormalResult):
        return [r.normal, r.unit_normal]
    raise AssertionError(f"no answers known for {type(r).__name__}")


@pytest.fixture(scope="module")
def documents() -> dict[str, str]:
    """The whole catalogue in each format, without diagrams (they have their own tests)."""
    items = [exercise_item(e) for e in catalogue.catalogue().values()]
    return {f: render_document(items, f, diagrams=False) for f in FORMATS}


@pytest.mark.parametrize("fmt", FORMATS)
def test_every_step_in_order_with_its_maths(documents, fmt):
    doc = documents[fmt]
    pos = 0
    for ex_id in ALL_IDS:
        for step in catalogue.get(ex_id).solve().derivation:
            said = sentence(step, fmt)
            found = doc.find(str(said), pos)
            assert found >= 0, f"{ex_id}: step {step.key!r} missing or out of order in {fmt}"
            pos = found + len(said)
            for math in step.lines:
                for r in rows(math, fmt):
                    for piece in (r.left, r.right, r.approx):
                        found = doc.find(str(piece), pos)
                        assert found >= 0, f"{ex_id}: a line of {step.key!r} is missing in {fmt}"
                        pos = found + len(piece)


@pytest.mark.parametrize("ex_id", ALL_IDS)
def test_documents_have_the_terminals_lines_of_working(ex_id):
    # the terminal (80 columns) breaks a long chain a = b = c before each '='; every document
    # shows the same lines, so nothing runs off a printed page
    sol = catalogue.get(ex_id).solve()
    terminal = DerivationView(sol.derivation).plain_text().split("\n\n")[1:]
    for fmt in FORMATS:
        view = item_view(exercise_item(catalogue.get(ex_id)), fmt, 0)
        for step, block in zip(view.steps, terminal, strict=True):
            assert len(step.rows) == len(block.splitlines()) - 1, (ex_id, step.key, fmt)


def test_a_long_chain_is_one_row_per_equals_sign():
    md = render_document([exercise_item(catalogue.get("reflect-example"))], "md", diagrams=False)
    assert (
        "\\vec{R} &= 2(\\vec{n} \\cdot \\vec{L})\\vec{n} - \\vec{L} \\\\\n"
        " &= -\\frac{2}{\\sqrt{6}}(0, 1, 0) - "
    ) in md


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("ex_id", ALL_IDS)
def test_exact_answers_are_in_the_document(documents, fmt, ex_id):
    ex = catalogue.get(ex_id)
    start = documents[fmt].index(str(exercise_item(ex).id))
    for value in answers(ex.solve()):
        assert _maths(value, fmt) in documents[fmt][start:], f"{ex_id}: {value} not in {fmt}"


def test_answers_agree_with_the_catalogue_in_the_notes_forms(documents):
    # 1/√6 stays 1/√6 (not √6/6) and 5/3 is a fraction, as the notes write them.
    assert r"\left(\frac{5}{3}, 0, -\frac{4}{3}\right)" in documents["tex"]
    assert (
        r"\left(\frac{1}{\sqrt{6}}, -\frac{1}{\sqrt{6}}, \frac{2}{\sqrt{6}}\right)"
        in (documents["tex"])
    )
    assert "<mfrac><mn>1</mn><msqrt><mn>6</mn></msqrt></mfrac>" in documents["html"]


@pytest.mark.parametrize("fmt", FORMATS)
def test_errata_are_boxed(documents, fmt):
    doc = documents[fmt]
    marker = {"md": "> [!NOTE]", "tex": r"\raysolvebox{", "html": '<aside class="errata"'}[fmt]
    boxed = [e for e in catalogue.catalogue().values() if e.errata or e.notes]
    assert doc.count(marker) == len(boxed)
    assert "Errata (6)" in doc  # reflect-sphere-example-2


def test_tex_has_no_unicode_maths_left(documents):
    tex = documents["tex"]
    assert not [c for c in tex if ord(c) > 255]
    assert r"n$\cdot$v" not in tex  # a formula in the words is one formula
    assert r"$t > 0$, so the point is ahead" in tex


def test_md_and_html_keep_the_symbols_in_words_and_set_formulas_as_maths(documents):
    assert "$x + 2y - z - 3 = 0$" in documents["md"]  # a formula of the words is maths
    assert "(−2, −2, 7) is where it hits" in documents["md"]  # the notes' symbols in words
    assert "<mi>t</mi><mo>·</mo><mo>(</mo><mn>0.5</mn><mo>,</mo>" in documents["html"]


def test_html_escapes_text_and_has_no_script_or_network(documents):
    html = documents["html"]
    assert "<script" not in html and "http://" not in html.replace(
        "http://www.w3.org/1998/Math/MathML", ""
    )
    assert "https://" not in html
    ex = catalogue.get("plane-example")
    item = DocItem(
        "A <b>bold</b> heading",
        "Is 1 < 2 & 3 > 2?",
        ex.solve(),
        errata=(Erratum("t", "<script>alert(1)</script>", "t = 2/3", "a & b"),),
        id="x",
    )
    out = render_document([item], "html", diagrams=False)
    assert "<script>" not in out and "&lt;script&gt;alert(1)&lt;/script&gt;" in out
    assert "A &lt;b&gt;bold&lt;/b&gt; heading" in out and "Is 1 &lt; 2 &amp; 3 &gt; 2?" in out
    tex = render_document([item], "tex", diagrams=False)
    assert r"Is 1 $<$ 2 \& 3 $>$ 2?" in tex and r"a \& b" in tex
    md = render_document([item], "md", diagrams=False)
    assert r"\<script>alert(1)\</script>" in md


def _golden_cases():
    return [(i, f) for i in GOLDEN_IDS for f in FORMATS]


@pytest.mark.parametrize(("ex_id", "fmt"), _golden_cases())
def test_golden(ex_id, fmt):
    text = render_document([exercise_item(catalogue.get(ex_id))], fmt, diagrams=False)
    path = GOLDEN / f"{ex_id}.{fmt}"
    if os.environ.get("RAYSOLVE_REGOLD"):
        path.write_text(text, encoding="utf-8")
    assert path.exists(), f"{path} is missing: run RAYSOLVE_REGOLD=1 pytest {__file__}"
    assert text == path.read_text(encoding="utf-8"), (
        f"{path.name} changed; if on purpose, run RAYSOLVE_REGOLD=1 pytest tests/test_generate.py"
    )


def test_emit_solution_returns_text_or_writes(tmp_path):
    sol = catalogue.get("sphere-example").solve()
    text = emit_solution(sol, "md", diagrams=False)
    assert text.startswith("**Where does the ray")
    target = tmp_path / "s.html"
    assert emit_solution(sol, "html", target, diagrams=False) is None
    assert target.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    with pytest.raises(OutputExists):
        emit_solution(sol, "html", target, diagrams=False)
    emit_solution(sol, "tex", target, force=True, diagrams=False)
    assert target.read_text(encoding="utf-8").startswith(r"\documentclass")


def test_a_missing_folder_names_the_document_and_writes_nothing(tmp_path):
    text = render_document([exercise_item(catalogue.get("sphere-example"))], "md")
    with pytest.raises(Exception, match=r"cannot write .*nodir/w\.md: the folder .*nodir does"):
        write_document(text, tmp_path / "nodir" / "w.md")
    assert list(tmp_path.iterdir()) == []


def test_unknown_format_is_a_clear_error():
    sol = catalogue.get("sphere-example").solve()
    with pytest.raises(Exception, match="unknown format 'pdf'; use one of md, tex, html"):
        emit_solution(sol, "pdf")


def test_markdown_diagrams_become_files_beside_it(tmp_path):
    item = exercise_item(catalogue.get("sphere-example"))
    text = render_document([item], "md")
    assert "](data:image/png;base64," in text  # self-contained when printed
    target = tmp_path / "worked.md"
    write_document(text, target, False)
    written = target.read_text(encoding="utf-8")
    assert "data:image" not in written
    assert "![Diagram: sphere-example](worked-fig1.png)" in written
    assert (tmp_path / "worked-fig1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(OutputExists):  # neither the document nor its picture is overwritten
        write_document(text, target, False)
    (tmp_path / "again-fig1.png").write_bytes(b"mine")
    with pytest.raises(OutputExists, match="again-fig1.png"):
        write_document(text, tmp_path / "again.md", False)
    assert not (tmp_path / "again.md").exists()
    assert (tmp_path / "again-fig1.png").read_bytes() == b"mine"


def test_jupyter_reprs_show_the_worked_solution():
    sol = catalogue.get("reflect-example").solve()
    html = sol._repr_html_()
    assert html.startswith('<div class="raysolve">') and "<html" not in html
    assert "<svg" in html and "<math" in html
    assert r"\frac{1}{\sqrt{6}}" in sol._repr_latex_() and r"\documentclass" not in (
        sol._repr_latex_()
    )
    assert "$$" in sol._repr_markdown_()


def test_core_and_documents_import_lazily():
    code = (
        "import sys\n"
        "import solver.core\n"
        "assert not {'rich', 'jinja2', 'matplotlib'} & set(sys.modules), 'core'\n"
        "from solver import catalogue\n"
        "from solver.render.documents import exercise_item, render_document\n"
        "render_document([exercise_item(catalogue.get('plane-example'))], 'html', diagrams=False)\n"
        "assert 'matplotlib' not in sys.modules, 'documents'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=Path(__file__).parent.parent)


@pytest.fixture
def app() -> typer.Typer:
    app = typer.Typer()
    generate.register(app)

    @app.command()
    def other() -> None:  # a second command keeps "generate" a subcommand
        pass

    return app


def test_generate_command(app, tmp_path):
    runner = CliRunner()
    r = runner.invoke(app, ["generate", "plane-example", "--format", "tex", "--no-diagrams"])
    assert r.exit_code == 0, r.output
    assert r.output.startswith(r"\documentclass")
    out = tmp_path / "all.html"
    r = runner.invoke(app, ["generate", "--all", "--format", "html", "--no-diagrams", "-o", out])
    assert r.exit_code == 0, r.output
    assert f"wrote {out}" in r.output
    assert out.read_text(encoding="utf-8").count('<section class="solution"') == len(ALL_IDS)
    r = runner.invoke(app, ["generate", "--all", "--format", "html", "-o", str(out)])
    assert r.exit_code == 2 and "already exists; pass --force" in r.output
    r = runner.invoke(app, ["generate", "--format", "md"])
    assert r.exit_code == 2 and "give one or more exercise ids, or --all" in r.output
    r = runner.invoke(app, ["generate", "nope", "--format", "md"])
    assert r.exit_code == 2 and "no exercise 'nope'" in r.output
