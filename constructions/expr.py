"""The tiny expression language of Monge's honesty rules, parsed and evaluated without ``eval``.

An expression is made of names (``c``, ``h_c``), components (``P[0]``), numbers, unary minus,
``+ - * /``, parentheses and ``abs(…)``; at most :data:`MAX_NAMES` names. No powers, roots or
trigonometry: a quantity that needs them is drawn, not computed. The given expressions of the
protocol (a length or an angle laid off) and the declared formulas of results (an area as
``0.5*c*h_c``, a reading's magnitude as ``abs(alpha)``) are written in it.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

from drafting.core.errors import UserError

MAX_NAMES = 2

_TOKEN = re.compile(r"\s*(?:(\d+(?:\.\d*)?|\.\d+)|([A-Za-z_][A-Za-z_0-9]*)|(.))")


class ExprError(UserError):
    """An expression outside the tiny language, or a name it does not know."""


def names(expr: str) -> list[str]:
    """The names an expression uses, in order (``P[0]`` counts as ``P``)."""
    return [t[1] for t in _tokens(expr) if t[0] == "name"]


def evaluate(expr: str, env: Mapping[str, Any]) -> float:
    """The value of ``expr`` with the names of ``env`` (numbers, or lists for ``P[i]``)."""
    return _Parser(expr, env).run()


def _tokens(expr: str) -> list[tuple[str, str]]:
    out: list[tuple[str, str]] = []
    pos = 0
    text = expr.rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:  # pragma: no cover - the pattern matches any character
            raise ExprError(f"{expr!r}: cannot read it at {pos}")
        num, name, sym = m.groups()
        if num is not None:
            out.append(("num", num))
        elif name is not None:
            out.append(("name", name))
        elif sym in "+-*/()[]":
            out.append(("sym", sym))
        else:
            raise ExprError(f"{expr!r}: {sym!r} is not in the language (names, numbers, + - * /, abs)")
        pos = m.end()
    return out


class _Parser:
    def __init__(self, expr: str, env: Mapping[str, Any]) -> None:
        self.expr, self.env = expr, env
        self.toks = _tokens(expr)
        self.i = 0
        self.used = 0

    def run(self) -> float:
        v = self.sum()
        if self.i != len(self.toks):
            raise self.error(f"unexpected {self.toks[self.i][1]!r}")
        return v

    def error(self, why: str) -> ExprError:
        return ExprError(f"{self.expr!r}: {why}")

    def peek(self) -> tuple[str, str] | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self, sym: str) -> bool:
        if self.peek() == ("sym", sym):
            self.i += 1
            return True
        return False

    def sum(self) -> float:
        v = self.product()
        while True:
            if self.take("+"):
                v += self.product()
            elif self.take("-"):
                v -= self.product()
            else:
                return v

    def product(self) -> float:
        v = self.unary()
        while True:
            if self.take("*"):
                v *= self.unary()
            elif self.take("/"):
                d = self.unary()
                if d == 0:
                    raise self.error("division by zero")
                v /= d
            else:
                return v

    def unary(self) -> float:
        if self.take("-"):
            return -self.unary()
        return self.atom()

    def atom(self) -> float:
        t = self.peek()
        if t is None:
            raise self.error("ends too early")
        self.i += 1
        kind, text = t
        if kind == "num":
            return float(text)
        if t == ("sym", "("):
            v = self.sum()
            if not self.take(")"):
                raise self.error("a ( without its )")
            return v
        if kind == "name" and text == "abs" and self.take("("):
            v = abs(self.sum())
            if not self.take(")"):
                raise self.error("abs( without its )")
            return v
        if kind != "name":
            raise self.error(f"unexpected {text!r}")
        self.used += 1
        if self.used > MAX_NAMES:
            raise self.error(f"more than {MAX_NAMES} names: draw it instead")
        if text not in self.env:
            raise self.error(f"{text!r} is not known here")
        value = self.env[text]
        if self.take("["):
            k = self.peek()
            if k is None or k[0] != "num" or not k[1].isdigit():
                raise self.error("an index is a whole number")
            self.i += 1
            if not self.take("]"):
                raise self.error("a [ without its ]")
            if not isinstance(value, (list, tuple)) or int(k[1]) >= len(value):
                raise self.error(f"{text}[{k[1]}] is not a component")
            value = value[int(k[1])]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(f"{text!r} is not a number")
        return float(value)
