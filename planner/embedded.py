"""Instances shipped with the planner (``planner/instances/*.json``): used by the tests, the demo and CI."""

from __future__ import annotations

from importlib import resources

from amapf_verify.errors import MalformedInput
from amapf_verify.model import Instance, load_instance


def _folder():
    return resources.files(__package__) / "instances"


def names() -> list[str]:
    """The embedded instances' names, sorted."""
    return sorted(p.name[:-5] for p in _folder().iterdir() if p.name.endswith(".json"))


def load(name: str) -> Instance:
    """The embedded instance called ``name`` (see :func:`names`)."""
    path = _folder() / f"{name}.json"
    if name not in names() or not path.is_file():  # a name, never a path: embedded:../x must not load any file
        raise MalformedInput(f"no embedded instance {name!r} (known: {', '.join(names())})", "embedded")
    return load_instance(path.read_text(encoding="utf-8"))
