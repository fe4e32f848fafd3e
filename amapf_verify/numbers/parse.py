"""Exact number text — the one strict grammar every input reads (instances, plans, traces, command-line values).

Grammar (the same one every kernel's ``to_str`` writes)::

    expr    := term (("+" | "-") term)*
    term    := unary (("*" | "/") unary)*     -- left to right, at most one "/" per term: 4/1/2 is ambiguous
    unary   := ("-" | "+") unary | atom
    atom    := NUMBER | "sqrt" "(" expr ")" | "(" expr ")"
    NUMBER  := DIGITS ["." DIGITS] [("e" | "E") ["+" | "-"] DIGITS]  |  "." DIGITS [exponent]
    DIGITS  := one or more of the ASCII digits 0-9

Spaces between tokens are allowed; nothing else is (no ``_`` digit separators, no non-ASCII digits such as
``"١"``, no comments, no names but ``sqrt``).  ``*`` and ``/`` apply left to right, as in Python: ``"6/2*3"`` is
(6/2)·3 = 9, not 6/(2·3) — the exact kernel's ``to_str`` writes such terms (``X/2089*Y``).  ``"4/1/2"`` is refused
rather than read one way here and another way elsewhere: write ``"(4/1)/2"`` or ``"4/(1/2)"``.  A DECIMAL is the exact decimal it spells (``"1e-19"`` is
10⁻¹⁹), never a binary float.

Every number text is bounded *before* anything is expanded, so no input can hang the reader or exhaust the stack:
at most :data:`MAX_TEXT` characters, :data:`MAX_DIGITS` digits in a literal, exponents of magnitude at most
:data:`MAX_EXPONENT`, :data:`MAX_NESTING` levels of parentheses/signs and :data:`MAX_TERMS` literals.  A text
beyond a bound is :class:`NumberSyntaxError` naming the bound (exit 2 at the command line).

The parser is written by hand (a small recursive descent over a regular-expression tokenizer) because Python's
``ast`` — used before — accepts comments, ``_`` separators and Unicode digits, and recurses without a bound.
"""

from __future__ import annotations

import re
from typing import Callable

from gmpy2 import mpq, mpz

#: bounds on number text (see the module docstring); the exit-2 message names the one exceeded
MAX_TEXT = 100_000
MAX_DIGITS = 4000
MAX_EXPONENT = 4000
MAX_NESTING = 100
MAX_TERMS = 2000


class NumberSyntaxError(ValueError):
    """The text is not a number of the grammar above (or exceeds one of its bounds)."""


_NUMBER = r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_TOKEN = re.compile(rf"[ \t]*(?:(?P<num>{_NUMBER})|(?P<sqrt>sqrt)|(?P<op>[-+*/()]))", re.ASCII)
_DECIMAL = re.compile(rf"[ \t]*(?P<sign>[-+]?)(?P<int>[0-9]*)(?:\.(?P<frac>[0-9]*))?(?:[eE](?P<exp>[+-]?[0-9]+))?[ \t]*",
                      re.ASCII)


def _short(text: str) -> str:
    return repr(text) if len(text) <= 60 else repr(text[:57] + "...")


def decimal_to_rational(text: str) -> mpq:
    """The exact rational a decimal literal spells (``'2.5e-3'`` → 1/400), bounded (digits, exponent).

    This is the JSON reader's ``parse_float``: the literal is JSON's own grammar, so only the bounds are new."""
    if not isinstance(text, str):
        raise NumberSyntaxError(f"expected a string, got {type(text).__name__}")
    if len(text) > MAX_TEXT:
        raise NumberSyntaxError(f"number text longer than {MAX_TEXT} characters (the limit)")
    m = _DECIMAL.fullmatch(text)
    if m is None or not (m.group("int") or m.group("frac")):
        raise NumberSyntaxError(f"not a finite decimal: {_short(text)}")
    digits = (m.group("int") or "") + (m.group("frac") or "")
    significant = digits.lstrip("0")
    if len(significant) > MAX_DIGITS:
        raise NumberSyntaxError(f"number with {len(significant)} digits: more than {MAX_DIGITS} (the limit) in "
                                f"{_short(text)}")
    exp_text = m.group("exp")
    if exp_text is not None and len(exp_text.lstrip("+-").lstrip("0")) > len(str(MAX_EXPONENT)):
        raise NumberSyntaxError(f"exponent beyond ±{MAX_EXPONENT} (the limit) in {_short(text)}")
    exponent = int(exp_text) if exp_text is not None else 0
    if abs(exponent) > MAX_EXPONENT:
        raise NumberSyntaxError(f"exponent {exponent} beyond ±{MAX_EXPONENT} (the limit) in {_short(text)}")
    exponent -= len(m.group("frac") or "")
    value = mpq(mpz(significant or "0"))
    if significant:
        value = value * mpq(10) ** exponent if exponent >= 0 else value / mpq(10) ** (-exponent)
    return -value if m.group("sign") == "-" else value


