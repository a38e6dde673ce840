"""Study expressions: a small grammar evaluated in floating point, so that no input can hang or
exhaust the runner.

  expr   := term (('+' | '-') term)*
  term   := unary (('*' | '/') unary)*
  unary  := ('+' | '-') unary | power
  power  := atom ('**' unary)?          (right-associative, as in Python)
  atom   := number | name | '(' expr ')'

Names are the swept variables (x, y). Every intermediate value is a finite double: an overflow,
a division by zero or a non-finite result is an error naming the expression. Expressions are at
most MAX_LENGTH characters and MAX_DEPTH nested levels, so parsing is linear and bounded.
"""

import math
import re

MAX_LENGTH = 200
MAX_DEPTH = 20
_TOKEN = re.compile(
    r"\s*(?:(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_]\w*)|(\*\*|[-+*/()]))"
)


class ExpressionError(ValueError):
    pass


def _tokens(text):
    pos, out = 0, []
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        m = _TOKEN.match(text, pos)
        if not m:
            raise ExpressionError(f"unexpected '{text[pos:].strip()[0]}' at character {pos + 1}")
        pos = m.end()
        number, name, op = m.groups()
        if number and not math.isfinite(float(number)):
            raise ExpressionError(
                f"the number {number} at character {m.start(1) + 1} is not finite"
            )
        out.append(("num", float(number)) if number else ("name", name) if name else ("op", op))
    return out


def _finite(value):
    if not math.isfinite(value):
        raise ExpressionError("the value is not finite")
    return value


class _Parser:
    def __init__(self, tokens, variables):
        self.tokens, self.pos, self.variables, self.depth = tokens, 0, variables, 0

    def peek(self):
        return self.tokens[self.pos] if self.pos < len(self.tokens) else (None, None)

    def take(self):
        token = self.peek()
        self.pos += 1
        return token

    def nested(self, parse):
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise ExpressionError(f"nested deeper than {MAX_DEPTH} levels")
        value = parse()
        self.depth -= 1
        return value

    def expr(self):
        value = self.term()
        while self.peek() in (("op", "+"), ("op", "-")):
            op = self.take()[1]
            rhs = self.term()
            value = _finite(value + rhs if op == "+" else value - rhs)
        return value

    def term(self):
        value = self.unary()
        while self.peek() in (("op", "*"), ("op", "/")):
            op = self.take()[1]
            rhs = self.unary()
            if op == "/" and rhs == 0.0:
                raise ExpressionError("division by zero")
            value = _finite(value * rhs if op == "*" else value / rhs)
        return value

    def unary(self):
        if self.peek() in (("op", "+"), ("op", "-")):
            op = self.take()[1]
            value = self.nested(self.unary)
            return -value if op == "-" else value
        return self.power()

    def power(self):
        base = self.atom()
        if self.peek() == ("op", "**"):
            self.take()
            exponent = self.nested(self.unary)
            try:
                return _finite(math.pow(base, exponent))
            except (OverflowError, ValueError):
                raise ExpressionError(
                    f"{base!r} ** {exponent!r} is not a finite real number"
                ) from None
        return base

    def atom(self):
        kind, value = self.take()
        if kind == "num":
            return value
        if kind == "name":
            if value not in self.variables or self.variables[value] is None:
                raise ExpressionError(
                    f"unknown name '{value}' (use {', '.join(sorted(self.variables))})"
                )
            return float(self.variables[value])
        if (kind, value) == ("op", "("):
            inner = self.nested(self.expr)
            if self.take() != ("op", ")"):
                raise ExpressionError("missing ')'")
            return inner
        raise ExpressionError("unexpected end" if kind is None else f"unexpected '{value}'")


def evaluate(text, variables):
    """The value of `text` (a str) with `variables` ({'x': 0.1, 'y': None}); ExpressionError
    names what is wrong."""
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"expression '{text[:40]}...' is longer than {MAX_LENGTH} characters")
    try:
        parser = _Parser(_tokens(text), variables)
        value = parser.expr()
        if parser.pos != len(parser.tokens):
            raise ExpressionError(f"unexpected '{parser.peek()[1]}'")
        return _finite(value)
    except ExpressionError as e:
        raise ExpressionError(f"expression '{text}': {e}") from None
