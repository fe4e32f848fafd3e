"""The execution seam: every engine runs JSON tasks, retries what failed and reports it, never drops a task."""

import json
import time

import pytest

from amapf_verify import __version__
from amapf_verify.engines import Engine, run_task


def _payloads(n, **extra):
    return {f"t{k}": {"n": k, **extra} for k in range(n)}


@pytest.mark.parametrize("name", ["local", "processes"])
def test_every_task_comes_back_once(name, flaky_module):
    with Engine(name, workers=2) as engine:
        out = {o.key: o for o in engine.map(f"{flaky_module}:echo", _payloads(5))}
    assert sorted(out) == [f"t{k}" for k in range(5)]
    assert all(o.ok and o.result == {"n": int(k[1:]), "square": int(k[1:]) ** 2} for k, o in out.items())


def test_dask_tasks_come_back_as_json(fresh_incidents, flaky_module):
    out = {o.key: o for o in fresh_incidents.map(f"{flaky_module}:echo", _payloads(6))}
    assert {k: o.result["square"] for k, o in out.items()} == {f"t{k}": k * k for k in range(6)}
    assert all(o.worker.startswith("tcp://") for o in out.values())  # it ran on the cluster's workers
    assert fresh_incidents.incidents.to_json()["failed_tasks"] == []


def test_the_wire_carries_text_and_the_version():
    text = run_task("json:loads", "k", json.dumps('{"a": [1, "1/3"]}'))
    envelope = json.loads(text)
    assert envelope["version"] == __version__ and envelope["result"] == {"a": [1, "1/3"]}


@pytest.mark.parametrize("name", ["local", "processes"])
def test_a_failing_task_is_retried_then_reported(name, flaky_module):
    with Engine(name, workers=2, retries=2) as engine:
        out = list(engine.map(f"{flaky_module}:always_raise", _payloads(2)))
    assert sorted(o.key for o in out) == ["t0", "t1"]
    assert all(not o.ok and "always fails" in o.error for o in out)
    inc = engine.incidents.to_json()
    assert len(inc["failed_tasks"]) == 2 and len(inc["failed_attempts"]) == 4  # 2 retries each, then given up


def test_dask_retries_a_failing_task_with_its_own_retries(fresh_incidents, flaky_module):
    out = list(fresh_incidents.map(f"{flaky_module}:always_raise", _payloads(1)))
    assert len(out) == 1 and not out[0].ok and "always fails" in out[0].error
    inc = fresh_incidents.incidents.to_json()
    assert [f["key"] for f in inc["failed_tasks"]] == ["t0"]
    assert [f["key"] for f in inc["failed_attempts"]] == ["t0", "t0"]  # retries=2: two attempts before the last


def test_a_dying_pool_process_is_replaced_and_its_task_rerun(tmp_path, flaky_module):
    payloads = {"dies": {"n": 1, "marker": str(tmp_path / "marker")}}
    with Engine("processes", workers=2) as engine:
        out = list(engine.map(f"{flaky_module}:die_once", payloads))
    assert [o.result for o in out] == [{"n": 1, "survived": True}]
    inc = engine.incidents.to_json()
    assert inc["lost_workers"] == 1 and inc["tasks_rescheduled_after_lost_worker"] == ["dies"]


def test_a_lost_dask_worker_is_retried_and_reported(tmp_path, fresh_incidents, flaky_module):
    payloads = {"dies": {"n": 1, "marker": str(tmp_path / "marker")}, "fine": {"n": 2, "marker": str(tmp_path)}}
    out = {o.key: o for o in fresh_incidents.map(f"{flaky_module}:die_once", payloads)}
    assert out["dies"].ok and out["dies"].result == {"n": 1, "survived": True}
    inc = fresh_incidents.incidents.to_json()
    assert inc["lost_workers"] >= 1 and "dies" in inc["tasks_rescheduled_after_lost_worker"]
    fresh_incidents.client.wait_for_workers(2, timeout=60)  # the nanny restarts it for the next tests


@pytest.mark.parametrize("name", ["local", "processes", "dask"])
def test_tasks_report_progress_on_every_engine(name, flaky_module, dask_engine):
    seen = []
    payloads = {f"t{k}": {"n": k} for k in range(1, 4)}  # 1 + 2 + 3 reports of 2 units
    if name == "dask":
        out = list(dask_engine.map(f"{flaky_module}:report_progress", payloads, progress=seen.append))
        deadline = time.monotonic() + 10  # events travel on their own stream: let the last ones arrive
        while sum(seen) < 12 and time.monotonic() < deadline:
            time.sleep(0.05)
    else:
        with Engine(name, workers=2) as engine:
            out = list(engine.map(f"{flaky_module}:report_progress", payloads, progress=seen.append))
    assert len(out) == 3 and sum(seen) == 12


