"""Unwritable outputs are caught before any work, for every command (issue 19, item 1).

Every declared output of every command is driven at paths that cannot be written: under ``/proc``, under a regular
file, in a read-only folder (a read-only mount for root, a mode-0555 folder for a non-root user) and on a full
device.  Each must be exit 2 with one line naming the path and the reason — in well under a second, not after the
work — and leave nothing behind.  ``os.access`` answers "yes" to root on all of these; only a real write tells.
"""

from __future__ import annotations

import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from contextlib import redirect_stderr
from pathlib import Path

import pytest

from amapf_verify.cli import build_parser, main

INSTANCE = {"radius": 1, "starts": [[0, 0], [4, 0]], "goals": [[0, 6], [4, 6]]}
PLAN = {"radius": 1, "kind": "sequential", "moves": [
    {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}},
    {"agent": 1, "goal": 1, "path": {"start": [4, 0], "pieces": [{"line": [4, 6]}]}}]}

#: (command, output flag) → argv with {i} the instance, {p} the plan, {x} the output path under test
OUTPUT_ARGV = {
    ("demo", "--out"): ["demo", "--out", "{x}"],
    ("plan", "--output"): ["plan", "{i}", "-o", "{x}"],
    ("plan", "--trace"): ["plan", "{i}", "-o", "{ok}", "--trace", "{x}"],
    ("plan", "--counterexample"): ["plan", "{i}", "-o", "{ok}", "--counterexample", "{x}"],
    ("plan", "--schedule"): ["plan", "{i}", "-o", "{ok}", "--schedule", "{x}"],
    ("check", "--output"): ["check", "{i}", "{p}", "-o", "{x}"],
    ("check", "--junit-xml"): ["check", "{i}", "{p}", "--junit-xml", "{x}"],
    ("check", "--figure"): ["check", "{i}", "{p}", "--figure", "{x}"],
    ("schedule", "--output"): ["schedule", "{i}", "{p}", "-o", "{x}"],
    ("animate", "--output"): ["animate", "{i}", "{p}", "-o", "{x}"],
    ("prove", "--certificate"): ["prove", "lemma1", "--certificate", "{x}"],
    ("prove", "--export-smt2"): ["prove", "lemma1", "--export-smt2", "{x}"],
    ("check-theorem5", "--output"): ["check-theorem5", "{i}", "-o", "{x}"],
    ("search", "--out"): ["search", "--target", "collision", "--max-examples", "1", "--out", "{x}"],
    ("report", "--out"): ["report", "{p}", "--out", "{x}"],
    ("certify", "--out"): ["certify", "--suite", "{i}", "--no-prove", "--out", "{x}"],
    ("certify", "--junit-xml"): ["certify", "--suite", "{i}", "--no-prove", "--junit-xml", "{x}"],
    ("sweep", "--out"): ["sweep", "--instances", "{i}", "--out", "{x}"],
    ("import movingai", "--output"): ["import", "movingai", "{i}", "--agents", "1", "-o", "{x}"],
    ("import discopygal", "--output"): ["import", "discopygal", "{i}", "-o", "{x}"],
    ("import ccbs", "--output"): ["import", "ccbs", "{i}", "{i}", "{i}", "--radius", "1/2", "-o", "{x}",
                                  "--plan", "{ok}"],
    ("import ccbs", "--plan"): ["import", "ccbs", "{i}", "{i}", "{i}", "--radius", "1/2", "-o", "{ok}",
                                "--plan", "{x}"],
    ("import tracks", "--output"): ["import", "tracks", "{i}", "--instance", "{i}", "-o", "{x}"],
    ("export discopygal", "--output"): ["export", "discopygal", "{i}", "-o", "{x}"],
}


def _declared_outputs() -> set:
    """Every (command, flag) that some command declares as an output (sub-commands as 'import movingai')."""
    found = set()
    sub = next(a for a in build_parser()._actions if a.__class__.__name__ == "_SubParsersAction")
    for name, parser in sub.choices.items():
        for _dest, _kind, _stdout, flag in parser.get_default("_gate_outputs") or []:
            found.add((name, flag))
        for action in parser._actions:
            if action.__class__.__name__ == "_SubParsersAction":
                for name2, parser2 in action.choices.items():
                    for _dest, _kind, _stdout, flag in parser2.get_default("_gate_outputs") or []:
                        found.add((f"{name} {name2}", flag))
    return found


