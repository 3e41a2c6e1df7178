"""The expression grammar: a recursive-descent :class:`Parser` over the tokens, building sympy.

Grammar (``·``, ``×``, ``*`` and juxtaposition all multiply)::

    sequence   := item ((',' | ';' | 'and' | newline) item)*
    item       := word | expression ['=' expression]
    equation   := expression '=' expression
    expression := term (('+' | '-') term)*
    term       := unary (('*' | '/') unary | power)*      -- 2y, t(1, 0, -2), 2√3
    unary      := ('+' | '-')* power
    power      := postfix ('^' ('+' | '-')* postfix)*    -- right-associative, exponents 0…4
    postfix    := atom ('²' | '³' | …)*
    atom       := number | variable | '(' expression [',' expression ',' expression] ')'
                | ('√' | 'sqrt') (atom | '-' atom)

Values are exact: numbers are Rationals, only x, y, z, t become Symbols (real), square roots are
of rational numbers only. Nothing here ever evaluates text. :class:`Parser` takes its
errors for the commonest slips from :mod:`.mistakes` and its operations from :mod:`.ops`.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from typing import TypeVar

import sympy as sp

from ..core.vector import Vec3
from ..errors import LimitError
from . import values as V
from .cursor import KEYWORDS, SYMBOLS, VARIABLES, Equation, Item, Located, Word
from .cursor import T as T  # T, X, Y, Z: objects and forms import them from here
from .cursor import X as X
from .cursor import Y as Y
from .cursor import Z as Z
from .mistakes import Mistakes
from .ops import Operators
from .quick import alone
from .tokens import Token
from .values import Term, Value, VecTerm, unwrap

_SQRT_NAME = re.compile(r"sqrt(\d+)\Z")
_T = TypeVar("_T")
_UNITS = {"i": (1, 0, 0), "j": (0, 1, 0), "k": (0, 0, 1)}  # when the text writes 3i − j + 2k
_MORE = ("sup", "op")  # what may follow an exponent and change it
_FACTOR_KINDS = frozenset({"num", "(", "sqrt", "name"})  # the kinds that can start a factor

__all__ = [
    "KEYWORDS",
    "SYMBOLS",
    "VARIABLES",
    "Equation",
    "Item",
    "Located",
    "Parser",
    "Word",
    "parse_equation",
    "parse_expression",
]


class Parser(Mistakes, Operators):
    """The grammar's rules as methods on a :class:`Cursor` (same constructor arguments).

    Build another grammar (answers, scenes) by calling :meth:`sequence`, :meth:`item`,
    :meth:`equation`, :meth:`expression`, :meth:`scalar`, :meth:`vector`, :meth:`accept_word`
    and :meth:`expect_end` on it.
    """

    _in_right_side = False  # set while reading the right side of an equation
    _quick = True  # whether the quick paths may be taken: not where a subclass reads atoms

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        rules = ("_atom", "_power", "_postfix", "_unary", "_term", "_name")
        cls._quick = all(getattr(cls, name) is getattr(Parser, name) for name in rules)

    _depth = 0  # how many brackets deep the expression being read is

    # ----- public grammar ---------------------------------------------------------------------

    def value(self) -> sp.Expr | Vec3:
        """An expression: a sympy scalar or a Vec3."""
        return unwrap(self.expression())

    def scalar(self) -> sp.Expr:
        """An expression that must be a scalar."""
        tok = self.peek()
        value = self.expression()
        if isinstance(value, VecTerm):
            raise self.error("expected a number or expression, but this is a vector", tok)
        return value.expr

    def vector(self) -> Vec3:
        """An expression that must be a vector."""
        tok = self.peek()
        value = self.expression()
        if not isinstance(value, VecTerm):
            if self.at(",") and not self.tight_comma(self.i):
                shown = self.text[tok.pos :].strip()
                raise self.error(
                    "a vector needs brackets around its components",
                    tok,
                    f"write ({shown})",
                )
            raise self.error(
                "expected a vector (x, y, z), but this is a single number",
                tok,
                "write a vector as (1, 0, -2)",
            )
        return value.vec3()

    def equation(self) -> Equation:
        """``expression = expression``."""
        start = self.peek()
        lhs = self.expression()
        if self.at("rel"):
            raise self.error(
                f"'{self.source(self.peek())}' is an inequality", hint="write an equation with '='"
            )
        if not self.at("="):
            if self.at_end() or self.at(",") or self.at(";"):
                raise self._no_equals(start, lhs)
            raise self.error(f"expected '=' but found {self.peek()}")
        self.advance()
        rhs = self._right_side()
        if self.at("="):
            raise self.error("two '=' signs in one equation", hint="separate equations with commas")
        return Equation.of(lhs, rhs, start.pos, self.end_column())

    def item(self) -> Item:
        """A word (any name that cannot start an expression), an equation, or an expression."""
        tok = self.peek()
        if tok.kind == "name" and not self._is_expression_name(tok.text):
            self.advance()
            return Word(tok.text.lower(), tok.pos)
        lhs = self.expression()
        if self.accept("="):
            rhs = self._right_side()
            return Equation.of(lhs, rhs, tok.pos, self.end_column())
        return unwrap(lhs)

    def sequence(self, item: Callable[[], _T] | None = None) -> list[Located[_T]]:
        """Items separated by ',', ';', 'and' or line breaks (or nothing before ``y =``)."""
        read = item or self.item
        items: list[Located[_T]] = []
        while True:
            start = self.peek().pos
            value = read()
            items.append(Located(value, start, self.end_column()))  # type: ignore[arg-type]
            if self.at(",") or self.at(";"):
                self.check_comma_decimal(self.i)
                self.advance()
                self.accept_word("and")
            elif not (
                self.accept_word("and")
                or (self.peek().newline and not self.at_end())
                or self.at_equation_start()  # x = 0 x = 5: a space is enough between equations
            ):
                return items
            if self.at_end():
                return items

    # ----- expression grammar -----------------------------------------------------------------

    def expression(self) -> Value:
        """A scalar or vector expression (unwrap it with :func:`unwrap`)."""
        if self._quick and (value := alone(self)) is not None:
            return value  # a number, minus one or a variable alone: what the rules make
        left = self._term()
        while (tok := self.tokens[self.i]).kind == "op" and tok.text in ("+", "-"):
            self.i += 1  # advance() past an operator: the grammar reads self.tokens[self.i]
            left = self._add(left, self._term(), tok)
        return left

    def _term(self) -> Value:
        left = self._unary() if self.tokens[self.i].kind == "op" else self._power()
        while True:
            tok = self.tokens[self.i]
            kind = tok.kind
            if kind == "op":
                if tok.text not in "*/":  # + - end the term
                    return left
                self.i += 1
                right = self._unary() if self.tokens[self.i].kind == "op" else self._power()
                left = (
                    self._mul(left, right, tok) if tok.text == "*" else self._div(left, right, tok)
                )
            elif (
                kind in _FACTOR_KINDS
                and self._starts_factor(tok)
                and not tok.newline
                and not self._next_equation(tok)
            ):
                if kind == "num":
                    raise self._missing_operator(tok)
                left = self._mul(left, self._power(), tok)
            else:
                return left

    def _right_side(self) -> Value:
        """The right side of an equation, where ``name =`` can only start the next equation."""
        self._in_right_side = True
        try:
            return self.expression()
        finally:
            self._in_right_side = False

    def _next_equation(self, tok: Token) -> bool:
        """``x = 1 + t y = 0``: on a right side, a spaced ``y =`` starts the next equation."""
        if not self._in_right_side:
            return False
        prev = self.previous
        return self.at_equation_start() and prev is not None and prev.end < tok.pos

    def _starts_factor(self, tok: Token) -> bool:
        if tok.kind in ("num", "(", "sqrt"):
            return True
        if self.basis and tok.kind == "name" and tok.text in _UNITS:
            return True
        return tok.kind == "name" and tok.text.lower() not in self.words

    def _is_expression_name(self, name: str) -> bool:
        return (
            name == "sqrt"
            or bool(_SQRT_NAME.match(name))
            or (bool(name) and all(c in self.variables for c in name))
        )

    def _unary(self) -> Value:
        if not ((tok := self.tokens[self.i]).kind == "op" and tok.text in ("+", "-")):
            return self._power()  # the commonest case: no sign
        negative = False
        while self.at("op", "+") or self.at("op", "-"):
            negative ^= self.advance().text == "-"
        value = self._power()
        return V.neg(value) if negative else value

    def _power(self) -> Value:
        base = self._atom()
        while (tok := self.tokens[self.i]).kind == "sup":  # _postfix, without its call
            self.advance()
            base = self._raise(base, V.number(tok.value), tok)  # type: ignore[arg-type]
        if tok.kind != "op" or tok.text != "^":
            return base
        n = self.tokens[self.i + 1]  # '^' is not the end; a number after it is not either
        if self._quick and n.exact is not None and self.tokens[self.i + 2].kind not in _MORE:
            self.i += 2  # base ^ a number alone: what the chain below makes of it
            return self._raise(base, V.number(n.exact, n.value), tok)  # type: ignore[arg-type]
        chain: list[tuple[Token, Value]] = []
        while self.at("op", "^"):
            tok = self.advance()
            negative = False
            while self.at("op", "+") or self.at("op", "-"):
                negative ^= self.advance().text == "-"
            operand = self._postfix()
            chain.append((tok, V.neg(operand) if negative else operand))
        exponent = chain[-1][1]  # right-associative: a^b^c = a^(b^c), each exponent checked
        for k in range(len(chain) - 1, 0, -1):
            exponent = self._raise(chain[k - 1][1], exponent, chain[k][0])
        return self._raise(base, exponent, chain[0][0])

    def _postfix(self) -> Value:
        value = self._atom()
        while self.tokens[self.i].kind == "sup":
            tok = self.advance()
            value = self._raise(value, V.number(tok.value), tok)  # type: ignore[arg-type]
        return value

    def _atom(self) -> Value:
        tok = self.tokens[self.i]
        if tok.kind == "num":
            self.i += 1  # advance(): a number is never the end
            if tok.exact is None:
                return Term(tok.value)  # type: ignore[arg-type]
            return V.number(tok.exact, tok.value)  # type: ignore[arg-type]
        if tok.kind == "(":
            return self._group()
        if tok.kind == "sqrt":
            self.advance()
            return self._sqrt(tok)
        if tok.kind == "name":
            return self._name()
        prev = self.previous
        if tok.kind == "end":
            message = f"the input ends too early: expected a value after {prev}"
        elif prev is None:
            message = f"expected a value but found {tok}"
        else:
            message = f"expected a value after {prev} but found {tok}"
        raise self.error(message, tok)

    def _group(self) -> Value:
        self._depth += 1
        try:
            return self._group_items()
        finally:
            self._depth -= 1

    def _group_items(self) -> Value:
        opener = self.advance()
        if self.at(")"):
            raise self.error("empty brackets '()'", opener, "put a number or a vector inside")
        items = [self.expression()]
        commas: list[int] = []
        while self.at(","):
            commas.append(self.i)
            self.advance()
            if self.at(")"):
                raise self.error("a comma with nothing after it", self.tokens[commas[-1]])
            items.append(self.expression())
        if not self.at(")"):
            found = self.peek()
            raise self.error(
                f"expected ',' or ')' but found {found}",
                hint="separate the components of a vector with commas, as in (1, 0, -2)"
                if found.kind in (";", ":")
                else None,
            )
        self.advance()
        if len(items) == 1:
            return items[0]
        if len(items) != 3:
            raise self._not_three(len(items), commas, opener)
        if any(isinstance(c, VecTerm) for c in items):
            raise self.error("a vector cannot have a vector as a component", opener)
        return VecTerm(tuple(items))  # type: ignore[arg-type]

    def _sqrt(self, tok: Token) -> Value:
        """The operand of √ / sqrt: an atom (optionally negated)."""
        if self.at("sqrt") or self.at("name", "sqrt") or self.at_word("sqrt"):
            raise LimitError(
                f"a surd inside a surd (column {self.peek().pos + 1}) is not supported: "
                "raysolve takes square roots of rational numbers only"
            )
        negative = False
        while self.at("op", "-") or self.at("op", "+"):
            negative ^= self.advance().text == "-"
        if self.at_end():
            raise self.error("√ with nothing after it", tok, "write sqrt(2) or √2")
        arg = self._atom()
        if negative:
            arg = V.neg(arg)
        return self._root(arg, tok)

    def _name(self) -> Value:
        tok = self.advance()
        name = tok.text
        if name in self.variables:
            return V.variable(VARIABLES.index(name))
        if self.basis and name in _UNITS:
            return VecTerm(tuple(V.number(c) for c in _UNITS[name]))  # type: ignore[arg-type]
        if name == "sqrt":
            return self._sqrt(tok)
        match = _SQRT_NAME.match(name)
        if match:
            return self._root(V.number(int(match.group(1))), tok)
        if len(name) > 1 and all(c in self.variables for c in name):  # xy, 2xyz
            value: Term = V.variable(VARIABLES.index(name[0]))
            for c in name[1:]:
                value = V.mul(value, V.variable(VARIABLES.index(c)))
            return value
        raise self._unknown_name(tok)


@V.remembered
@V.guarded
def parse_expression(text: str, variables: Iterable[str] = VARIABLES) -> sp.Expr:
    """A scalar expression in ``variables`` (symbols are real: ``Symbol('t', real=True)``)."""
    p = Parser(text, variables, what="an expression", hint="write an expression such as 2x - z")
    value = p.scalar()
    p.expect_end()
    return value


@V.remembered
@V.guarded
def parse_equation(text: str, variables: Iterable[str] = VARIABLES) -> tuple[sp.Expr, sp.Expr]:
    """A scalar equation ``lhs = rhs`` → (lhs, rhs); use :meth:`Parser.equation` for vectors."""
    p = Parser(text, variables, what="an equation", hint="write an equation such as 3t = 2")
    eq = p.equation()
    p.expect_end()
    for side in (eq.lhs, eq.rhs):
        if isinstance(side, Vec3):
            raise p.error("expected an equation between numbers, but one side is a vector", 0)
    return eq.lhs, eq.rhs  # type: ignore[return-value]
