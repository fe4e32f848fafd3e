"""``plan(engine=)``: the geodesic columns computed on a process pool or a Dask LocalCluster (the graph's matrix
shipped once per graph version) give the same plan and trace, byte for byte, as the columns computed in this
process.  Ground truth: the local run (no engine), whose columns are checked elsewhere against graphs built from
scratch (tests/planner/test_lazy.py)."""

import json

import pytest

import planner
import planner.algorithm as algorithm
from amapf_verify.engines import Engine




def _plan_bytes(inst, engine, incremental):
    res = planner.plan(inst, "relaxed", "exact", trace=True, progress=False, engine=engine, incremental=incremental)
    assert res.solved, res.error
    return (json.dumps(res.plan.to_json("exact"), sort_keys=True).encode(),
            json.dumps(res.trace, sort_keys=True).encode(), res.counters)


@pytest.fixture
def every_request_on_the_engine(monkeypatch):
    """Tiny batches, and every request sent to the engine: a small instance then exercises many tasks, many maps
    and (incremental=False: a new graph every iteration) many shipped graph versions."""
    monkeypatch.setattr(algorithm, "COLUMN_BATCH", 3)
    monkeypatch.setattr(algorithm, "ENGINE_MIN_BATCHES", 1)


@pytest.mark.parametrize("incremental", [True, False])
@pytest.mark.parametrize("name", ["processes", "dask"])
def test_the_engines_plan_byte_for_byte_as_local(name, incremental, every_request_on_the_engine, dask_engine,
                                                 bench_planner):
    inst = bench_planner.SCENES["dense"](14, 3)
    plan_local, trace_local, counters_local = _plan_bytes(inst, None, incremental)
    if name == "dask":
        plan_e, trace_e, counters = _plan_bytes(inst, dask_engine, incremental)
    else:
        with Engine("processes", workers=2) as engine:
            plan_e, trace_e, counters = _plan_bytes(inst, engine, incremental)
            assert engine.incidents.to_json()["failed_tasks"] == []
    assert plan_e == plan_local and trace_e == trace_local
    # the engine did compute the columns: every batch there, one shipped graph per version used
    assert counters["engine_batches"] * algorithm.COLUMN_BATCH >= counters["columns_computed"] > 0
    assert counters.get("engine_batches_failed", 0) == 0
    assert 1 <= counters["graphs_shipped"] <= counters["graph_builds"]
    if not incremental:
        assert counters["graph_builds"] > 1  # several versions shipped, each once
    assert {k: v for k, v in counters.items() if not k.startswith(("engine_", "graphs_"))} == counters_local


def test_a_failed_engine_batch_is_computed_here(every_request_on_the_engine, monkeypatch, bench_planner):
    """A batch the engine cannot bring back (its task raised on every retry) is computed in this process: the
    plan is still the local one, and the counter says how many batches that was."""
    inst = bench_planner.SCENES["dense"](14, 3)
    plan_local, trace_local, _ = _plan_bytes(inst, None, True)
    monkeypatch.setattr(algorithm, "COLUMNS_TASK", "planner.columns:no_such_task")
    with Engine("processes", workers=2, retries=0) as engine:
        plan_e, trace_e, counters = _plan_bytes(inst, engine, True)
    assert (plan_e, trace_e) == (plan_local, trace_local)
    assert counters["engine_batches_failed"] > 0 and counters["engine_batches"] == 0


def test_plan_command_engine_flag_writes_the_same_files(tmp_path, capsys, every_request_on_the_engine,
                                                        bench_planner):
    """``amapf-verify plan --engine processes --workers 2``: the same plan and trace files as ``--engine local``;
    its ``--json`` counters say the columns ran on the engine."""
    from amapf_verify.cli import main

    inst = tmp_path / "inst.json"
    inst.write_text(json.dumps(bench_planner.SCENES["dense"](10, 2).to_json()))
    files = {}
    for name in ("local", "processes"):
        out, tr = tmp_path / f"{name}.plan.json", tmp_path / f"{name}.trace.json"
        assert main(["plan", str(inst), "-o", str(out), "--trace", str(tr), "--engine", name, "--workers", "2",
                     "--json"]) == 0
        files[name] = (out.read_bytes(), tr.read_bytes(), json.loads(capsys.readouterr().out)["counters"])
    assert files["processes"][:2] == files["local"][:2]
    assert files["processes"][2]["engine_batches"] > 0 and "engine_batches" not in files["local"][2]


def test_plan_command_scheduler_needs_dask(tmp_path, capsys):
    from amapf_verify.cli import main

    assert main(["plan", "embedded:fig3_step6b", "-o", str(tmp_path / "p.json"), "--scheduler",
                 "tcp://127.0.0.1:1"]) == 2
    assert "--scheduler needs --engine dask" in capsys.readouterr().err
    assert not (tmp_path / "p.json").exists()
