"""`amapf-verify sweep`: generated grids, the results table, resuming, plots, progress — on the real planner,
certifier, re-check and lemma checks (a small grid in the fast tier; ≥ 200 instances through Dask in the slow one)."""

import io
import json
import math
from itertools import combinations

import pytest
from gmpy2 import mpq

from amapf_verify.cli import main
from amapf_verify.engines import Engine
from amapf_verify.model import Instance
from amapf_verify.model.validation import validate
from amapf_verify.sweep import run_sweep
from amapf_verify.sweep.generate import MARGIN_DIGITS, generated_instance
from amapf_verify.sweep.plots import fitted_exponent
from amapf_verify.progress import bar
from amapf_verify.sweep.store import ResultStore
from amapf_verify.sweep.table import read_table
from amapf_verify.sweep.tasks import generated_tasks

PNG = b"\x89PNG\r\n\x1a\n"


def _sq(p, q):
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


# ----- the generated instances ------------------------------------------------------------------------------------
@pytest.mark.parametrize("sep_text,sep_sq", [("2sqrt3", mpq(12)), ("3.3", mpq(1089, 100)), ("4", mpq(16))])
@pytest.mark.parametrize("obstacles", [0, 2])
def test_generated_instances_sit_at_the_separation_asked(sep_text, sep_sq, obstacles):
    """The closest pair is at the separation to within 10⁻⁶ (checked here with plain rationals, not the
    validator), every centre is clear of the obstacles, and the exact validator agrees."""
    inst = generated_instance(6, sep_text, "sqrt5", obstacles, seed=3)
    pts = list(inst.starts) + list(inst.goals)
    closest = min(_sq(p, q) for p, q in combinations(pts, 2))
    assert sep_sq <= closest <= (mpq(sep_sq).__float__() ** 0.5 + mpq(1, 10 ** MARGIN_DIGITS)) ** 2 + mpq(1, 10 ** 9)
    assert len(inst.obstacles) == obstacles and inst.m == 6
    assert validate(inst, separation=sep_text, clearance="sqrt5", kernel="exact").valid
    if sep_sq < 12:  # below 2√3 the relaxed algorithm's requirement fails, exactly
        assert not validate(inst, separation="2sqrt3", clearance="sqrt5", kernel="exact").valid


def test_same_parameters_same_instance_other_seed_other_instance():
    a = generated_instance(8, "2sqrt3", "sqrt5", 1, seed=7).to_json()
    assert a == generated_instance(8, "2sqrt3", "sqrt5", 1, seed=7).to_json()
    assert a != generated_instance(8, "2sqrt3", "sqrt5", 1, seed=8).to_json()
    assert Instance.from_json(a).to_json() == a  # plain exact JSON: what a worker receives


def test_task_ids_are_stable_and_name_the_options():
    a = generated_tasks([4], ["2sqrt3"], ["sqrt5"], [0], 2, "relaxed", "exact", False)
    b = generated_tasks([4], ["2sqrt3"], ["sqrt5"], [0], 2, "relaxed", "exact", False)
    c = generated_tasks([4], ["2sqrt3"], ["sqrt5"], [0], 2, "relaxed", "float", False)
    assert [t["id"] for t in a] == [t["id"] for t in b]
    assert len({t["id"] for t in a + c}) == 4 and all("/float/" in t["id"] for t in c)


# ----- a small sweep through Dask ---------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def small_sweep(tmp_path_factory, dask_engine):
    out = tmp_path_factory.mktemp("sweep")
    tasks = generated_tasks([3, 5], ["3.3", "2sqrt3"], ["sqrt5"], [0, 1], 2, "relaxed", "exact", True)
    summary = run_sweep(tasks, out, dask_engine, table_format="csv")
    return out, tasks, summary


def test_small_sweep_runs_through_dask(small_sweep):
    out, tasks, summary = small_sweep
    rows = read_table(out / "results.csv")
    assert summary["runs"] == len(rows) == len(tasks) == 16
    assert summary["engine"]["engine"] == "dask" and summary["engine"]["workers"] == 2
    assert [r["id"] for r in rows] == [t["id"] for t in tasks]  # the task order, whatever order they finished in
    at_bound = [r for r in rows if r["separation"] == "2*sqrt(3)"]
    below = [r for r in rows if r["separation"] == "33/10"]
    # at 2√3 the paper's Theorem 6 says every run is solved; the certifier, re-check and lemma checks confirm it
    assert all(r["status"] == "verified" and r["below_bound"] == "False" for r in at_bound)
    assert all(r["below_bound"] == "True" and r["ran"] == "True" for r in below)
    for r in rows:
        if r["solved"] == "True":
            assert int(r["steps_5"]) + int(r["steps_6a"]) + int(r["steps_6b"]) == int(r["m"])
            assert float(r["cost"]) >= float(r["lower_bound"]) - 1e-9
            assert float(r["t_total"]) >= float(r["t_plan"]) > 0


