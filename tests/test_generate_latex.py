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
