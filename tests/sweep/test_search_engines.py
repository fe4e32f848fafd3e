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


def _shard_specs(seed: int, per_shard: int) -> list:
    """One spec per arm of the collision target (its arms include grazing_instances and the packings, the
    strategies that warned on Dask), as run_search makes them."""
    from amapf_verify.search.engine import target_arms
    from gmpy2 import mpq

    n = len(target_arms("collision", mpq(12)))
    return [{"target": "collision", "options": {"algorithm": "relaxed", "kernel": "exact"}, "separation_sq": "12",
             "separation": "2*sqrt(3)", "arm": k, "seed": seed * 1000 + k, "max_examples": per_shard,
             "budget_seconds": None, "database": None} for k in range(n)]


def test_search_draws_the_same_examples_on_dask_without_the_random_warning(dask_engine):
    """Issue 19.3: a Dask worker's event loop advances the global random state (dask.sizeof's random.sample)
    while a shard draws in a worker thread; hypothesis warns and loses determinism.  Each shard now runs in a
    process of its own on Dask: the same examples as on the process pool, and no warning."""
    from amapf_verify.engines import Engine

    specs = {f"shard-{k}": s for k, s in enumerate(_shard_specs(seed=3, per_shard=5))}
    with Engine("processes", workers=2) as pool:
        on_processes = {o.key: o.result for o in pool.map("amapf_verify.search.engine:search_shard", specs)}
    on_dask = {o.key: o.result for o in dask_engine.map("amapf_verify.search.engine:search_shard", specs)}
    assert set(on_processes) == set(on_dask) == set(specs)
    for key in specs:
        assert on_dask[key]["examples"] == on_processes[key]["examples"], key
        assert on_dask[key]["examined"] == on_processes[key]["examined"]
        for result in (on_dask[key], on_processes[key]):
            assert not [w for w in result["warnings"] if "random" in w], result["warnings"]
