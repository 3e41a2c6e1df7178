"""The notes' way of writing exact values, once, for every output format.

One sympy Printer subclass per style ("unicode", "ascii", "latex", "mathml"). Each prints sympy
values the notes' way (5/3, 1/√6, 27/(19√14), 2t² − 6t + 4) and the working values of
:mod:`solver.core.working` through a few layout primitives (``_row``, ``_op``, ``_paren`` …), so the
terminal, Markdown, LaTeX, HTML and JSON outputs always agree.

Conventions: the unicode dot product is ``·`` and the ascii one ``.`` (``*`` is scalar
multiplication); a coefficient written with ``/`` is followed by a space (``2/√3 (1, 0, 0)``);
an interval end at ±∞ is open (``[0, ∞)``).

The package, one module per thing: :mod:`.forms` (the notes' number forms and bracket tests),
:mod:`.working` (the layout of the working values, shared by every style), :mod:`.text` (ascii
and unicode), :mod:`.latex`, :mod:`.mathml`, :mod:`.decimals` and :mod:`.styles` (``fmt`` and the
``to_*`` functions). This module re-exports the API.
"""

from .decimals import decimal, decimal_vec
from .mathml import MATHML_NS as MATHML_NS  # importable as before; as before, not in __all__
from .styles import STYLES, fmt, to_ascii, to_latex, to_mathml, to_sympy_str, to_unicode

__all__ = [
    "STYLES",
    "decimal",
    "decimal_vec",
    "fmt",
    "to_ascii",
    "to_latex",
    "to_mathml",
    "to_sympy_str",
    "to_unicode",
]
