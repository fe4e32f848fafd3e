"""Free space with several connected components: the planner assigns within each; a component with more starts
than goals (or fewer) ends the run with exit 1 and a message naming it and its counts — no plan, no traceback."""

import json

import pytest

from amapf_verify.cli import main
from amapf_verify.model import load_instance

from .shapes import SCENES

import planner
from planner.components import UnbalancedComponent, terminal_components  # noqa: E402

RING = SCENES["hole"]["obstacles"]


def ring_instance(starts, goals):
    return load_instance({"obstacles": RING, "starts": starts, "goals": goals})


def test_components_of_the_ring():
    """Hand-derived: inside the ring's hole is one component, outside another; a third component is an agent
    boxed in by four touching walls."""
    inst = load_instance({
        "obstacles": RING + [[[30, 0], [44, 0], [44, 2], [30, 2]], [[30, 12], [44, 12], [44, 14], [30, 14]],
                             [[30, 2], [32, 2], [32, 12], [30, 12]], [[42, 2], [44, 2], [44, 12], [42, 12]]],
        "starts": [[5, 5], [-4, -4], [37, 4.5]], "goals": [[9, 9], [18, 18], [37, 9.5]]})
    fs = planner.freespace.FreeSpace(planner.algorithm.get_kernel("exact"), inst)
    graph = planner.geodesics.TangentGraph(fs, range(3), range(3))
    comps = terminal_components(graph)
    assert [(c["starts"], c["goals"]) for c in comps] == [([0], [0]), ([1], [1]), ([2], [2])]
    res = planner.plan(inst, kernel="exact")
    assert res.solved, res.error
    assert sorted((m.agent, m.goal) for m in res.plan.moves) == [(0, 0), (1, 1), (2, 2)]


def test_unbalanced_component_is_named():
    inst = ring_instance([[5, 5], [-4, -4], [18, 3]], [[18, 9], [18, 18], [-4, 18]])
    with pytest.raises(UnbalancedComponent) as info:
        planner.plan(inst, kernel="exact", raise_errors=True)
    msg = str(info.value)
    assert "component 0 has 1 start(s) and 0 goal(s)" in msg and "starts 0" in msg
    assert "component 1 has 2 start(s) and 3 goal(s)" in msg
    assert [(c["starts"], c["goals"]) for c in info.value.components] == [([0], []), ([1, 2], [0, 1, 2])]


def test_unbalanced_component_cli_exit_1_no_plan(tmp_path, capsys):
    path = tmp_path / "inst.json"
    path.write_text(json.dumps({"obstacles": RING, "starts": [[5, 5], [-4, -4]], "goals": [[18, 9], [18, 18]]}))
    out = tmp_path / "plan.json"
    assert main(["plan", str(path), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "component 0 has 1 start(s) and 0 goal(s)" in err and "Traceback" not in err
    assert not out.exists()
