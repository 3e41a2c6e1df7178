"""The sentences of the working, read once from ``templates/steps.toml`` and filled per format."""

from __future__ import annotations

import string
import tomllib
from collections.abc import Callable, Mapping
from functools import cache
from typing import TYPE_CHECKING, Any

from .resources import templates_dir

if TYPE_CHECKING:  # the working's model (sympy) loads with the first value shown, not here
    from .core.derivation import Derivation, Step


@cache
def wording() -> dict[str, dict[str, str]]:
    """{'titles': {...}, 'steps': {...}} from templates/steps.toml and steps-*.toml beside it.

    Each area (scenes, checking, accuracy modes) keeps its words in its own file; a key
    defined twice is an error, so one sentence never silently replaces another.
    """
    merged: dict[str, dict[str, str]] = {"titles": {}, "steps": {}}
    for path in sorted(templates_dir().glob("steps*.toml")):
        with open(path, "rb") as f:
            data = tomllib.load(f)
        for section, table in data.items():
            target = merged.setdefault(section, {})
            clash = set(target) & set(table)
            if clash:
                raise KeyError(f"{path.name} defines {sorted(clash)} again")
            target.update(table)
    return merged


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


def title(derivation: Derivation, show: Callable[[Any], str]) -> str:
    return fill(wording()["titles"][derivation.key], derivation.values, show)
