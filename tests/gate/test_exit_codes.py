"""Exit codes that mean one thing (issue 14, item 1): every command is driven into 0, 1, 2 and 4 (3 where it has one).

Exit 4 is forced by making a part the command calls raise (a stand-in for a bug); the assertion is on what the
user sees: one stderr line naming the error and a log file that holds the traceback, no traceback on the terminal
unless ``--debug``.  Output paths are checked before any work (exit 2 in well under a second).
"""

from __future__ import annotations

import json
import os
import time

import pytest

from amapf_verify.cli import main

INSTANCE = {"radius": 1, "starts": [[0, 0], [4, 0]], "goals": [[0, 6], [4, 6]]}
GOOD_PLAN = {"radius": 1, "kind": "sequential", "moves": [
    {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}},
    {"agent": 1, "goal": 1, "path": {"start": [4, 0], "pieces": [{"line": [4, 6]}]}}]}
CROSSING_PLAN = {"radius": 1, "kind": "sequential", "moves": [  # agent 0 drives over agent 1's start
    {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [4, 1]}, {"line": [0, 6]}]}},
    {"agent": 1, "goal": 1, "path": {"start": [4, 0], "pieces": [{"line": [4, 6]}]}}]}


@pytest.fixture
def files(tmp_path):
    def write(name, obj):
        p = tmp_path / name
        p.write_text(json.dumps(obj) if not isinstance(obj, str) else obj)
        return str(p)

    return write


def _boom(*_a, **_k):
    raise RuntimeError("simulated bug")