def test_the_table_covers_every_declared_output():
    assert _declared_outputs() == set(OUTPUT_ARGV)


@pytest.fixture
def inputs(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "i.json").write_text(json.dumps(INSTANCE))
    (folder / "p.json").write_text(json.dumps(PLAN))
    return {"i": str(folder / "i.json"), "p": str(folder / "p.json"), "ok": str(tmp_path / "ok" / "plan.json")}


def _argv(key, inputs, target) -> list:
    return [a.format(x=target, **inputs) for a in OUTPUT_ARGV[key]]


def _assert_refused(code, err, target, seconds):
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2, f"exit {code}: {err}"
    assert len(lines) == 1 and "Traceback" not in err, err
    assert "cannot" in lines[0] and target in lines[0], lines[0]  # the path and the reason
    assert seconds < 5, f"took {seconds:.1f} s (the work ran?)"


@pytest.mark.parametrize("where", ["proc", "under_file", "proc_file"])
@pytest.mark.parametrize("key", list(OUTPUT_ARGV), ids=lambda k: f"{k[0]} {k[1]}")
def test_unwritable_outputs_are_exit_2_before_any_work(key, where, inputs, tmp_path, capsys):
    target = {"proc": "/proc/no/such/dir/out.json", "proc_file": "/proc/out.json",
              "under_file": os.path.join(inputs["i"], "sub", "out.json")}[where]
    t0 = time.perf_counter()
    code = main(_argv(key, inputs, target))
    _assert_refused(code, capsys.readouterr().err, target, time.perf_counter() - t0)
    assert not (tmp_path / "ok").exists()


def _as_nobody(argv) -> tuple:
    """(exit code, stderr) of ``main(argv)`` run as the user nobody: a forked child drops root (what ``setpriv``
    does; ``runuser -u nobody -- python`` cannot be used here because the interpreter lives under /root)."""
    build_parser()  # import what parsing needs now: the user nobody cannot read the interpreter's library
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: drop root, run, report, leave without pytest's cleanup
        try:
            os.close(read)
            os.setgroups([])
            os.setgid(65534)
            os.setuid(65534)
            err = io.StringIO()
            with redirect_stderr(err):
                code = main(argv)
            os.write(write, json.dumps([code, err.getvalue()]).encode())
        except BaseException as exc:  # noqa: BLE001 — the parent's assertion shows it
            import traceback; os.write(write, json.dumps([None, f"the child raised {exc!r}" + traceback.format_exc()]).encode())
        finally:
            os._exit(0)
    os.close(write)
    with os.fdopen(read) as fh:
        data = fh.read()
    os.waitpid(pid, 0)
    return tuple(json.loads(data)) if data else (None, "the child died")


@pytest.mark.skipif(not hasattr(os, "fork") or os.geteuid() != 0, reason="needs root to become another user")
@pytest.mark.parametrize("key", [("check", "--output"), ("plan", "--trace"), ("demo", "--out"),
                                 ("sweep", "--out"), ("certify", "--junit-xml"), ("prove", "--certificate")],
                         ids=lambda k: f"{k[0]} {k[1]}")
def test_a_read_only_folder_as_a_non_root_user(key, inputs):
    base = Path(tempfile.mkdtemp(prefix="amapf-verify-ro-"))  # pytest's own tmp folders are closed to others
    try:
        os.chmod(base, 0o1777)  # nobody may write here (the -o of a --trace case), not in ro/
        shared = {}
        for name in ("i", "p"):
            shared[name] = str(base / Path(inputs[name]).name)
            shutil.copy(inputs[name], shared[name])
        shared["ok"] = str(base / "ok" / "plan.json")
        ro = base / "ro"
        ro.mkdir()
        os.chmod(ro, 0o555)
        target = str(ro / "sub" / "out.json")
        t0 = time.perf_counter()
        code, err = _as_nobody(_argv(key, shared, target))
        _assert_refused(code, err, target, time.perf_counter() - t0)
        assert "Permission denied" in err
        assert list(ro.iterdir()) == [] and not (base / "ok").exists()
        # root may write there (and is not refused): the check is a real write, not the mode bits
        assert main(["check", shared["i"], shared["p"], "-o", str(ro / "cert.json")]) == 0
    finally:
        shutil.rmtree(base)


