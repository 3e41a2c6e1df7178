"""The command line. :func:`main` is the console script and ``python -m solver``: it imports the
commands inside its own guard, so Ctrl-C at any moment, even in the first tenth of a second
while they load, ends the run with one line and exit code 130, never a traceback."""

from __future__ import annotations

import contextlib
import gc
import os
import sys


def main() -> None:
    """``raysolve``: the commands (:func:`solver.cli.app.main`), Ctrl-C anywhere one line."""
    gc.disable()  # no collections while the modules load (app.main turns it on again)
    # numpy's BLAS starts a thread per core as it loads, 20–40 ms of CPU: raysolve's arrays are
    # worked element by element and never call BLAS (a user's own setting is kept)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    try:
        from .app import main as run

        run()
    except KeyboardInterrupt:  # while importing, or between the command and the exit
        if sys.stderr is not None:
            with contextlib.suppress(OSError, ValueError):
                sys.stderr.write("raysolve: stopped\n")
        sys.exit(130)