def test_the_jsonl_rows_are_the_table_rows(small_sweep):
    out, tasks, _ = small_sweep
    written = ResultStore(out).load()
    table = {r["id"]: r for r in read_table(out / "results.csv")}
    for key, row in written.items():
        assert table[key]["status"] == row["status"] and table[key]["m"] == str(row["m"])


def test_plots_and_summary_are_written(small_sweep):
    out, _, summary = small_sweep
    for name in summary["plots"]:
        assert (out / name).read_bytes()[:8] == PNG
    on_disk = json.loads((out / "sweep.json").read_text())
    assert on_disk["status"] == summary["status"] and on_disk["time_fit"]["m"] == [3, 5]
    assert sum(g["runs"] for g in on_disk["by_separation"]) == 16


def test_an_interrupted_sweep_resumes_from_what_it_wrote(small_sweep, tmp_path):
    out, tasks, first = small_sweep
    lines = (out / "results.jsonl").read_text().splitlines()
    # as if killed after 10 runs, in the middle of writing the 11th
    (tmp_path / "results.jsonl").write_text("\n".join(lines[:10]) + "\n" + lines[10][: len(lines[10]) // 2])
    with Engine("local") as engine:
        again = run_sweep(tasks, tmp_path, engine, table_format="csv")
    assert again["this_session"] == {**again["this_session"], "ran": 6, "resumed": 10}
    assert again["status"] == first["status"]
    with Engine("local") as engine:
        third = run_sweep(tasks, tmp_path, engine, table_format="csv")
    assert third["this_session"]["ran"] == 0 and third["this_session"]["resumed"] == 16


def test_a_lost_task_is_written_and_rerun_on_resume(tmp_path):
    tasks = generated_tasks([3], ["2sqrt3"], ["sqrt5"], [0], 2, "relaxed", "exact", False)
    lost = {"id": tasks[0]["id"], "status": "lost", "error": "lost: KilledWorker"}
    ResultStore(tmp_path).append(lost)
    with Engine("local") as engine:
        summary = run_sweep(tasks, tmp_path, engine, table_format="csv")
    assert summary["this_session"]["ran"] == 2 and summary["status"]["lost"] == 0
    assert ResultStore(tmp_path).load()[tasks[0]["id"]]["status"] == "verified"


def test_below_the_bound_is_not_run_without_the_flag(tmp_path):
    tasks = generated_tasks([3], ["3.3"], ["sqrt5"], [0], 1, "relaxed", "exact", False)
    with Engine("local") as engine:
        summary = run_sweep(tasks, tmp_path, engine, table_format="csv")
    (row,) = read_table(tmp_path / "results.csv")
    assert row["status"] == "below bound, not run" and row["ran"] == "False" and row["solved"] is None
    assert int(row["requirement_violations"]) > 0 and summary["status"]["below bound, not run"] == 1


def test_parquet_table_when_pyarrow_is_installed(tmp_path):
    pytest.importorskip("pyarrow")
    tasks = generated_tasks([3], ["2sqrt3"], ["sqrt5"], [0], 1, "relaxed", "exact", False)
    with Engine("local") as engine:
        summary = run_sweep(tasks, tmp_path, engine)
    assert summary["table"] == "results.parquet"
    assert read_table(tmp_path / "results.parquet")[0]["status"] == "verified"


# ----- pieces -----------------------------------------------------------------------------------------------------
def test_fitted_exponent_recovers_a_known_power_law():
    rows = [{"ran": True, "m": m, "t_total": 0.25 * m ** 1.5 * f} for m in (4, 8, 16, 32) for f in (0.5, 1, 9)]
    fit = fitted_exponent(rows)  # the medians (f = 1) lie on the power law; the slow outliers (f = 9) do not count
    assert math.isclose(fit["exponent"], 1.5, abs_tol=1e-3) and math.isclose(fit["coefficient"], 0.25, rel_tol=1e-6)
    assert fitted_exponent([{"ran": True, "m": 4, "t_total": 1.0}]) is None  # one m: no exponent


def test_progress_lines_with_eta_when_not_a_terminal():
    stream = io.StringIO()
    progress = bar(4, "sweep", unit="run", stream=stream, interval=0.0, terminal=False)
    progress.update(1)
    progress.update(3, note="verified")
    lines = stream.getvalue().splitlines()
    assert lines[0].startswith("sweep: 1/4 runs (25%)") and "ETA" in lines[0]
    assert lines[-1].startswith("sweep: 4/4 runs (100%)") and "done — verified" in lines[-1]


# ----- the command ------------------------------------------------------------------------------------------------
def test_sweep_command_end_to_end_and_exit_codes(tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["sweep", "--generate", "--m", "3", "--separation", "2sqrt3,4", "--seeds", "2", "--engine", "local",
                 "--out", str(out), "--quiet", "--table", "csv"])
    text = capsys.readouterr().out
    assert code == 0 and "4 runs — 4 verified" in text
    assert (out / "results.csv").exists() and (out / "plots" / "time_vs_m.png").exists()
    folder = tmp_path / "suite"
    folder.mkdir()
    (folder / "one.json").write_text(json.dumps(generated_instance(3, "2sqrt3", "sqrt5", 0, 0).to_json()))
    assert main(["sweep", "--instances", str(folder), "--engine", "local", "--out", str(tmp_path / "f"),
                 "--quiet"]) == 0
    assert "1 runs — 1 verified" in capsys.readouterr().out


def test_sweep_over_a_movingai_map(tmp_path, capsys):
    """A MovingAI map without a scenario: agents drawn per seed, one run per agent count and seed."""
    from pathlib import Path

    data = Path(__file__).resolve().parents[1] / "importers" / "data"
    code = main(["sweep", "--movingai", str(data / "corners.map"), "--agents", "2,3", "--seeds", "1",
                 "--engine", "local", "--out", str(tmp_path), "--quiet", "--table", "csv"])
    assert code == 0 and "2 runs — 2 verified" in capsys.readouterr().out
    rows = read_table(tmp_path / "results.csv")
    assert [(r["source"], r["m"], r["seed"]) for r in rows] == [("movingai", "2", "0"), ("movingai", "3", "0")]
    assert main(["sweep", "--movingai", str(data / "corners.map"), "--out", str(tmp_path / "x")]) == 2
    assert "--agents" in capsys.readouterr().err


@pytest.mark.parametrize("argv,where", [
    (["--generate", "--separation", "1/0"], "--separation"),
    (["--generate", "--separation", "pi"], "--separation"),
    (["--generate", "--m", "0"], "--m"),
    (["--generate", "--engine", "local", "--scheduler", "tcp://h:1"], "--scheduler"),
    (["--instances", "/nonexistent/folder"], "/nonexistent/folder"),
])
def test_bad_arguments_exit_2_with_one_line(argv, where, tmp_path, capsys):
    assert main(["sweep", *argv, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and where in err[0]
    assert not (tmp_path / "o").exists()


# ----- the slow tier: ≥ 200 instances over a separation grid through Dask -----------------------------------------
#: the grid of reports/sweep-reference/ (reports/README.md has the one command that regenerates it)
REFERENCE_GRID = dict(ms=[4, 8], separations=["2.2", "2.6", "3", "2sqrt3", "4"], clearances=["sqrt5"],
                      obstacle_counts=[0, 1], seeds=11)
REFERENCE = __import__("pathlib").Path(__file__).resolve().parents[2] / "reports" / "sweep-reference"


def _timeless(row: dict) -> dict:
    return {k: v for k, v in row.items() if not k.startswith("t_")}


@pytest.mark.slow
def test_a_sweep_of_220_instances_over_a_separation_grid_through_dask(tmp_path, dask_engine):
    tasks = generated_tasks(**REFERENCE_GRID, algorithm="relaxed", kernel="exact", allow_below_bound=True)
    summary = run_sweep(tasks, tmp_path, dask_engine, table_format="csv")
    assert summary["runs"] == 220 and summary["status"]["error"] == 0 and summary["status"]["lost"] == 0
    groups = {g["separation"]: g for g in summary["by_separation"]}
    for sep in ("2*sqrt(3)", "4"):  # at and above the bound: Theorem 6, confirmed run by run
        assert groups[sep]["verified"] == groups[sep]["runs"] == 44
    for sep in ("11/5", "13/5", "3"):
        assert groups[sep]["below_bound"] == 44
    assert summary["time_fit"]["m"] == [4, 8]
    # same seed, same answer: every row but its timings is the committed reference's
    rows = [_timeless(r) for r in read_table(tmp_path / "results.csv")]
    assert rows == [_timeless(r) for r in read_table(REFERENCE / "results.csv")]


@pytest.mark.slow
def test_sigterm_stops_a_dask_sweep_and_the_same_command_resumes_it(tmp_path):
    """The whole story from outside: a sweep on a LocalCluster killed by SIGTERM (a batch system's time limit)
    keeps what it wrote, says so, exits 130; the same command (here on the process pool) finishes the rest."""
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "out"
    argv = ["sweep", "--generate", "--m", "4,8", "--separation", "2.6,2sqrt3", "--obstacles", "0,1", "--seeds", "12",
            "--allow-below-bound", "--table", "csv", "--out", str(out), "--quiet"]
    proc = subprocess.Popen([sys.executable, "-m", "amapf_verify", *argv, "--engine", "dask", "--workers", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    results = out / "results.jsonl"
    deadline = time.monotonic() + 240
    while not (results.exists() and len(results.read_text().splitlines()) >= 6):
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    kept = len(ResultStore(out).finished())
    assert proc.returncode == 130 and "run the same command again to resume" in err
    assert 6 <= kept < 96
    assert main([*argv, "--engine", "processes", "--workers", "2"]) in (0, 1)
    summary = json.loads((out / "sweep.json").read_text())
    assert summary["runs"] == 96 and summary["this_session"]["resumed"] == kept
    assert summary["status"]["lost"] == summary["status"]["error"] == 0
