"""Same seed, same answer, whatever the engine: `search` on a process pool and on a LocalCluster with 1 and with
2 workers gives the same JSON (timings aside)."""

import json
import time

from amapf_verify.cli import main
from amapf_verify.search.engine import result_json, run_search


def _comparable(result: dict) -> dict:
    out = json.loads(result_json(result))
    out.pop("seconds")
    return out


def _scale(engine, n):
    engine.cluster.scale(n)
    deadline = time.monotonic() + 60
    while engine.describe()["workers"] != n:
        assert time.monotonic() < deadline, "the LocalCluster did not scale"
        time.sleep(0.1)


def test_search_gives_the_same_json_on_every_engine(dask_engine):
    kwargs = dict(max_examples=14, seed=5, separation="2*sqrt(3)", out=None, progress=False, use_database=False)
    on_processes = _comparable(run_search("collision", workers=2, **kwargs))
    on_two = _comparable(run_search("collision", executor=dask_engine, **kwargs))
    _scale(dask_engine, 1)  # the session's LocalCluster with one worker, then two again
    try:
        on_one = _comparable(run_search("collision", executor=dask_engine, **kwargs))
    finally:
        _scale(dask_engine, 2)
    assert on_processes == on_one == on_two
    assert on_processes["examined"] == 14 and on_processes["shards"] > 1


def test_search_command_takes_the_engine_flags(capsys, tmp_path):
    code = main(["search", "--target", "collision", "--max-examples", "6", "--seed", "1", "--engine", "local",
                 "--out", str(tmp_path), "--json"])
    local = json.loads(capsys.readouterr().out)
    assert code == 0 and local["examined"] == 6
    assert main(["search", "--target", "collision", "--engine", "processes", "--scheduler", "tcp://x:1",
                 "--out", str(tmp_path)]) == 2
    assert "--scheduler needs --engine dask" in capsys.readouterr().err
