"""Instances shipped with the toolkit (``amapf_verify/model/instances/``): read by ``check``, ``validate`` and
every command through ``embedded:NAME``, the tests, the demo and CI.

Three kinds of file, each one instance named by its stem:

* ``NAME.json`` — an instance in this toolkit's format;
* ``NAME.map`` + ``NAME.scen`` — a MovingAI map and scenario, imported on loading (every usable scenario row, the
  importer's default radius 1/5; :mod:`amapf_verify.importers.movingai`);
* ``NAME.discopygal.json`` — a DiscoPygal scene, imported on loading (:mod:`amapf_verify.importers.discopygal`).

The imported ones run the importers on every demo and CI run, so a scene of another tool is carried through
plan → check → report like the hand-written instances.
"""

from __future__ import annotations

from importlib import resources

from amapf_verify.errors import MalformedInput
from amapf_verify.model import Instance, load_instance

DISCOPYGAL_SUFFIX = ".discopygal.json"


def _folder():
    return resources.files(__package__) / "instances"


def _kind(filename: str) -> "tuple[str, str] | None":
    """(name, kind) of an instance file in the folder, or None for files that are not one (a .scen)."""
    if filename.endswith(DISCOPYGAL_SUFFIX):
        return filename[:-len(DISCOPYGAL_SUFFIX)], "discopygal"
    if filename.endswith(".json"):
        return filename[:-5], "json"
    if filename.endswith(".map"):
        return filename[:-4], "movingai"
    return None


def _files() -> dict:
    found = (_kind(p.name) for p in _folder().iterdir())
    return dict(k for k in found if k is not None)


def names() -> list[str]:
    """The embedded instances' names, sorted."""
    return sorted(_files())


def load(name: str) -> Instance:
    """The embedded instance called ``name`` (see :func:`names`)."""
    kind = _files().get(name)
    if kind is None:
        raise MalformedInput(f"no embedded instance {name!r} (known: {', '.join(names())})", "embedded")
    folder = _folder()
    if kind == "json":
        return load_instance((folder / f"{name}.json").read_text(encoding="utf-8"))
    with resources.as_file(folder) as path:
        if kind == "movingai":
            from amapf_verify.importers.movingai import import_movingai

            obj = import_movingai(path / f"{name}.map", path / f"{name}.scen")
        else:
            from amapf_verify.importers.discopygal import import_discopygal

            obj = import_discopygal(path / f"{name}{DISCOPYGAL_SUFFIX}")
    obj["name"] = name
    return Instance.from_json(obj, f"embedded:{name}")
