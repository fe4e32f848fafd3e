"""`certify --suite` on the execution seam: the same report on every engine, timings aside."""

import json

from amapf_verify.cli import main
from amapf_verify.pipeline import comparable, run_pipeline
from amapf_verify.sweep.generate import generated_instance


def _suite():
    return [(f"gen{k}", generated_instance(3 + k, "2sqrt3", "sqrt5", k, seed=k)) for k in range(2)]


def test_the_suite_report_is_the_same_on_every_engine(dask_engine):
    kwargs = dict(kernels=("exact",), prove=False, sharp=False, search=False)
    here, _ = run_pipeline(_suite(), **kwargs)
    on_dask, artifacts = run_pipeline(_suite(), engine=dask_engine, **kwargs)
    assert comparable(here) == comparable(on_dask)
    assert here["certified"] and [r["name"] for r in on_dask["instances"]] == ["gen0", "gen1"]
    # the artifacts the report's figures are drawn from came back too
    assert all(set(a.plans) == {"exact"} and "exact" in a.traces for a in artifacts.values())


def test_certify_command_takes_the_engine_flags(tmp_path, capsys):
    for name, inst in _suite():
        (tmp_path / f"{name}.json").write_text(json.dumps(inst.to_json()))
    reports = []
    for engine in ("local", "processes"):
        code = main(["certify", "--suite", str(tmp_path), "--no-prove", "--json", "--engine", engine,
                     "--workers", "2"])
        assert code == 0
        reports.append(comparable(json.loads(capsys.readouterr().out)))
    assert reports[0] == reports[1]
