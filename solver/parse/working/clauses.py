"""Where a sentence of working splits, and what its words say a chain is about: a ';' among
the maths ends a clause (a full stop is prepared as one: "n = (0, 1, 0). The vector L … the
light source" gives n no role), and "the z-value of the direction v = −0·5" names v's
z-component (v_z = −0·5), as the notes write it."""

from __future__ import annotations

import re
from typing import Any

from .. import Token

#: a word naming one component of a vector: z_value, x_component, y_coordinate (as prepared)
_COMPONENT_WORD = re.compile(r"([xyz])_(?:value|component|coordinate)\Z")
#: the vectors whose components are named so
_BASES = ("n", "v", "L", "R", "P", "C")


def clause_ends(tokens: list[Token], start: int, end: int) -> list[int]:
    """The tokens of [start, end) that are a ';' outside every bracket."""
    depth, ends = 0, []
    for k in range(start, end):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0 and tokens[k].kind == ";":
            ends.append(k)
    return ends


def component_of(words: Any, chain: Any) -> str | None:
    """The component name (v_z) a chain labelled with a vector gives, when the ``words`` just
    before it name a component of that vector ("the z-value of the direction v = …")."""
    label = chain.label
    if not isinstance(words, tuple) or chain.continued or label.arg is not None:
        return None
    if label.name not in _BASES or "of" not in words[-3:]:
        return None
    named = [m[1] for w in words[-4:] if (m := _COMPONENT_WORD.match(w))]
    return f"{label.name}_{named[-1]}" if named else None
