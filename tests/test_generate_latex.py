"""The LaTeX document compiles with pdflatex and amsmath (skipped, saying why, without them)."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from solver import catalogue
from solver.render.documents import exercise_item, render_document


@pytest.mark.skipif(
    shutil.which("pdflatex") is None,
    reason="pdflatex is not installed (apt-get install texlive-latex-base "
    "texlive-latex-recommended), so the LaTeX output cannot be compiled here",
)
def test_whole_catalogue_compiles(tmp_path):
    items = [exercise_item(e) for e in catalogue.catalogue().values()]
    (tmp_path / "worked.tex").write_text(render_document(items, "tex"), encoding="utf-8")
    run = subprocess.run(
        [
            "pdflatex",
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            "worked.tex",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout[-3000:]
    assert (tmp_path / "worked.pdf").read_bytes()[:5] == b"%PDF-"
    log = (tmp_path / "worked.log").read_text(errors="replace")
    assert "Missing character" not in log and "Undefined control sequence" not in log
    # long chains such as R = 2(n·L)n − L = … are broken onto lines, so nothing runs off
    assert "Overfull \\hbox" not in log, [ln for ln in log.splitlines() if "Overfull" in ln]


def _compiled_log(folder, text: str) -> str:
    """pdflatex's log of ``text`` compiled in ``folder`` (the run must succeed)."""
    (folder / "key.tex").write_text(text, encoding="utf-8")
    run = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "key.tex"],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout[-3000:]
    return (folder / "key.log").read_text(errors="replace")


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed")
def test_a_long_practice_id_does_not_run_off_the_heading(tmp_path):
    from solver.practice import practice_set

    problems = practice_set("reflect-sphere", "hard", 5, 2, "Zoë O'Neil")
    text = render_document([exercise_item(p) for p in problems], "tex", title="Key")
    assert r"\hfill\allowbreak\mbox{}\hfill{\normalfont\small\texttt{" in text
    log = _compiled_log(tmp_path, text)
    assert "Overfull \\hbox" not in log  # the id went past the margin after \hfill


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed")
def test_a_point_of_long_fractions_in_a_sentence_breaks_at_its_commas(tmp_path):
    """The hard sphere key's 'the first intersection is at the point ((−22 − √66)/11, …)' ran
    32 pt past the margin: inside \\left( … \\right) TeX may not break."""
    from solver.practice import practice_set

    problems = practice_set("sphere", "hard", 2, 6)
    text = render_document([exercise_item(p) for p in problems], "tex", title="Key")
    assert (
        r"the first intersection is at the point $\bigl(\frac{-22 - \sqrt{66}}{11},\allowbreak "
        r"\frac{11 - 3 \sqrt{66}}{11},\allowbreak \frac{11 + \sqrt{66}}{11}\bigr)$"
    ) in text
    log = _compiled_log(tmp_path, text)
    assert "Overfull \\hbox" not in log, [ln for ln in log.splitlines() if "Overfull" in ln]
