"""Names of several symbols (η, cos θi, w⊥) as sympy symbols that print themselves."""

from __future__ import annotations

import sympy as sp


class Label(sp.Symbol):
    """A quantity with a name of several symbols (η, cos θi, w⊥): its name is the ASCII
    spelling (``--plain``, sympy strings), and it prints its unicode and LaTeX forms itself."""

    _FORMS: dict[str, tuple[str, str]] = {}

    def __new__(cls, ascii_name: str, unicode: str | None = None, latex: str | None = None):
        obj = super().__new__(cls, ascii_name)
        cls._FORMS.setdefault(ascii_name, (unicode or ascii_name, latex or ascii_name))
        return obj

    def _sympystr(self, printer) -> str:
        unicode = getattr(printer, "STYLE", "") == "unicode"
        return self._FORMS[self.name][0] if unicode else self.name

    def _latex(self, printer) -> str:
        return self._FORMS[self.name][1]

    def _mathml_presentation(self, printer):
        el = printer.dom.createElement("mi")
        el.appendChild(printer.dom.createTextNode(self._FORMS[self.name][0]))
        return el
