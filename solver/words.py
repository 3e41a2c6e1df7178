"""The sentences of the working, read once from ``templates/steps.toml`` and filled per format."""

from __future__ import annotations

import re
import string
import tomllib
from collections.abc import Callable, Mapping
from functools import cache
from typing import TYPE_CHECKING, Any

from .resources import templates_dir

if TYPE_CHECKING:  # the working's model (sympy) loads with the first value shown, not here
    from .core.derivation import Derivation, Step


#: a table's header line, ``[section]``: how the template files name their sections
_HEADER = re.compile(r"^\[([A-Za-z0-9_-]+)\][ \t]*(?:#.*)?$", re.MULTILINE)


class Wording(dict):
    """The sections of the words (``titles``, ``steps``, ``messages``…), each read when first
    asked for from the template files that hold it (a file's sections are its ``[section]``
    header lines), so a command parses only the files it uses: all eleven took about 0.04 of
    ``import sympy`` (issue 24). Reading everything at once (``items()``, ``len``…) reads the
    rest. A key defined twice in a section is an error, so one sentence never silently
    replaces another."""

    def __init__(self, texts: dict[str, str]) -> None:
        super().__init__()
        self._texts = texts  # file name -> its text, in name order
        self._homes: dict[str, list[str]] = {}  # section not read yet -> the files holding it
        for name, text in texts.items():
            for section in dict.fromkeys(_HEADER.findall(text)):
                self._homes.setdefault(section, []).append(name)
        self._parsed: dict[str, dict[str, Any]] = {}

    def _read(self, section: Any) -> None:
        names = self._homes.pop(section, None) if isinstance(section, str) else None
        if names is None:
            return
        merged: dict[str, str] = {}
        for name in names:
            if name not in self._parsed:
                self._parsed[name] = tomllib.loads(self._texts[name])
            table = self._parsed[name].get(section, {})
            clash = set(merged) & set(table)
            if clash:
                raise KeyError(f"{name} defines {sorted(clash)} again")
            merged.update(table)
        super().setdefault(section, merged)

    def _read_all(self) -> None:
        for section in list(self._homes):
            self._read(section)

    def __missing__(self, section: str) -> dict[str, str]:
        self._read(section)
        if dict.__contains__(self, section):
            return dict.__getitem__(self, section)
        raise KeyError(section)

    def __contains__(self, section: object) -> bool:
        self._read(section)
        return super().__contains__(section)

    def get(self, section: str, default: Any = None) -> Any:
        self._read(section)
        return super().get(section, default)

    def setdefault(self, section: str, default: Any = None) -> Any:
        self._read(section)
        return super().setdefault(section, default)

    def __iter__(self) -> Any:
        self._read_all()
        return super().__iter__()

    def __len__(self) -> int:
        self._read_all()
        return super().__len__()

    def keys(self) -> Any:
        self._read_all()
        return super().keys()

    def values(self) -> Any:
        self._read_all()
        return super().values()

    def items(self) -> Any:
        self._read_all()
        return super().items()

    def __repr__(self) -> str:
        self._read_all()
        return super().__repr__()


@cache
def wording() -> Wording:
    """{'titles': {...}, 'steps': {...}, ...} from templates/steps.toml and steps-*.toml beside
    it; each area (scenes, checking, accuracy modes) keeps its words in its own file."""
    paths = sorted(templates_dir().glob("steps*.toml"))
    return Wording({p.name: p.read_text(encoding="utf-8") for p in paths})


def noun(kind: str | None) -> str:
    """A shape's name in a sentence ('cylinder'), from ``[shape-nouns]`` in templates/ (a
    registered shape adds its own); 'object' where there is no one shape."""
    return wording()["shape-nouns"].get(kind, "object")


def fill(template: str, values: Mapping[str, Any], show: Callable[[Any], str]) -> str:
    """The template with each {name} replaced by ``show`` of that value (as the notes write it)."""
    out = []
    for literal, name, _spec, _conv in string.Formatter().parse(template):
        out.append(literal)
        if name is not None:
            out.append(_shown(values[name], show))
    return "".join(out)


def _shown(value: Any, show: Callable[[Any], str]) -> str:
    """One value of a sentence, as the notes write it (a message's text as it is)."""
    if isinstance(value, str):
        return show(value)
    from .core.display import as_math
    from .core.working import Phrase

    if isinstance(value, Phrase):
        return fill(wording()["phrases"][value.key], value.values, show)
    if isinstance(value, tuple) and value and not _is_vector(value):
        return _join([show(as_math(v)) for v in value])
    return show(as_math(value))


def _is_vector(value: tuple) -> bool:
    return len(value) == 3 and all(hasattr(v, "is_number") for v in value)


def _join(parts: list[str]) -> str:
    if len(parts) <= 1:
        return "".join(parts)
    return ", ".join(parts[:-1]) + " and " + parts[-1]


_ASCII = str.maketrans(
    {
        "·": ".",
        "−": "-",
        "–": "-",
        "—": "-",
        "≤": "<=",
        "≥": ">=",
        "‖": "|",
        "²": "^2",
        "√": "sqrt",
        "≈": "~",
        "∈": "in",
        "≠": "!=",
        "→": "->",
        **{chr(0x2080 + d): str(d) for d in range(10)},  # subscripts: P₀ → P0, v₁ → v1
        "∞": "oo",
        "±": "+/-",
        "§": "section ",
        "Π": "Pi",
        "Ω": "Omega",
        "…": "...",
        "×": "x",
        "³": "^3",
        "µ": "u",  # µs (the bench's times)
        "∴": "so",  # a student's own line, echoed
        "∵": "since",
        "⇒": "=>",
        "∓": "-/+",
        "⋅": ".",
        "Δ": "D",  # b² − 4ac, as the readers read D
    }
)


def ascii_text(text: str) -> str:
    """The sentence with the notes' symbols spelt in ASCII (for --plain)."""
    return text.translate(_ASCII)


def for_output(text: str, plain: bool) -> str:
    """The text as it is, or spelt in ASCII for --plain."""
    return ascii_text(text) if plain else text


def step_sentence(step: Step, show: Callable[[Any], str]) -> str:
    try:
        template = wording()["steps"][step.key]
    except KeyError:
        raise KeyError(f"templates/steps.toml has no wording for the step {step.key!r}") from None
    return fill(template, step.values, show)


def message(key: str, **values: object) -> str:
    """A one-line message of the command line (templates/steps-messages.toml), filled as text."""
    return fill(wording()["messages"][key], {k: str(v) for k, v in values.items()}, str)


def tutor_line(key: str, plain: bool = False, **values: Any) -> str:
    """A sentence of the tutor ([tutor] in templates/steps-tutor.toml), filled as text; ASCII
    when ``plain``."""
    text = wording()["tutor"][key].format(**values)
    return ascii_text(text) if plain else text


def title(derivation: Derivation, show: Callable[[Any], str]) -> str:
    return fill(wording()["titles"][derivation.key], derivation.values, show)
