"""A lean install (issue 14, item 5): a missing extra is one line naming it, before any work."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from amapf_verify import extras
from amapf_verify.cli import main


@pytest.fixture
def without(monkeypatch):
    def hide(*modules):
        real = extras.installed
        monkeypatch.setattr(extras, "installed", lambda m: m not in modules and real(m))

    return hide


@pytest.mark.parametrize("argv,module,extra", [
    (["report", "{f}", "--out", "{d}"], "matplotlib", "report"),
    (["search", "--target", "collision", "--out", "{d}"], "hypothesis", "search"),
    (["prove", "lemma1"], "z3", "proofs"),
    (["certify", "--suite", "{f}"], "cvc5", "proofs"),
    (["certify", "--suite", "{f}", "--no-prove", "--out", "{d}"], "matplotlib", "report"),
    (["demo", "--out", "{d}"], "matplotlib", "report"),
])
def test_a_missing_extra_is_one_line_naming_it(argv, module, extra, without, tmp_path, capsys):
    without(module)
    f = tmp_path / "i.json"
    f.write_text(json.dumps({"starts": [[0, 0]], "goals": [[0, 6]]}))
    assert main([a.format(f=f, d=tmp_path / "out") for a in argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"amapf-verify[{extra}]" in err[0] and "Traceback" not in err[0]
    assert not (tmp_path / "out").exists()


def test_a_module_missing_at_run_time_names_its_extra(monkeypatch, tmp_path, capsys):
    def run(args):
        raise ModuleNotFoundError("No module named 'matplotlib'", name="matplotlib")

    monkeypatch.setattr("amapf_verify.commands.validate.run", run)
    f = tmp_path / "i.json"
    f.write_text(json.dumps({"starts": [[0, 0]], "goals": [[0, 6]]}))
    assert main(["validate", str(f)]) == 2
    assert "amapf-verify[report]" in capsys.readouterr().err


def test_the_core_commands_import_no_optional_dependency(tmp_path):
    """validate, check and plan run with matplotlib, hypothesis, z3 and cvc5 unimportable."""
    f, p = tmp_path / "i.json", tmp_path / "p.json"
    f.write_text(json.dumps({"starts": [[0, 0], [4, 0]], "goals": [[0, 6], [4, 6]]}))
    script = (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] in ('matplotlib', 'hypothesis', 'z3', 'cvc5'):\n"
        "            raise ModuleNotFoundError(f'No module named {name!r}', name=name)\n"
        "sys.meta_path.insert(0, Block())\n"
        "from amapf_verify.cli import main\n"
        f"codes = [main(['validate', {str(f)!r}]), main(['plan', {str(f)!r}, '-o', {str(p)!r}]),\n"
        f"         main(['check', {str(f)!r}, {str(p)!r}]), main(['certify', '--suite', {str(f)!r}, '--no-prove'])]\n"
        "sys.exit(0 if codes == [0, 0, 0, 0] else 10 + max(codes))\n")
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                          cwd=str(Path(__file__).parent))
    assert proc.returncode == 0, proc.stderr
