"""What a solving command leaves out of sympy: its tensors (issue 24).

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

import sys
import types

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