def _one_line_internal(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert "Traceback" not in err
    assert "internal error: RuntimeError: simulated bug" in lines[0]
    log = lines[0].split("traceback in ", 1)[1].split(";", 1)[0]
    assert os.path.isfile(log) and "simulated bug" in open(log).read() and "Traceback" in open(log).read()
    return log


# ----- 0 / 1 / 2 ---------------------------------------------------------------------------------------------
def test_check_0_1_2(files, capsys):
    inst = files("i.json", INSTANCE)
    assert main(["check", inst, files("good.json", GOOD_PLAN)]) == 0
    assert main(["check", inst, files("bad.json", CROSSING_PLAN)]) == 1
    assert main(["check", inst, files("broken.json", "{")]) == 2


def test_validate_0_1_2(files, capsys):
    assert main(["validate", files("i.json", INSTANCE)]) == 0
    assert main(["validate", files("close.json", {"starts": [[0, 0], [1, 0]], "goals": [[0, 9], [5, 9]]})]) == 1
    assert main(["validate", files("broken.json", {"starts": [[0, 0]]})]) == 2


def test_prove_3_when_undecided(monkeypatch, capsys):
    import proofs.engine

    monkeypatch.setattr(proofs.engine, "prove", lambda lem, P, **kw: {"lemma": lem.name, "status": "unknown",
                                                                      "method": "budget", "seconds": 0.0})
    assert main(["prove", "lemma1"]) == 3


# ----- 4: internal errors ----------------------------------------------------------------------------------
def _commands(files, tmp_path):
    inst, plan = files("i.json", INSTANCE), files("p.json", GOOD_PLAN)
    return {
        "validate": (["validate", inst], "amapf_verify.model.validation.validate"),
        "check": (["check", inst, plan], "amapf_verify.certify.certify"),
        "plan": (["plan", inst, "-o", str(tmp_path / "out.json")], "planner.plan"),
        "prove": (["prove", "lemma1"], "proofs.engine.prove"),
        "search": (["search", "--target", "collision", "--max-examples", "1", "--out", str(tmp_path / "s")],
                   "amapf_verify.search.engine.run_search"),
        "report": (["report", plan, "--out", str(tmp_path / "r")], "amapf_verify.commands.report.load_results"),
        "certify": (["certify", "--suite", inst], "amapf_verify.commands.certify.run_pipeline"),
        "demo": (["demo", "--out", str(tmp_path / "d")], "amapf_verify.commands.demo.run_pipeline"),
        "check-theorem5": (["check-theorem5", inst], "planner.theorem5_state.check_instance"),
        "import": (["import", "discopygal", inst, "-o", str(tmp_path / "out.json")],
                   "amapf_verify.importers.discopygal.import_discopygal"),
        "export": (["export", "discopygal", inst, "-o", str(tmp_path / "out.json")],
                   "amapf_verify.importers.discopygal.export_discopygal"),
    }


@pytest.mark.parametrize("command", ["validate", "check", "plan", "prove", "search", "report", "certify", "demo",
                                     "check-theorem5", "import", "export"])
def test_every_command_exits_4_on_an_internal_error(command, files, tmp_path, monkeypatch, capsys):
    argv, target = _commands(files, tmp_path)[command]
    monkeypatch.setattr(target, _boom)
    assert main(argv) == 4
    _one_line_internal(capsys.readouterr().err)
    assert not (tmp_path / "out.json").exists()


def test_debug_prints_the_traceback(files, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr("amapf_verify.certify.certify", _boom)
    inst, plan = files("i.json", INSTANCE), files("p.json", GOOD_PLAN)
    assert main(["--debug", "check", inst, plan]) == 4
    assert "Traceback" in capsys.readouterr().err
    assert main(["check", inst, plan, "--debug"]) == 4  # after the command too
    assert "Traceback" in capsys.readouterr().err


def test_internal_error_log_goes_to_the_output_folder(files, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr("amapf_verify.commands.demo.run_pipeline", _boom)
    out = tmp_path / "demo"
    out.mkdir()
    assert main(["demo", "--out", str(out)]) == 4
    log = _one_line_internal(capsys.readouterr().err)
    assert os.path.dirname(log) == str(out)


def test_certify_suite_tells_a_planner_crash_from_a_failing_claim(files, tmp_path, monkeypatch, capsys):
    import planner

    real_plan = planner.plan

    def plan(instance, *a, **k):
        if instance.m == 3:
            raise RuntimeError("simulated planner bug")
        return real_plan(instance, *a, **k)

    monkeypatch.setattr(planner, "plan", plan)
    suite = tmp_path / "suite"
    suite.mkdir()
    (suite / "ok.json").write_text(json.dumps(INSTANCE))
    (suite / "crash.json").write_text(json.dumps({"starts": [[0, 0], [4, 0], [8, 0]],
                                                  "goals": [[0, 6], [4, 6], [8, 6]]}))
    assert main(["certify", "--suite", str(suite), "--no-prove", "--json"]) == 4
    captured = capsys.readouterr()
    err = [ln for ln in captured.err.splitlines() if ln.strip() and not ln.startswith("[")]  # not progress lines
    assert len(err) == 1 and "the planner crashed on instance crash" in err[0] and "Traceback" not in captured.err
    report = json.loads(captured.out)
    verdicts = {c["claim"]: c for c in report["claims"]}
    assert all(c["verdict"] != "fails on a run" for c in report["claims"])
    assert verdicts["Theorem 1"]["verdict"] == "error"
    assert "planner crashed on instance crash" in verdicts["Theorem 1"]["evidence"]


# ----- output paths checked before any work ------------------------------------------------------------------
@pytest.mark.parametrize("case", ["dir", "under_file", "proc", "missing_parent_file", "same_as_input", "symlink",
                                  "hardlink", "fifo", "device"])
def test_bad_output_paths_are_exit_2_before_any_work(case, files, tmp_path, monkeypatch, capsys):
    inst, plan = files("i.json", INSTANCE), files("p.json", GOOD_PLAN)
    monkeypatch.setattr("amapf_verify.certify.certify", _boom)  # reaching the work would be exit 4
    target = {
        "dir": str(tmp_path),
        "under_file": os.path.join(inst, "cert.json"),
        "proc": "/proc/self/status",
        "missing_parent_file": os.path.join(inst, "a", "b.json"),
        "same_as_input": plan,
        "device": "/dev/null",
    }.get(case)
    if case == "symlink":
        target = str(tmp_path / "link.json")
        os.symlink(inst, target)
    elif case == "hardlink":
        target = str(tmp_path / "hard.json")
        os.link(plan, target)
    elif case == "fifo":
        target = str(tmp_path / "fifo")
        os.mkfifo(target)
    before = {p: open(p).read() for p in (inst, plan)}
    t0 = time.perf_counter()
    assert main(["check", inst, plan, "-o", target]) == 2
    assert time.perf_counter() - t0 < 5
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "-o" in err[0] and "Traceback" not in err[0]
    assert {p: open(p).read() for p in (inst, plan)} == before


@pytest.mark.parametrize("argv", [
    ["plan", "{i}", "-o", "{i}"], ["plan", "{i}", "-o", "{t}/p.json", "--trace", "{i}"],
    ["demo", "--out", "{i}"], ["search", "--target", "collision", "--out", "{i}"],
    ["prove", "lemma1", "--certificate", "{i}"], ["report", "{p}", "--out", "{i}"],
    ["certify", "--suite", "{i}", "--out", "{i}"],
    ["export", "discopygal", "{i}", "-o", "{t}"], ["import", "discopygal", "{i}", "-o", "{i}"],
    ["import", "movingai", "{i}", "-o", "{i}/x.json"],
    ["sweep", "--instances", "{t}", "--out", "{i}"], ["sweep", "--generate", "--out", "{i}/sub"],
])
def test_every_command_checks_its_outputs_first(argv, files, tmp_path, capsys):
    inst, plan = files("i.json", INSTANCE), files("p.json", GOOD_PLAN)
    before = open(inst).read()
    t0 = time.perf_counter()
    assert main([a.format(i=inst, p=plan, t=tmp_path) for a in argv]) == 2
    assert time.perf_counter() - t0 < 5
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in err[0]
    assert open(inst).read() == before


def test_dash_is_standard_output(files, tmp_path, capsys):
    inst, plan = files("i.json", INSTANCE), files("p.json", GOOD_PLAN)
    os.chdir(tmp_path)
    assert main(["check", inst, plan, "-o", "-"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["certified"] is True and "CERTIFIED" in captured.err
    assert not (tmp_path / "-").exists()
    assert main(["plan", inst, "-o", "-"]) == 0
    assert json.loads(capsys.readouterr().out)["moves"]
    assert not (tmp_path / "-").exists()


def test_output_files_respect_the_umask(files, tmp_path, capsys):
    inst, plan = files("i.json", INSTANCE), files("p.json", GOOD_PLAN)
    old = os.umask(0o022)
    try:
        assert main(["check", inst, plan, "-o", str(tmp_path / "c.json")]) == 0
    finally:
        os.umask(old)
    assert (os.stat(tmp_path / "c.json").st_mode & 0o777) == 0o644


def test_an_undecidable_sign_is_exit_3_not_a_traceback(files, monkeypatch, capsys):
    """The exact kernel refuses rather than guesses (ExactnessError): that is "undecided", exit 3, one line."""
    from amapf_verify.numbers import ExactnessError

    def undecided(*_a, **_k):
        raise ExactnessError("sign undecided at 4194304 bits")

    monkeypatch.setattr("amapf_verify.certify.certify", undecided)
    assert main(["check", files("i.json", INSTANCE), files("p.json", GOOD_PLAN)]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "undecided" in err[0] and "Traceback" not in err[0]


def test_an_instance_lost_on_an_engine_is_an_error_not_a_failed_claim():
    from amapf_verify.commands.certify import crashed_stages
    from amapf_verify.report.claims import claims

    report = {"instances": [{"name": "x", "m": 2, "certified": False,
                             "error": {"status": "error", "message": "lost on the processes engine: boom"}}]}
    assert all(c["verdict"] in ("error", "not available") for c in claims(report))
    assert crashed_stages(report) and "x" in crashed_stages(report)[0]
