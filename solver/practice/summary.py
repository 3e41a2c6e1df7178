"""The one-line answer of a practice problem: what the ray itself does, in words.

The answer key's ``status`` is the ray's too ('miss' when the box is behind the ray's start,
:mod:`solver.practice.key`); this line says what the ray does, read from the engine's
result by the kind's answer form (:mod:`solver.answer_forms`), never decided again here. Its
sentences are in ``[practice-answers]`` of templates/steps-practice.toml.

    answer(solution)                 -> (template, values) for any output format
    answer_text(solution, "unicode") -> 'Answer: the ray hits the front of the plane at …'
"""

from __future__ import annotations

from functools import partial
from typing import Any

from ..answer_forms import Noun
from ..core.results import Solution
from ..printing import fmt
from ..problems import of
from ..words import ascii_text, fill, wording

Answer = tuple[str, dict[str, Any]]


def _words(key: str) -> str:
    return wording()["practice-answers"][key]


def answer(solution: Solution) -> Answer:
    """The sentence of [practice-answers] that says what the ray does, and its values (the
    kind's answer form chooses them; a shape it names is written in here as its noun)."""
    key, found = of(solution.kind).answer.sentence(solution)
    template = _words(key)
    values = {}
    for name, value in found.items():
        if isinstance(value, Noun):
            template = template.replace("{" + name + "}", wording()["shape-nouns"][value.kind])
        else:
            values[name] = value
    return template, values


def answer_text(solution: Solution, style: str = "unicode") -> str:
    """The one-line answer with its values printed in ``style``: unicode, or ascii (its words
    spelt in ASCII too, as --plain writes them)."""
    template, values = answer(solution)
    text = fill(template, values, partial(fmt, style=style))
    return ascii_text(text) if style == "ascii" else text
