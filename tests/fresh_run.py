"""Running raysolve's app in a fresh interpreter (a subprocess: the test session has long since
imported everything), to see what a run loads: its exit code, its output and the modules it
imported."""

from __future__ import annotations

import json
import os
import subprocess
import sys

_PROBE = """
import contextlib, io, json, sys
from solver.cli.app import app
out = io.StringIO()
with contextlib.redirect_stdout(out):
    try:
        app({args!r})
    except SystemExit as exit:
        code = exit.code
print(json.dumps({{"code": code, "modules": sorted(sys.modules), "out": out.getvalue()}}))
"""


def fresh_run(args: list[str], env: dict[str, str] | None = None) -> dict:
    """``{"code", "modules", "out"}`` of ``raysolve ARGS`` run in a new interpreter (``env``:
    variables added to its environment)."""
    done = subprocess.run(
        [sys.executable, "-c", _PROBE.format(args=args)],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, **(env or {})},
    )
    return json.loads(done.stdout)
