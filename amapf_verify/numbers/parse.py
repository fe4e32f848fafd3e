"""Exact number text: decimals, ``p/q`` and expressions of integers with + − * / ( ) and ``sqrt(…)``.

Grammar (the same one every kernel's ``to_str`` writes)::

    expr   := term (("+" | "-") term)*
    term   := unary (("*" | "/") unary)*
    unary  := ("-" | "+") unary | atom
    atom   := INTEGER | DECIMAL | "sqrt(" expr ")" | "(" expr ")"

DECIMAL is read as the exact decimal it spells (``"3.4641016151377545871"`` is that rational, ``"1e-19"`` is
10⁻¹⁹), never through a binary float.  We use Python's own parser (``ast``) for the syntax and walk only the node
types of this grammar, re-reading every numeric literal from its source text so nothing passes through a float.
"""

from __future__ import annotations

import ast
from fractions import Fraction
from typing import Callable

from gmpy2 import mpq


class NumberSyntaxError(ValueError):
    """The text is not a number of the grammar above."""


def decimal_to_rational(text: str) -> mpq:
    """The exact rational a decimal literal spells (``'2.5e-3'`` → 1/400).  NaN and infinities are rejected."""
    t = text.strip().replace("_", "")
    low = t.lower()
    if not t or "nan" in low or "inf" in low:
        raise NumberSyntaxError(f"not a finite decimal: {text!r}")
    try:
        f = Fraction(t)
    except (ValueError, ZeroDivisionError) as exc:
        raise NumberSyntaxError(f"not a decimal or p/q: {text!r}") from exc
    return mpq(f.numerator, f.denominator)


def parse_expression(text: str, number: Callable, sqrt: Callable):
    """Parse ``text`` building the value with ``number(mpq)`` for literals, ``sqrt`` and Python operators."""
    if not isinstance(text, str):
        raise NumberSyntaxError(f"expected a string, got {type(text).__name__}")
    src = text.strip()
    if not src:
        raise NumberSyntaxError("empty number")
    try:
        tree = ast.parse(src, mode="eval")
    except SyntaxError as exc:
        raise NumberSyntaxError(f"not a number expression: {text!r}") from exc

    def walk(node):
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise NumberSyntaxError(f"unexpected literal {node.value!r} in {text!r}")
            literal = ast.get_source_segment(src, node)
            return number(decimal_to_rational(literal))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = walk(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div)):
            a, b = walk(node.left), walk(node.right)
            if isinstance(node.op, ast.Add):
                return a + b
            if isinstance(node.op, ast.Sub):
                return a - b
            if isinstance(node.op, ast.Mult):
                return a * b
            if b == 0:  # every kernel's == is exact against 0 for numbers built from text
                raise NumberSyntaxError(f"division by zero in {text!r}")
            return a / b
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id == "sqrt"
            and len(node.args) == 1
            and not node.keywords
        ):
            try:
                return sqrt(walk(node.args[0]))
            except ValueError as exc:
                raise NumberSyntaxError(f"{exc} in {text!r}") from exc
        raise NumberSyntaxError(
            f"unsupported syntax {ast.get_source_segment(src, node)!r} in {text!r} "
            "(allowed: integers, decimals, p/q, + - * / ( ) and sqrt(...))"
        )

    return walk(tree.body)