def decimal_text(q, max_digits: int = 40) -> str:
    """A rational as the user would write it in a message: the exact decimal when it terminates in at most
    ``max_digits`` digits (``11/2`` → ``5.5``), else ``p/q``.  The inverse of :func:`decimal_to_rational` for
    messages; writers keep the kernels' ``to_str``."""
    q = mpq(q)
    if q.denominator == 1:
        return str(q.numerator)
    den, twos, fives = mpz(q.denominator), 0, 0
    while den % 2 == 0:
        den //= 2
        twos += 1
    while den % 5 == 0:
        den //= 5
        fives += 1
    places = max(twos, fives)
    if den != 1 or places > max_digits:
        return f"{q.numerator}/{q.denominator}"
    scaled = abs(q.numerator) * (mpz(10) ** places // q.denominator)
    whole, frac = divmod(int(scaled), 10 ** places)
    return f"{'-' if q < 0 else ''}{whole}.{str(frac).rjust(places, '0').rstrip('0')}"


def integer_text(text: str) -> int:
    """A JSON integer literal, bounded like every other number (JSON's ``parse_int``)."""
    digits = text.lstrip("-").lstrip("0")
    if len(digits) > MAX_DIGITS:
        raise NumberSyntaxError(f"integer with {len(digits)} digits: more than {MAX_DIGITS} (the limit)")
    return int(mpz(text))


def _tokens(src: str) -> list:
    out, pos, n = [], 0, len(src)
    while pos < n:
        if src[pos] in " \t":
            pos += 1
            continue
        m = _TOKEN.match(src, pos)
        if m is None or m.end() == pos:
            raise NumberSyntaxError(f"unexpected {src[pos]!r} at position {pos} in {_short(src)} "
                                    "(allowed: ASCII digits, decimals, p/q, + - * / ( ) and sqrt(...))")
        kind = m.lastgroup
        out.append((kind, m.group(kind), pos))
        pos = m.end()
    return out


def parse_expression(text: str, number: Callable, sqrt: Callable):
    """Parse ``text`` building the value with ``number(mpq)`` for literals, ``sqrt`` and Python operators."""
    if not isinstance(text, str):
        raise NumberSyntaxError(f"expected a string, got {type(text).__name__}")
    if len(text) > MAX_TEXT:
        raise NumberSyntaxError(f"number text longer than {MAX_TEXT} characters (the limit)")
    src = text.strip()
    if not src:
        raise NumberSyntaxError("empty number")
    toks = _tokens(src)
    literals = sum(1 for t in toks if t[0] == "num")
    if literals > MAX_TERMS:
        raise NumberSyntaxError(f"{literals} numbers in one expression: more than {MAX_TERMS} (the limit)")
    pos = 0
    depth = 0

    def peek():
        return toks[pos][1] if pos < len(toks) else None

    def take(expected=None):
        nonlocal pos
        if pos >= len(toks):
            raise NumberSyntaxError(f"unexpected end of {_short(src)}")
        tok = toks[pos]
        if expected is not None and tok[1] != expected:
            raise NumberSyntaxError(f"expected {expected!r} at position {tok[2]} in {_short(src)}")
        pos += 1
        return tok

    def enter():
        nonlocal depth
        depth += 1
        if depth > MAX_NESTING:
            raise NumberSyntaxError(f"nested more than {MAX_NESTING} levels deep (the limit) in {_short(src)}")

    def expr():
        value = term()
        while peek() in ("+", "-"):
            op = take()[1]
            rhs = term()
            value = value + rhs if op == "+" else value - rhs
        return value

    def term():
        value = unary()
        divided = False
        while peek() in ("*", "/"):
            tok = take()
            rhs = unary()
            if tok[1] == "*":
                value = value * rhs
                continue
            if divided:
                raise NumberSyntaxError(f"a second '/' at position {tok[2]} in {_short(src)} is ambiguous; "
                                        "use parentheses, e.g. (a/b)/c")
            divided = True
            if rhs == 0:  # every kernel's == is exact against 0 for numbers built from text
                raise NumberSyntaxError(f"division by zero in {_short(src)}")
            value = value / rhs
        return value

    def unary():
        if peek() in ("-", "+"):
            op = take()[1]
            enter()
            value = unary()
            _leave()
            return -value if op == "-" else value
        return atom()

    def _leave():
        nonlocal depth
        depth -= 1

    def atom():
        if pos >= len(toks):
            raise NumberSyntaxError(f"unexpected end of {_short(src)}")
        kind, value, at = toks[pos]
        if kind == "num":
            take()
            return number(decimal_to_rational(value))
        if kind == "sqrt":
            take()
            take("(")
            enter()
            inner = expr()
            _leave()
            take(")")
            try:
                return sqrt(inner)
            except ValueError as exc:
                raise NumberSyntaxError(f"{exc} in {_short(src)}") from exc
        if value == "(":
            take()
            enter()
            inner = expr()
            _leave()
            take(")")
            return inner
        raise NumberSyntaxError(f"unexpected {value!r} at position {at} in {_short(src)}")

    result = expr()
    if pos != len(toks):
        raise NumberSyntaxError(f"unexpected {toks[pos][1]!r} at position {toks[pos][2]} in {_short(src)}")
    return result
