"""What a command's imports cost, kept down (issue 24): sympy's tensors left out, and what a
command loads frozen out of the cyclic collector's reach (:func:`imported_then_frozen`).

sympy's ``Add.flatten`` imports :mod:`sympy.tensor.tensor` the first time it runs, only to ask
``isinstance(term, TensExpr)`` of every term. That module imports :mod:`sympy.combinatorics`,
which works out the symmetry groups of the five regular polyhedra as it loads: about 30 ms of
CPU, a tenth of ``import sympy`` itself, on every command that adds two expressions. raysolve
makes no tensor, so the command line (and only the command line: :func:`leave_out_tensors` is
called by :func:`solver.cli.app.main` for a solving run, never by ``import solver``) puts in
its place a module whose ``TensExpr`` and ``TensAdd`` no object is an instance of. The answer
to that one question is then the same, False, without the groups. Anything else asked of the
module says plainly why it is not there.
"""

from __future__ import annotations

import gc
import sys
import types
from collections.abc import Iterator
from contextlib import contextmanager

NAME = "sympy.tensor.tensor"


class TensExpr:
    """Stands for sympy's tensor expression: nothing raysolve makes is one."""


class TensAdd(TensExpr):
    """Stands for sympy's sum of tensors."""


def _missing(name: str) -> None:
    raise AttributeError(
        f"{NAME}.{name}: raysolve's command line leaves sympy's tensors out (solver.cli.lean)"
    )


def leave_out_tensors() -> None:
    """Put the stand-in module in place, unless the real one is loaded already."""
    if NAME in sys.modules:
        return
    stand_in = types.ModuleType(NAME, __doc__)
    stand_in.TensExpr, stand_in.TensAdd = TensExpr, TensAdd  # type: ignore[attr-defined]
    stand_in.__getattr__ = _missing  # type: ignore[attr-defined]
    sys.modules[NAME] = stand_in


@contextmanager
def imported_then_frozen(always: bool = False) -> Iterator[None]:
    """Import modules inside with the collector off, then freeze everything loaded so far
    (``gc.freeze``): their objects live until the process ends anyway, and a collection during
    an import walks them all (one, 9-18 ms, during numpy's in a picture of 100 objects; sympy's
    million on every command). Unless ``always`` (the command line's own start,
    :func:`solver.cli.app.main`), only in a process that froze before: a test's runner, which
    froze nothing, keeps its collector as it is."""
    if not always and (not gc.get_freeze_count() or not gc.isenabled()):
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        gc.freeze()
        gc.enable()
