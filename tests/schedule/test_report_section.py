"""The report's concurrent-schedule section: the stage's makespan row, the schedule figure, the timed plan as an
artifact and one animation."""

import json

import pytest


@pytest.mark.slow  # the whole report folder is drawn: ~15 s on an idle machine
@pytest.mark.integration
def test_report_has_the_makespan_table_figure_and_animation(tmp_path):
    from amapf_verify.model import embedded

    from amapf_verify.model import load_plan
    from amapf_verify.report import write_report
    from amapf_verify.pipeline import check_instance

    rec, art = check_instance("fig1_step6a", embedded.load("fig1_step6a"), kernels=("exact",))
    sched = rec["schedule"]
    assert sched["status"] == "certified" and sched["undecided"] == 0
    assert sched["lower_bound_float"] <= sched["makespan"]["float"] <= sched["sequential_time_float"]
    report = {"format": "amapf-verify-report/1", "title": "t", "instances": [rec], "certified": True,
              "versions": {}}
    write_report(report, {"fig1_step6a": art}, tmp_path)
    md = (tmp_path / "report.md").read_text(encoding="utf-8")
    assert "## Concurrent schedules" in md and "| fig1_step6a | 2 |" in md
    assert (tmp_path / "schedule-fig1_step6a.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "animation-fig1_step6a.gif").read_bytes()[:3] == b"GIF"
    data = json.loads((tmp_path / "report.json").read_text(encoding="utf-8"))
    timed = load_plan(str(tmp_path / data["instances"][0]["artifacts"]["plan_timed"]))
    assert timed.kind == "timed" and data["animation"]["file"] == "animation-fig1_step6a.gif"
