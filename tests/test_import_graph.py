"""The house's plan, read from the source: every ``import`` of the three packages (amapf_verify, planner, proofs) as
an arrow between rooms, and the rule that arrows only point down the floors and never go round a circle
(docs/ARCHITECTURE.md in /work/shared, issue 21).

A room is a subpackage of ``amapf_verify`` (numbers, geometry, …), a top-level module of it (cli, pipeline, …), or
one of the packages ``planner`` and ``proofs``.  Imports inside functions count too: a lazy import is still a
dependency.  ``python tests/test_import_graph.py`` prints the counts and the offending arrows.
"""

from __future__ import annotations

import ast
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("amapf_verify", "planner", "proofs")

#: the floors, bottom first: a room may import rooms on its own floor or below, never above.  The ground floor holds
#: the numbers and the small utilities every floor uses (errors, exact JSON, atomic outputs, extras, progress).
FLOORS = [
    {"numbers", "amapf_verify", "errors", "jsonio", "outputs", "extras", "progress", "junit"},
    {"geometry"},
    {"model"},
    {"planner", "certify", "proofs", "schedule"},
    {"search", "sweep", "report", "strategies", "engines", "hypothesis_plugin"},
    {"commands", "pipeline", "cli", "__main__"},
]


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def modules() -> "dict[str, Path]":
    return {module_name(p): p for top in PACKAGES for p in sorted((ROOT / top).rglob("*.py"))}


def module_arrows() -> "dict[str, set[str]]":
    """module → the modules of the three packages it imports (anywhere in its text)."""
    mods = modules()
    arrows: "dict[str, set[str]]" = defaultdict(set)
    for name, path in mods.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                    source = ".".join(base + ([node.module] if node.module else []))
                else:
                    source = node.module
                submodules = [f"{source}.{a.name}" for a in node.names if f"{source}.{a.name}" in mods]
                targets = submodules or [source]
            else:
                continue
            for target in targets:
                while target and target not in mods:  # ``import a.b.c`` of a name inside a.b
                    target = target.rpartition(".")[0]
                if target and target != name:
                    arrows[name].add(target)
    return arrows


#: subpackages that are part of another room: the importers are the model's readers and writers of other tools'
#: formats (MovingAI, DiscoPygal), and the model's shipped instances include such files, so the two read each other
SAME_ROOM = {"importers": "model"}

#: arrows known to point up, each with who removes it; the test fails when one goes (remove it here) or one comes
KNOWN_UPWARD: set = set()  # none: every arrow points down the floors


def room(module: str) -> str:
    parts = module.split(".")
    if parts[0] != "amapf_verify":
        return parts[0]
    name = parts[1] if len(parts) > 1 else "amapf_verify"
    return SAME_ROOM.get(name, name)


def floor(room_name: str) -> int:
    for level, rooms in enumerate(FLOORS):
        if room_name in rooms:
            return level
    raise AssertionError(f"room {room_name!r} is on no floor: add it to FLOORS in tests/test_import_graph.py")


def room_arrows() -> "set[tuple[str, str]]":
    return {(room(a), room(b)) for a, targets in module_arrows().items() for b in targets if room(a) != room(b)}


def cycles(arrows: "set[tuple[str, str]] | dict[str, set[str]]") -> "list[list[str]]":
    """The strongly connected components with more than one node (Tarjan), each sorted: the circles."""
    graph: "dict[str, set[str]]" = defaultdict(set)
    pairs = arrows if isinstance(arrows, set) else {(a, b) for a, bs in arrows.items() for b in bs}
    for a, b in pairs:
        graph[a].add(b)
        graph[b]
    index: "dict[str, int]" = {}
    low: "dict[str, int]" = {}
    stack: "list[str]" = []
    on_stack: "set[str]" = set()
    out: "list[list[str]]" = []

    def visit(v: str) -> None:  # recursion depth ≤ the number of modules (~200)
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(out)


def upward(arrows: "set[tuple[str, str]]") -> "list[tuple[str, str]]":
    return sorted((a, b) for a, b in arrows if floor(b) > floor(a))


def summary() -> dict:
    mods = module_arrows()
    rooms = room_arrows()
    return {"modules": len(modules()), "module arrows": sum(len(t) for t in mods.values()),
            "module circles": cycles(mods), "rooms": len({room(m) for m in modules()}), "room arrows": len(rooms),
            "upward arrows": upward(rooms), "room circles": cycles(rooms)}


def test_every_room_is_on_a_floor():
    for name in modules():
        floor(room(name))


def test_no_arrow_points_up_a_floor():
    assert set(upward(room_arrows())) == KNOWN_UPWARD


def test_no_circle_between_rooms():
    assert cycles(room_arrows() - KNOWN_UPWARD) == []


def test_no_circle_between_modules():
    assert cycles(module_arrows()) == []


def test_the_certifier_never_imports_the_planner_or_the_proofs():
    assert {(a, b) for a, b in room_arrows() if a == "certify" and b in ("planner", "proofs")} == set()


if __name__ == "__main__":
    for key, value in summary().items():
        print(f"{key}: {len(value) if isinstance(value, list) else value}"
              + (f"  {value}" if isinstance(value, list) and value else ""))
    sys.exit(0)
