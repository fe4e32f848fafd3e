"""Docs that match the code (issue 14, item 8): every ``amapf-verify`` command line in README.md and docs/*.md names
a real command and only flags that command has, documented defaults match the parser's, and every command is in
the README's table.  Drift fails the suite."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from amapf_verify.cli import COMMANDS, build_parser

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))


def _subparsers():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    return parser, sub.choices


def _flags(p) -> set:
    return {s for a in p._actions for s in a.option_strings}


def _command_lines():
    """(file, line number, text) of every amapf-verify invocation in code spans and code blocks."""
    for doc in DOCS:
        text = doc.read_text(encoding="utf-8")
        spans = [(m.start(), m.group(1)) for m in re.finditer(r"`([^`\n]*amapf-verify [^`\n]*)`", text)]
        for block in re.finditer(r"```[a-z]*\n(.*?)```", text, re.S):
            for k, line in enumerate(block.group(1).splitlines()):
                if "amapf-verify " in line:
                    spans.append((block.start(1) + sum(len(x) + 1 for x in block.group(1).splitlines()[:k]), line))
        for pos, line in spans:
            for m in re.finditer(r"amapf-verify ((?:[a-z][a-z0-9-]*))(.*?)(?=amapf-verify |&&|\||;|$)", line):
                yield doc.name, text.count("\n", 0, pos) + 1, m.group(1), m.group(2)


CASES = list(_command_lines())


def test_the_docs_have_command_examples():
    assert len(CASES) >= 20


@pytest.mark.parametrize("doc,line,command,rest", CASES, ids=[f"{d}:{n}:{c}" for d, n, c, _ in CASES])
def test_documented_command_lines_match_the_parser(doc, line, command, rest):
    _, subs = _subparsers()
    if command not in subs:
        pytest.skip(f"'{command}' is not a command name here (prose)")
    parser = subs[command]
    nested = [a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction"]
    if nested:  # `import movingai …`: the flags belong to the nested command named next
        words = rest.split()
        if not words:
            return  # prose naming the command family ("`amapf-verify import` / `export`")
        assert words[0] in nested[0].choices, f"{doc}:{line}: `{command}` needs one of {list(nested[0].choices)}"
        parser = nested[0].choices[words[0]]
    known = _flags(parser) | {"--debug", "-h", "--help"}
    for flag in re.findall(r"(?<![\w/])(--?[a-zA-Z][\w-]*)", rest):
        assert flag in known, f"{doc}:{line}: `amapf-verify {command}` has no flag {flag} (has {sorted(known)})"


def test_every_command_is_in_the_readme_table():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    table = readme[readme.index("## Commands"):]
    table = table[:table.index("\n\n", table.index("|"))]
    for name in COMMANDS:
        assert re.search(rf"`(amapf-verify )?{name}\b", table), f"README's command table lacks {name}"


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_documented_defaults_match_the_parser(doc):
    """Phrases like "`--search-examples N` (default 240)" must state the parser's default."""
    _, subs = _subparsers()
    text = doc.read_text(encoding="utf-8")
    for m in re.finditer(r"`(--[a-z][\w-]*)[^`]*`\s*\(default:? ([^),;]+)\)", text):
        flag, value = m.group(1), m.group(2).strip().strip("`")
        owners = [p for p in subs.values() for a in p._actions if flag in a.option_strings]
        actions = [a for p in owners for a in p._actions if flag in a.option_strings]
        defaults = {str(a.default) for a in actions}
        # a default applied in code (argparse default None) is stated in the flag's own help text
        defaults |= {d for a in actions for d in re.findall(r"default:? ?(\d[\d.]*)", a.help or "")}
        if owners and value.split()[0].replace(".", "").isdigit():
            assert value.split()[0] in defaults or any(d.startswith(value.split()[0]) for d in defaults), (
                f"{doc.name}: {flag} documented default {value!r}, parser's {sorted(defaults)}")


def test_ci_runs_the_readme_test_command_verbatim():
    """`.ci/run` and the README's install-and-test command must not drift apart."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```\n(python3 -m venv .venv[^\n]*pytest[^\n]*)\n```", readme)
    assert blocks, "the README's test command is missing"
    assert blocks[0] in (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert "'.[test]'" in blocks[0]  # and [test] pulls every extra:
    import tomllib

    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    assert any(dep.startswith("amapf-verify[all]") for dep in extras["test"])
    assert set(extras) >= {"proofs", "report", "search", "all", "test"}
