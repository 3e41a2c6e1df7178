"""The HTML in a real browser (headless Chromium): the maths is laid out as MathML, the page
fits a phone's width, and a screenshot goes into the test's temporary folder.

Skipped, saying why, where /usr/bin/chromium is not installed (Debian: apt-get install chromium).
"""

from __future__ import annotations

import json
import os
import re
import subprocess
from pathlib import Path

import pytest

from solver import catalogue
from solver.render.documents import exercise_item, render_document

CHROMIUM = Path("/usr/bin/chromium")
IDS = ("plane-example", "box-example-2", "reflect-sphere-example-2")

pytestmark = pytest.mark.skipif(
    not CHROMIUM.exists(),
    reason="/usr/bin/chromium is not installed (apt-get install -y chromium) so the HTML "
    "cannot be checked in a real browser",
)

# Added to a copy of the page for the test only: the document itself has no script.
PROBE = """<script>
addEventListener("load", () => {
  const box = (e) => { const r = e.getBoundingClientRect(); return [r.width, r.height]; };
  const fracs = [...document.querySelectorAll("mfrac")].map((f) => {
    const [num, den] = [...f.children].map((c) => c.getBoundingClientRect());
    return num.bottom <= den.top + 0.5;  // stacked: MathML layout, not text in a line
  });
  const out = {
    maths: [...document.querySelectorAll("math")].map(box),
    fracs,
    svgs: [...document.querySelectorAll("figure svg")].map(box),
    scrollWidth: document.documentElement.scrollWidth,
    innerWidth: innerWidth,
  };
  document.body.setAttribute("data-probe", JSON.stringify(out));
});
</script>"""


def _chromium(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    profile = tmp_path / f"profile-{len(list(tmp_path.glob('profile-*')))}"
    cmd = [
        str(CHROMIUM),
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        f"--user-data-dir={profile}",
        *args,
    ]
    env = dict(os.environ, HOME=str(tmp_path))
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60, env=env, check=True)


@pytest.fixture(scope="module")
def page(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("html")
    items = [exercise_item(catalogue.get(i)) for i in IDS]
    path = tmp / "worked.html"
    path.write_text(render_document(items, "html"), encoding="utf-8")
    return path


@pytest.mark.parametrize("width", [420, 1000])
def test_mathml_is_laid_out_and_fits(page, tmp_path, width):
    probe = page.with_name(f"probe-{width}.html")
    probe.write_text(page.read_text(encoding="utf-8").replace("</body>", PROBE + "</body>"))
    dom = _chromium(
        tmp_path,
        f"--window-size={width},900",
        "--virtual-time-budget=5000",
        "--dump-dom",
        probe.as_uri(),
    ).stdout
    m = re.search(r'data-probe="([^"]*)"', dom)
    assert m, "the probe did not run"
    out = json.loads(m[1].replace("&quot;", '"'))
    assert len(out["maths"]) > 50
    assert all(w > 0 and h > 0 for w, h in out["maths"]), "a <math> element has no size"
    assert out["fracs"] and all(out["fracs"]), "fractions are not stacked: no MathML layout"
    assert len(out["svgs"]) == len(IDS) and all(w > 100 for w, _ in out["svgs"])
    assert out["scrollWidth"] <= out["innerWidth"] + 1, "the page is wider than the window"


def test_screenshots(page, tmp_path):
    for name, size in (("phone.png", "420,2400"), ("desktop.png", "1100,1600")):
        shot = tmp_path / name
        _chromium(tmp_path, f"--window-size={size}", f"--screenshot={shot}", page.as_uri())
        assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert shot.stat().st_size > 20_000  # a page of text and pictures, not a blank one
