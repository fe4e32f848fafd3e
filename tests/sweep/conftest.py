"""Fixtures of the engine and sweep tests: one LocalCluster per test session (starting one costs seconds), and a
small task module the workers can import whose tasks fail on purpose (a worker that dies once, a task that always
raises) — written to a folder on ``sys.path`` before any worker process starts, so that spawned workers (and the
workers a nanny restarts) import it too."""

import sys
import textwrap

import pytest

FLAKY = textwrap.dedent('''
    """Tasks for the engine tests: JSON in, JSON out, like every engine task."""
    import os
    import pathlib


    def echo(payload):
        return {"n": payload["n"], "square": payload["n"] ** 2}


    def die_once(payload):
        """The worker process dies (no exception, no goodbye) the first time; the rerun succeeds."""
        marker = pathlib.Path(payload["marker"])
        if not marker.exists():
            marker.write_text("died once")
            os._exit(17)
        return {"n": payload["n"], "survived": True}


    def report_progress(payload):
        from amapf_verify.engines import task_progress

        for _ in range(payload["n"]):
            task_progress(2)
        return {"n": payload["n"]}


    def array_sums(payload, arrays):
        """A task with shared arrays: their sums, scaled by the payload's factor."""
        return {name: float(a.sum()) * payload["factor"] for name, a in sorted(arrays.items())}


    def always_raise(payload):
        raise ValueError(f"task {payload['n']} always fails")


    def own_pid(payload):
        from amapf_verify.engines import task_progress

        task_progress(payload["n"])
        return {"pid": os.getpid()}


    def sleep_for(payload):
        import time

        time.sleep(payload["seconds"])
        return {"slept": payload["seconds"]}


    def own_raise(payload):
        raise ValueError(f"task {payload['n']} fails in its own process")


    from amapf_verify.engines import own_process

    own_process(own_pid)
    own_process(own_raise)
''')


@pytest.fixture(scope="session")
def flaky_module(tmp_path_factory):
    folder = tmp_path_factory.mktemp("engine_tasks")
    (folder / "amapf_engine_test_tasks.py").write_text(FLAKY)
    sys.path.insert(0, str(folder))
    yield "amapf_engine_test_tasks"
    sys.path.remove(str(folder))


@pytest.fixture(scope="session")
def dask_engine(flaky_module):
    """A LocalCluster with 2 worker processes (``dask`` engine), shared by the session."""
    from amapf_verify.engines import Engine

    with Engine("dask", workers=2, retries=2) as engine:
        yield engine


@pytest.fixture
def fresh_incidents(dask_engine):
    from amapf_verify.engines import Incidents

    dask_engine.incidents = Incidents()
    return dask_engine
