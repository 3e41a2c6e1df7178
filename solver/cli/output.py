"""Print a solved problem: the working in the terminal, or JSON."""

from __future__ import annotations

from ..core.results import Solution
from ..render.jsonout import solution_json
from ..render.terminal import DerivationView
from .common import console, print_json


def show_solution(solution: Solution, as_json: bool = False, plain: bool = False) -> None:
    if as_json:
        print_json(solution_json(solution))
        return
    console(plain).print(DerivationView(solution.derivation, plain=plain))