def _namespace_shell(script: str, tmp_path) -> subprocess.CompletedProcess:
    """Run ``script`` in a private mount namespace (``unshare -m``), so a test may mount a read-only or a full
    filesystem without touching the machine's."""
    if os.geteuid() != 0 or not shutil.which("unshare"):
        pytest.skip("needs root and unshare for a private mount")
    probe = subprocess.run(["unshare", "-m", "true"], capture_output=True)
    if probe.returncode != 0:
        pytest.skip(f"unshare -m is not permitted here: {probe.stderr.decode().strip()}")
    return subprocess.run(["unshare", "-m", "sh", "-c", script], capture_output=True, text=True, cwd=tmp_path,
                          timeout=120)


def _cli() -> str:
    return f"{sys.executable} -m amapf_verify"


@pytest.mark.parametrize("key", [("check", "--output"), ("demo", "--out")], ids=lambda k: f"{k[0]} {k[1]}")
def test_a_read_only_mount_as_root(key, inputs, tmp_path):
    mnt = tmp_path / "ro"
    mnt.mkdir()
    target = str(mnt / "out.json")
    argv = " ".join(_argv(key, inputs, target))
    res = _namespace_shell(f"mount --bind {mnt} {mnt} && mount -o remount,bind,ro {mnt} && {_cli()} {argv}",
                           tmp_path)
    if "mount" in res.stderr and res.returncode not in (0, 2):
        pytest.skip(f"cannot mount here: {res.stderr.strip()}")
    _assert_refused(res.returncode, res.stderr, target, 0)
    assert "Read-only file system" in res.stderr


@pytest.mark.parametrize("key", [("check", "--output"), ("demo", "--out"), ("sweep", "--out")],
                         ids=lambda k: f"{k[0]} {k[1]}")
def test_a_full_device(key, inputs, tmp_path):
    """A tiny tmpfs filled to the last byte: creating an empty file there works, writing one byte does not."""
    mnt = tmp_path / "full"
    mnt.mkdir()
    target = str(mnt / "out")
    argv = " ".join(_argv(key, inputs, target))
    res = _namespace_shell(f"mount -t tmpfs -o size=4k tmpfs {mnt} && "
                           f"(dd if=/dev/zero of={mnt}/filler bs=1k count=64 2>/dev/null; true) && {_cli()} {argv}",
                           tmp_path)
    if "mount" in res.stderr and res.returncode not in (0, 2):
        pytest.skip(f"cannot mount here: {res.stderr.strip()}")
    _assert_refused(res.returncode, res.stderr, target, 0)
    assert "No space left on device" in res.stderr


@pytest.mark.parametrize("argv", [["check", "{i}", "{p}", "-o", "/dev/full/cert.json"],
                                  ["demo", "--out", "/dev/full"], ["sweep", "--instances", "{i}", "--out",
                                                                   "/dev/full/sweep"]])
def test_the_full_device_node(argv, inputs, capsys):
    assert main([a.format(**inputs) for a in argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "/dev/full" in err[0] and "Traceback" not in err[0]


def test_a_creatable_output_leaves_no_folder_when_the_input_is_bad(inputs, tmp_path, capsys):
    """The proof creates the missing folders and removes them again: a run that stops on bad input leaves none."""
    bad = tmp_path / "in" / "bad.json"
    bad.write_text("{")
    assert main(["plan", str(bad), "-o", str(tmp_path / "a" / "b" / "plan.json")]) == 2
    assert main(["certify", "--suite", str(bad), "--no-prove", "--out", str(tmp_path / "c" / "d")]) == 2
    assert not (tmp_path / "a").exists() and not (tmp_path / "c").exists()
    assert main(["plan", inputs["i"], "-o", str(tmp_path / "a" / "b" / "plan.json")]) == 0
    assert json.loads((tmp_path / "a" / "b" / "plan.json").read_text())["moves"]
    assert [p.name for p in (tmp_path / "a" / "b").iterdir()] == ["plan.json"]  # no probe file left
