"""Imported scenes go through the CLI like any instance: import → plan (exact) → check, exit 0 at every step."""

from pathlib import Path

import pytest

import planner
from amapf_verify.model import embedded
from amapf_verify.cli import main
from amapf_verify.jsonio import load_exact
from amapf_verify.model.instance import exact_point

INSTANCES = Path(embedded.__file__).parent / "instances"


@pytest.mark.parametrize("importer", [
    ["movingai", str(INSTANCES / "movingai_rooms.map"), str(INSTANCES / "movingai_rooms.scen")],
    ["discopygal", str(INSTANCES / "discopygal_room.discopygal.json")],
])
def test_import_plan_check(tmp_path, capsys, importer):
    inst, plan = tmp_path / "instance.json", tmp_path / "plan.json"
    assert main(["import", *importer, "-o", str(inst)]) == 0
    assert main(["plan", str(inst), "--kernel", "exact", "-o", str(plan)]) == 0
    assert main(["check", str(inst), str(plan)]) == 0
    assert "CERTIFIED" in capsys.readouterr().out
    scene = tmp_path / "scene.json"
    assert main(["export", "discopygal", str(inst), str(plan), "-o", str(scene)]) == 0
    moves = load_exact(plan)["moves"]
    robots = load_exact(scene)["robots"]
    instance = load_exact(inst)
    assert len(robots) == len(moves) == len(instance["starts"])
    for robot, move in zip(robots, moves):  # robot k: the k-th move's start and goal, as exact decimals
        assert tuple(robot["start"]) == exact_point(instance["starts"][move["agent"]], "start")
        assert tuple(robot["end"]) == exact_point(instance["goals"][move["goal"]], "goal")


def test_float_plan_of_a_radius_without_a_double_is_judged(tmp_path):
    # radius 1/5 has no exact double: the float plan's radius is snapped back to the instance's, like its ends, so
    # the certifier judges the motion (a float plan may graze a corner by rounding: exit 0 or 1), not exit 2
    inst, plan = tmp_path / "instance.json", tmp_path / "plan.json"
    assert main(["import", "movingai", str(INSTANCES / "movingai_rooms.map"), str(INSTANCES / "movingai_rooms.scen"),
                 "-o", str(inst)]) == 0
    assert load_exact(inst)["radius"] == "1/5"
    # plan writes only what the independent certifier accepts: a float plan that grazes a corner by rounding is
    # exit 1 with nothing written; either way never exit 2 over the radius
    code = main(["plan", str(inst), "--kernel", "float", "-o", str(plan)])
    assert code in (0, 1) and plan.exists() == (code == 0)
    if code == 0:
        assert load_exact(plan)["radius"] == "1/5"
        assert main(["check", str(inst), str(plan)]) == 0
