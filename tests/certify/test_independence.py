"""The certifier's independence as one checkable rule: no module of ``amapf_verify/certify`` — nor anything it
imports, transitively, inside the project — imports ``planner`` or ``proofs``.

The imports are read from the source (``ast``), every ``import`` statement anywhere in a module counted (a lazy
import inside a function would load the planner just the same when it runs)."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PROJECT = ("amapf_verify", "planner", "proofs")
FORBIDDEN = ("planner", "proofs")


def _module_file(name: str) -> "Path | None":
    """The source file of a project module (a package's ``__init__.py``), or None outside the project."""
    base = ROOT.joinpath(*name.split("."))
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    return None


def _imports(name: str, path: Path) -> set:
    """The project modules ``name`` (at ``path``) imports, absolute names; importing ``a.b.c`` also runs ``a``
    and ``a.b``, so those count too."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        targets = []
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[:len(parts) - node.level + 1])
                base = f"{base}.{node.module}" if node.module else base
            else:
                base = node.module
            targets = [base] + [f"{base}.{alias.name}" for alias in node.names]
        for target in targets:
            if target.split(".")[0] not in PROJECT:
                continue
            parts = target.split(".")
            for k in range(1, len(parts) + 1):
                prefix = ".".join(parts[:k])
                if _module_file(prefix) is not None:
                    found.add(prefix)
    return found


def reachable_from_certify() -> dict:
    """Every project module reachable from ``amapf_verify.certify``'s modules: name → the module that imports it
    first (to say how a forbidden module is reached)."""
    roots = ["amapf_verify.certify"] + [f"amapf_verify.certify.{p.stem}"
                                        for p in sorted((ROOT / "amapf_verify" / "certify").glob("*.py"))
                                        if p.stem != "__init__"]
    seen = {r: None for r in roots}
    todo = list(roots)
    while todo:
        name = todo.pop()
        for dep in sorted(_imports(name, _module_file(name))):
            if dep not in seen:
                seen[dep] = name
                todo.append(dep)
    return seen


def _chain(seen: dict, name: str) -> str:
    out = [name]
    while seen[out[-1]] is not None:
        out.append(seen[out[-1]])
    return " ← ".join(out)


def test_certify_never_reaches_planner_or_proofs():
    seen = reachable_from_certify()
    bad = [_chain(seen, name) for name in sorted(seen) if name.split(".")[0] in FORBIDDEN]
    assert not bad, "the certifier reaches " + "; ".join(bad)


def test_the_rule_sees_transitive_and_relative_imports():
    # the walk is not vacuous: it follows relative imports into geometry and numbers, and a package's __init__
    seen = reachable_from_certify()
    assert "amapf_verify.geometry.distances" in seen and "amapf_verify.numbers" in seen
    assert "amapf_verify.model.plan" in seen
    # and it would see a forbidden import: planner.safety imports planner.freespace
    assert "planner.freespace" in _imports("planner.safety", _module_file("planner.safety"))
