"""b² − 4ac of rational a, b, c worked out in whole numbers (issue 24) is sympy's own value,
node for node; anything else still goes through sympy's arithmetic and ``simplest``."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from solver.core.exact import discriminant, simplest


@pytest.mark.parametrize("seed", range(5))
def test_rational_discriminant_is_sympys_value(seed: int) -> None:
    rng = random.Random(seed)
    for _ in range(400):
        a, b, c = (sp.Rational(rng.randint(-60, 60), rng.randint(1, 15)) for _ in range(3))
        found = discriminant(a, b, c)
        assert sp.srepr(found) == sp.srepr(simplest(b**2 - 4 * a * c))


def test_a_discriminant_with_a_surd_or_a_symbol_is_sympys() -> None:
    r2 = sp.sqrt(2)
    assert discriminant(sp.Integer(1), 2 * r2, sp.Integer(1)) == 4
    assert discriminant(sp.Integer(2), r2, sp.Rational(-1, 2)) == 6
    k = sp.Symbol("k")
    assert discriminant(sp.Integer(1), k, sp.Integer(1)) == k**2 - 4
    assert discriminant(sp.Integer(3), sp.Integer(-6), sp.Integer(3)) == 0
