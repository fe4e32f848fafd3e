"""Theorem 5 on a planner state (planner/theorem5_state.py) when the exact F test rejects an edge the accelerator
admitted: the edge is banned as in the planner's own loop, and only the column whose tree used it is recomputed."""

from fractions import Fraction

from amapf_verify.model import Instance


def _grazing_instance(eps="1/1000000000000"):
    """Agent 0's straight start → goal segment passes an obstacle's apex at 1 − eps < r = 1: out of F, exactly (by
    construction), but within the accelerator's slack (≥ 1e-9 × scale), so the tangent graph admits it and the exact
    test must reject it.  Agents 1–3 are far from the apex: their straight paths keep well clear of it."""
    apex_y = str(-1 + Fraction(eps))
    return Instance.from_json({
        "name": "grazing_apex", "radius": 1,
        "obstacles": [[["9", "-4"], ["11", "-4"], ["10", apex_y]]],
        "starts": [[0, 0], [0, 12], [0, 20], [0, 28]],
        "goals": [[20, 0], [20, 12], [20, 20], [20, 28]]})


def test_a_rejected_edge_costs_one_column_not_all():
    from planner.algorithm import _Planner
    from planner.theorem5_state import planner_state_costs

    inst = _grazing_instance()
    p = _Planner(inst, "relaxed", "exact", False, False)
    goals, paths, costs = planner_state_costs(p)
    assert len(p.banned) >= 1 and p.counters["edges_rejected"] == len(p.banned)
    # agent 0's path to goal 0 is not the straight segment (which is out of F): it bends round the apex
    assert len(paths[0][0]["pieces"]) > 1, paths[0][0]
    # before, every column was dropped after a rejection (4 recomputed here); now only the ones using the edge
    assert 1 <= p.counters["columns_recomputed"] <= len(p.banned)
    for a in (1, 2, 3):  # the far agents' paths to their own goals stay the straight segments
        assert len(paths[a][a]["pieces"]) == 1