def test_an_own_process_task_runs_in_a_child_of_the_dask_worker(flaky_module, dask_engine):
    """amapf_verify.engines.own_process: on Dask the task runs in a fresh process (not a worker process), its
    progress is relayed, and its failure comes back as the task's error."""
    import os

    seen = []
    out = {o.key: o for o in dask_engine.map(f"{flaky_module}:own_pid", {"a": {"n": 3}, "b": {"n": 4}},
                                             progress=seen.append)}
    deadline = time.monotonic() + 10
    while sum(seen) < 7 and time.monotonic() < deadline:
        time.sleep(0.05)
    workers = set(dask_engine.client.run(os.getpid).values())
    assert all(o.ok for o in out.values()) and sum(seen) == 7
    assert not {o.result["pid"] for o in out.values()} & (workers | {os.getpid()})
    failed = next(iter(dask_engine.map(f"{flaky_module}:own_raise", {"c": {"n": 5}})))
    assert not failed.ok and "fails in its own process" in failed.error


def test_scheduler_needs_the_dask_engine():
    with pytest.raises(ValueError, match="--scheduler needs --engine dask"):
        Engine("processes", scheduler="tcp://127.0.0.1:1")


def test_an_unreachable_scheduler_is_a_clear_error():
    from amapf_verify.engines import EngineError

    with pytest.raises(EngineError, match="cannot reach the dask scheduler at tcp://127.0.0.1:9"):
        Engine("dask", scheduler="tcp://127.0.0.1:9", connect_timeout="1s").__enter__()


def test_a_worker_of_another_version_is_refused():
    from amapf_verify.engines import _decode

    good = _decode("k", json.dumps({"version": __version__, "worker": "w", "result": [1]}))
    other = _decode("k", json.dumps({"version": "0.0.0-other", "worker": "w", "result": [1]}))
    assert good.ok and good.result == [1]
    assert not other.ok and "the worker runs amapf-verify 0.0.0-other" in other.error


@pytest.mark.parametrize("name", ["local", "processes", "dask"])
def test_shared_arrays_reach_every_task_and_are_freed(name, flaky_module, dask_engine):
    """Engine.share ships arrays once; every task of map(shared=) gets them (read-only); unshare frees them
    (the processes engine's shared-memory segment is gone)."""
    import numpy as np

    arrays = {"a": np.arange(10, dtype=np.int32), "b": np.linspace(0.0, 1.0, 5)}
    payloads = {f"t{k}": {"factor": k} for k in range(4)}
    engine = dask_engine if name == "dask" else Engine(name, workers=2).__enter__()
    try:
        handle = engine.share(arrays)
        out = {o.key: o for o in engine.map(f"{flaky_module}:array_sums", payloads, shared=handle)}
        assert all(o.ok for o in out.values()), [o.error for o in out.values()]
        assert {k: o.result for k, o in out.items()} == {f"t{k}": {"a": 45.0 * k, "b": 2.5 * k} for k in range(4)}
        engine.unshare(handle)
        if name == "processes":
            from multiprocessing import shared_memory

            with pytest.raises(FileNotFoundError):
                shared_memory.SharedMemory(name=handle["segment"])
    finally:
        if name != "dask":
            engine.close()


def test_shared_arrays_must_be_plain_numbers():
    import numpy as np

    with Engine("local") as engine, pytest.raises(ValueError, match="plain numeric"):
        engine.share({"x": np.array([object()])})


def test_an_interrupt_abandons_the_runs_in_flight(flaky_module):
    """Ctrl-C / SIGTERM inside a map (here an alarm raising KeyboardInterrupt after 1 s): leaving the engine
    terminates the pool's process instead of waiting out its 60 s task."""
    import signal

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGALRM, interrupt)
    t0 = time.perf_counter()
    try:
        with pytest.raises(KeyboardInterrupt):
            with Engine("processes", workers=1) as engine:
                signal.alarm(1)
                list(engine.map(f"{flaky_module}:sleep_for", {"long": {"seconds": 60}}))
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert time.perf_counter() - t0 < 20
