"""The sweep's tasks: plain JSON, one per run, each with a stable id (the resume key).

``{"id", "params": {source, name, m, separation, separation_value, clearance, obstacles, seed}, "instance": JSON,
"algorithm", "kernel", "allow_below_bound"}``.  The id names the parameters readably and ends with a hash of the
whole task (instance included), so a results file written for other options is never mistaken for this run's.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

from ..errors import MalformedInput


def _task(label: str, params: dict, instance_json: dict, algorithm: str, kernel: str, allow_below_bound: bool):
    body = {"params": params, "instance": instance_json, "algorithm": algorithm, "kernel": kernel,
            "allow_below_bound": bool(allow_below_bound)}
    digest = hashlib.sha256(json.dumps(body, sort_keys=True).encode()).hexdigest()[:10]
    return {"id": f"{label}/{algorithm}/{kernel}/{digest}", **body}


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9.=+-]+", "_", str(text)).strip("_")


def _float_value(text: str) -> float:
    """A bound's double value, for plotting and sorting only (never a verdict)."""
    from ..numbers import get_kernel

    S = get_kernel("symbolic")
    return float(S.num(text))


def generated_tasks(ms, separations, clearances, obstacle_counts, seeds: int, algorithm: str, kernel: str,
                    allow_below_bound: bool, family: str = "hex") -> list:
    """One task per combination of the grid and seed 0 … seeds − 1 (see :mod:`.generate`; ``family`` one of
    ``generate.FAMILIES``).  The hexagonal family's ids and params are those it always had."""
    from .generate import bound_squared, family_instance

    tasks = []
    for sep in separations:
        sep_text, _ = bound_squared(sep, "separation")
        for clr in clearances:
            clr_text, _ = bound_squared(clr, "clearance")
            for obs in obstacle_counts:
                for m in ms:
                    for seed in range(seeds):
                        inst = family_instance(family, m, sep_text, clr_text, obs, seed)
                        params = {"source": "generated", "name": inst.name, "m": m, "separation": sep_text,
                                  "separation_value": _float_value(sep_text), "clearance": clr_text,
                                  "obstacles": obs, "seed": seed}
                        prefix = "gen"
                        if family != "hex":
                            params["family"] = family
                            prefix = f"gen-{family}"
                        label = _slug(f"{prefix}-m{m}-sep{sep_text}-clr{clr_text}-obs{obs}-s{seed}")
                        tasks.append(_task(label, params, inst.to_json(), algorithm, kernel, allow_below_bound))
    return tasks


def folder_tasks(folder, algorithm: str, kernel: str, allow_below_bound: bool) -> list:
    """One task per ``*.json`` instance file in a folder (sorted by name)."""
    from ..model import load_instance

    p = Path(folder)
    if not p.is_dir():
        raise MalformedInput("not a folder of instance JSON files", str(p))
    files = sorted(q for q in p.glob("*.json") if q.is_file())
    if not files:
        raise MalformedInput("no instance files (*.json) in the folder", str(p))
    tasks = []
    for f in files:
        inst = load_instance(f)
        params = {"source": "folder", "name": f.stem, "m": inst.m, "separation": "", "separation_value": None,
                  "clearance": "", "obstacles": len(inst.obstacles), "seed": None}
        tasks.append(_task(_slug(f"file-{f.stem}"), params, inst.to_json(), algorithm, kernel, allow_below_bound))
    return tasks


def instance_tasks(named_instances, source: str, algorithm: str, kernel: str, allow_below_bound: bool) -> list:
    """One task per ``(name, Instance, seed or None)`` (e.g. MovingAI scenarios cut to several agent counts)."""
    tasks = []
    for name, inst, seed in named_instances:
        params = {"source": source, "name": name, "m": inst.m, "separation": "", "separation_value": None,
                  "clearance": "", "obstacles": len(inst.obstacles), "seed": seed}
        tasks.append(_task(_slug(f"{source}-{name}"), params, inst.to_json(), algorithm, kernel, allow_below_bound))
    return tasks
