"""The bad-input corpus (issue 14, item 7) run against every command that reads each kind of input.

Each case asserts what a user relies on: exit 2, exactly one stderr line, no traceback, no output file, the inputs
unchanged — and that it finishes quickly (a number text must be bounded before it is expanded).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest

from amapf_verify.cli import main

CORPUS = Path(__file__).parent / "corpus"
INSTANCE = {"radius": 1, "starts": [[0, 0], [4, 0]], "goals": [[0, 6], [4, 6]]}
PLAN = {"radius": 1, "kind": "sequential", "moves": [
    {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}},
    {"agent": 1, "goal": 1, "path": {"start": [4, 0], "pieces": [{"line": [4, 6]}]}}]}

#: inputs too large for the repository, generated here: name → (kind, text)
GENERATED = {
    "json_nested_100k": ("instances", '{"radius": 1, "starts": [[0, 0]], "goals": [[0, 6]], "name": '
                         + "[" * 100_000 + "]" * 100_000 + "}"),
    "sum_of_100k_terms": ("plans", json.dumps(PLAN).replace("[4, 6]", '["' + "+".join(["1"] * 100_000) + '", 6]')),
    "plan_nested_100k": ("plans", "[" * 100_000 + "]" * 100_000),
}

#: the commands that read each kind of input: argv templates ({bad}, {inst}, {plan}, {out}, {outdir})
COMMANDS = {
    "instances": {
        "validate": ["validate", "{bad}"],
        "validate --kernel float": ["validate", "{bad}", "--kernel", "float"],
        "plan": ["plan", "{bad}", "-o", "{out}"],
        "check": ["check", "{bad}", "{plan}", "-o", "{out}"],
        "certify --suite": ["certify", "--suite", "{bad}", "--no-prove", "--out", "{outdir}"],
        "prove lemma3 --instance": ["prove", "lemma3", "--trace", "{trace}", "--instance", "{bad}"],
        "export discopygal": ["export", "discopygal", "{bad}", "-o", "{out}"],
        "check-theorem5": ["check-theorem5", "{bad}", "-o", "{out}"],
        "plan --allow-below-bound": ["plan", "{bad}", "--allow-below-bound", "-o", "{out}"],
        "sweep --instances": ["sweep", "--instances", "{bad}", "--out", "{outdir}"],
        "import discopygal": ["import", "discopygal", "{bad}", "-o", "{out}"],
        "import tracks --instance": ["import", "tracks", "{tracks}", "--instance", "{bad}", "-o", "{out}"],
    },
    "plans": {
        "check": ["check", "{inst}", "{bad}", "-o", "{out}"],
        "check --kernel float": ["check", "{inst}", "{bad}", "--kernel", "float", "-o", "{out}"],
        "report": ["report", "{bad}", "--out", "{outdir}"],
        "export discopygal": ["export", "discopygal", "{inst}", "{bad}", "-o", "{out}"],
    },
    "traces": {
        "check --trace": ["check", "{inst}", "{plan}", "--trace", "{bad}", "-o", "{out}"],
        "prove lemma3 --trace": ["prove", "lemma3", "--trace", "{bad}", "--instance", "{inst}"],
    },
}

#: values given on the command line, read by the same strict number reader
BAD_VALUES = ["4/1/2", "1_0", "١", "10 # comment", "1e100000000", "1e-100000000", "(" * 500 + "1" + ")" * 500,
              "+".join(["1"] * 100_000), "sqrt(-1)", "nan"]
VALUE_COMMANDS = {
    "validate --separation": ["validate", "{inst}", "--separation", "{value}"],
    "validate --clearance": ["validate", "{inst}", "--clearance", "{value}"],
    "prove --set": ["prove", "lemma2", "--set", "s={value}", "--engines", "bnb", "--no-search"],
    "check --snap=": ["check", "{inst}", "{plan}", "--snap={value}"],
    "search --separation": ["search", "--target", "collision", "--max-examples", "1", "--separation", "{value}",
                            "--out", "{outdir}"],
    "import ccbs --radius": ["import", "ccbs", "{ccbs}_map.xml", "{ccbs}_task.xml", "{ccbs}_log.xml", "--radius",
                             "{value}", "-o", "{out}", "--plan", "{out2}"],
}
#: a CCBS run without a config (so the radius comes from --radius): tests/importers/data/ccbs
CCBS_RUN = Path(__file__).parents[1] / "importers" / "data" / "ccbs" / "grid4"


#: (kind, case, command) pairs where the case is not malformed: the file is only wrong relative to an instance
NOT_MALFORMED_FOR = {("plans", "agent_out_of_range", "report"): "report reads a lone plan without an instance",
                     ("plans", "an_instance", "report"): "report reads instances as well as plans"}


def _cases():
    for kind, commands in COMMANDS.items():
        names = sorted(p.stem for p in (CORPUS / kind).glob("*.json"))
        names += sorted(n for n, (k, _) in GENERATED.items() if k == kind)
        for name in names:
            for label in commands:
                if (kind, name, label) in NOT_MALFORMED_FOR:
                    continue
                yield pytest.param(kind, name, label, id=f"{kind}/{name}/{label}")


def _bad_file(kind: str, name: str, tmp_path: Path) -> Path:
    target = tmp_path / "in" / f"{name}.json"
    target.parent.mkdir(exist_ok=True)
    if name in GENERATED:
        target.write_text(GENERATED[name][1])
    else:
        target.write_bytes((CORPUS / kind / f"{name}.json").read_bytes())
    return target


def _good_inputs(tmp_path: Path) -> dict:
    folder = tmp_path / "in"
    folder.mkdir(exist_ok=True)
    (folder / "inst.json").write_text(json.dumps(INSTANCE))
    (folder / "plan.json").write_text(json.dumps(PLAN))
    (folder / "trace.json").write_text(json.dumps({"format": "amapf-verify-trace/1", "iterations": []}))
    (folder / "tracks.csv").write_text("agent,t,x,y\n0,0,0,0\n0,6,0,6\n")
    return {"inst": str(folder / "inst.json"), "plan": str(folder / "plan.json"), "trace": str(folder / "trace.json"),
            "tracks": str(folder / "tracks.csv"), "ccbs": str(CCBS_RUN),
            "out": str(tmp_path / "out" / "result.json"), "out2": str(tmp_path / "out" / "result2.json"),
            "outdir": str(tmp_path / "outdir")}


def _snapshot(folder: Path) -> dict:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def _assert_clean_exit_2(argv, tmp_path, capsys, before):
    t0 = time.perf_counter()
    code = main(argv)
    seconds = time.perf_counter() - t0
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2, f"exit {code}: {err}"
    assert len(lines) == 1, err
    assert "Traceback" not in err and "error:" in lines[0]
    assert seconds < 20, f"took {seconds:.1f} s"
    assert not (tmp_path / "out").exists(), "an output file was written"
    assert not (tmp_path / "outdir").exists() or not any((tmp_path / "outdir").iterdir())
    assert _snapshot(tmp_path / "in") == before, "an input was changed"


@pytest.mark.parametrize("kind,name,label", list(_cases()))
def test_bad_input_file(kind, name, label, tmp_path, capsys):
    bad = _bad_file(kind, name, tmp_path)
    values = _good_inputs(tmp_path) | {"bad": str(bad)}
    argv = [a.format(**values) for a in COMMANDS[kind][label]]
    _assert_clean_exit_2(argv, tmp_path, capsys, _snapshot(tmp_path / "in"))


@pytest.mark.parametrize("label", list(VALUE_COMMANDS))
@pytest.mark.parametrize("value", BAD_VALUES, ids=lambda v: v if len(v) < 20 else v[:12] + f"...({len(v)})")
def test_bad_command_line_value(label, value, tmp_path, capsys):
    values = _good_inputs(tmp_path) | {"value": value}
    argv = [a.format(**values) for a in VALUE_COMMANDS[label]]
    _assert_clean_exit_2(argv, tmp_path, capsys, _snapshot(tmp_path / "in"))


@pytest.mark.parametrize("argv", [
    ["plan", "{inst}", "-o", "{inst}"], ["plan", "{inst}", "-o", "{out}", "--trace", "{inst}"],
    ["plan", "{inst}", "-o", "{out}", "--counterexample", "{inst}"],
    ["check", "{inst}", "{plan}", "-o", "{plan}"], ["check", "{inst}", "{plan}", "-o", "{inst}"],
    ["check", "{inst}", "{plan}", "--trace", "{trace}", "-o", "{trace}"],
    ["check", "{inst}", "{plan}", "-o", "{link}"], ["plan", "{inst}", "-o", "{link}"],
    ["plan", "embedded:../x", "-o", "{out}"], ["plan", "embedded:../../in/inst", "-o", "{out}"],
    ["plan", "{inst}", "-o", "/dev/full"],
    ["export", "discopygal", "{inst}", "-o", "{inst}"], ["import", "discopygal", "{inst}", "-o", "{inst}"],
    ["import", "movingai", "{inst}", "--agents", "1", "-o", "{link}"],
    ["check-theorem5", "{inst}", "-o", "{inst}"], ["check-theorem5", "{inst}", "-o", "{link}"],
    # unwritable outputs (issue 19, item 1): refused before any work, not after it
    ["check", "{inst}", "{plan}", "-o", "/proc/no/such/dir/cert.json"], ["demo", "--out", "/proc/no/such/dir"],
    ["plan", "{inst}", "-o", "{inst}/plan.json"], ["sweep", "--instances", "{inst}", "--out", "/proc/sweep"],
], ids=lambda a: " ".join(a))
def test_inputs_are_never_destroyed(argv, tmp_path, capsys):
    values = _good_inputs(tmp_path)
    link = tmp_path / "in" / "link.json"
    os.symlink(values["inst"], link)
    values["link"] = str(link)
    _assert_clean_exit_2([a.format(**values) for a in argv], tmp_path, capsys, _snapshot(tmp_path / "in"))
    assert Path("/dev/full").is_char_device() or not Path("/dev/full").exists()
