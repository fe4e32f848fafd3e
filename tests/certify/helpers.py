"""Hand-made instances, plans and traces for the certifier's tests (no planner involved)."""

from __future__ import annotations

import copy

from amapf_verify.model import load_instance, load_plan


def line(x, y):
    return {"line": [x, y]}


def arc(cx, cy, x, y, ccw=True):
    return {"arc": {"center": [cx, cy], "to": [x, y], "ccw": ccw}}


def move(agent, goal, start, pieces, times=None):
    m = {"agent": agent, "goal": goal, "path": {"start": list(start), "pieces": pieces}}
    if times is not None:
        m["times"] = times
    return m


def plan(moves, kind="sequential", radius=1, **fields):
    """A plan from moves; ``fields``: further top-level fields (``agents``, ``at_goal``, ``max_speed``)."""
    return load_plan({"radius": radius, "kind": kind, "moves": moves, **fields})


def instance(starts, goals, obstacles=(), bounds=None, radius=1):
    obj = {"radius": radius, "starts": [list(p) for p in starts], "goals": [list(p) for p in goals],
           "obstacles": [list(map(list, poly)) for poly in obstacles]}
    if bounds is not None:
        obj["bounds"] = bounds
    return load_instance(obj)


def row_instance(n, spacing=4, height=6):
    """n agents on the x axis, each with the goal straight above it; no obstacles."""
    starts = [(spacing * i, 0) for i in range(n)]
    goals = [(spacing * i, height) for i in range(n)]
    return starts, goals


def row_plan_moves(n, spacing=4, height=6):
    return [move(i, i, (spacing * i, 0), [line(spacing * i, height)]) for i in range(n)]


# ----- traces ------------------------------------------------------------------------------------------------
def trace_6a(kernel="exact", s_i=("5", "1")):
    """A hand-computed step 6(a): γ_j runs straight from s_j = (0, 0) to τ = (10, 0); s_i = (5, 1) blocks it and
    the path leaves its 2-disc last at (5 + √3, 0), 3 + … ≥ 2 from τ; agent i goes [s_i, (5 + √3, 0)] then along
    γ_j.  Agent i's own goal (5, 10) is reached straight up."""
    jx = "5 + sqrt(3)"
    inst = instance([(0, 0), (5, 1)], [(10, 0), (5, 10)])
    t = {"format": "amapf-verify-trace/1", "algorithm": "relaxed", "kernel": kernel, "radius": 1,
         "paths": [{"start": [0, 0], "pieces": [line(10, 0)]},
                   {"start": [5, 1], "pieces": [line(5, 10)]},
                   {"start": [5, 1], "pieces": [line(jx, 0), line(10, 0)]},
                   {"start": [0, 0], "pieces": [line(5, 10)]}],
         "iterations": [
             {"index": 0, "remaining_starts": [0, 1], "remaining_goals": [0, 1], "filled_goals": [],
              "assignment": [{"agent": 0, "goal": 0, "path": 0, "length": 10.0},
                             {"agent": 1, "goal": 1, "path": 1, "length": 9.0}],
              "assignment_cost": 19.0, "standalone_goal": 0, "standalone_agent": 0,
              "blocker": 1, "blocking_point": [jx, 0], "blocking_piece": 0, "blocking_ties": [],
              "branch": "6a", "junction": [jx, 0], "junction_piece": 0,
              "move": {"agent": 1, "goal": 0, "path": 2},
              "lemma2": {"A": [jx, 0], "B": [5, 1]}, "lemma3": None, "lemma4": None,
              "standing": [[0, 0]]}]}
    return inst, t


def trace_6b(kernel="exact"):
    """A hand-computed step 6(b): γ_j from (0, 0) to τ = (10, 0); s_i = (8.5, 1.5) blocks it last and the exit
    point (8.5 + √(7)/2, 0) is closer than 2 to τ, so the junction is (8, 0), exactly 2 from τ."""
    jx = "17/2 + sqrt(7)/2"
    inst = instance([(0, 0), ("8.5", "1.5")], [(10, 0), (20, 20)])
    t = {"format": "amapf-verify-trace/1", "algorithm": "relaxed", "kernel": kernel, "radius": 1,
         "paths": [{"start": [0, 0], "pieces": [line(10, 0)]},
                   {"start": ["8.5", "1.5"], "pieces": [line(20, 20)]},
                   {"start": ["8.5", "1.5"], "pieces": [line(8, 0), line(10, 0)]}],
         "iterations": [
             {"index": 0, "remaining_starts": [0, 1], "remaining_goals": [0, 1], "filled_goals": [],
              "assignment": [{"agent": 0, "goal": 0, "path": 0, "length": 10.0},
                             {"agent": 1, "goal": 1, "path": 1, "length": 21.6}],
              "assignment_cost": 31.6, "standalone_goal": 0, "standalone_agent": 0,
              "blocker": 1, "blocking_point": [jx, 0], "blocking_piece": 0, "blocking_ties": [],
              "branch": "6b", "junction": [8, 0], "junction_piece": 0,
              "move": {"agent": 1, "goal": 0, "path": 2},
              "lemma2": None, "lemma3": {"crossings": 1, "final_segment": [[0, 0], [10, 0]]},
              "lemma4": {"A": [10, 0], "B": [8, 0], "C": ["8.5", "1.5"]},
              "standing": [[0, 0]]}]}
    return inst, t


def edited(trace, fn):
    t = copy.deepcopy(trace)
    fn(t)
    return t
