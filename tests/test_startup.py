"""Startup that CI can afford (issue 19.7): what ``--version``, a ``check`` and ``import hypothesis`` load.

Timings are bench/bench_startup.py's job (ratios to ``python -c pass``); these tests pin the cause instead — the
modules each one imports, in a fresh interpreter."""

from __future__ import annotations

import json
import subprocess
import sys

#: optional or heavy libraries a command imports only where it uses them
HEAVY = {"sympy", "scipy", "shapely", "matplotlib", "z3", "cvc5", "dask", "distributed", "hypothesis"}
#: what the number kernels need (check needs them; --version does not)
KERNEL_LIBRARIES = {"numpy", "gmpy2", "flint"}


def modules_after(code: str) -> "set[str]":
    """The modules in sys.modules after running ``code`` in a fresh interpreter."""
    probe = code + "\nimport sys, json\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout
    return set(json.loads(out.strip().splitlines()[-1]))


def loaded_after(code: str) -> "set[str]":
    """The top-level packages in sys.modules after running ``code`` in a fresh interpreter."""
    return {m.split(".")[0] for m in modules_after(code)}


def cli(argv: "list[str]") -> str:
    return ("import contextlib, io\nfrom amapf_verify.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            f"    try:\n        main({argv!r})\n    except SystemExit:\n        pass\n")


def ten_moves(folder) -> "tuple[str, str]":
    starts = [[4 * i, 0] for i in range(10)]
    goals = [[4 * i, 20] for i in range(10)]
    (folder / "instance.json").write_text(json.dumps({"radius": 1, "obstacles": [], "starts": starts,
                                                      "goals": goals}))
    (folder / "plan.json").write_text(json.dumps({"radius": 1, "kind": "sequential", "moves": [
        {"agent": i, "goal": i, "path": {"start": starts[i], "pieces": [{"line": goals[i]}]}} for i in range(10)]}))
    return str(folder / "instance.json"), str(folder / "plan.json")


def test_version_imports_no_command_and_no_kernel():
    loaded = loaded_after(cli(["--version"]))
    assert not loaded & (HEAVY | KERNEL_LIBRARIES)


def test_help_lists_every_command_without_importing_them():
    code = cli(["--help"]) + "import sys\nassert not [m for m in sys.modules if m.startswith('amapf_verify.commands.')]"
    loaded_after(code)


def test_check_imports_the_kernels_but_nothing_heavy(tmp_path):
    instance, plan = ten_moves(tmp_path)
    code = cli(["check", instance, plan, "-o", str(tmp_path / "cert.json")])
    modules = modules_after(code)
    assert (tmp_path / "cert.json").exists()  # it did run
    assert not {m.split(".")[0] for m in modules} & HEAVY
    # no other command's module, and neither the planner, the prover, the pipeline nor the report
    assert {m for m in modules if m.startswith("amapf_verify.commands.")} == {"amapf_verify.commands.check"}
    assert not {m for m in modules if m.split(".")[0] in ("planner", "proofs")
                or m.startswith(("amapf_verify.pipeline", "amapf_verify.report", "amapf_verify.search"))}


def test_import_hypothesis_does_not_load_the_toolkit():
    loaded = loaded_after("import hypothesis\nimport sys\nassert 'amapf_verify.model' not in sys.modules")
    assert not loaded & (KERNEL_LIBRARIES - {"numpy"})  # (numpy is hypothesis's own optional import)


def test_from_type_instance_works_once_the_model_is_imported():
    code = ("import hypothesis\nfrom hypothesis import strategies as st\nfrom amapf_verify.model import Instance\n"
            "inst = st.from_type(Instance).example()\nassert isinstance(inst, Instance) and inst.m >= 1\n")
    assert "amapf_verify" in loaded_after(code)
