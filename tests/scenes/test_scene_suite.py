"""One suite over obstacle shapes, every kernel: triangles, a hexagon, a 12-gon, L, U and comb shapes, touching
squares, overlapping polygons and a polygon with a hole (an agent inside the hole).  Each scene is validated,
planned and certified; the verdicts of the planner's kernel are compared with the exact kernel's (ground truth),
and the certifier — independent of the planner — judges every plan exactly."""

import pytest

from amapf_verify.certify import certify
from amapf_verify.model import load_instance, load_plan, plan_output_json, validate
from amapf_verify.numbers import get_kernel

from .shapes import SCENES, SYMBOLIC

import planner

CASES = [(name, k) for name in SCENES for k in ("float", "exact")] + [(name, "symbolic") for name in SYMBOLIC]


def scene(name):
    return load_instance(dict(SCENES[name], radius=1, name=name))


@pytest.fixture(scope="module")
def exact_runs():
    """The exact kernel's plan of every scene (the ground truth the other kernels are compared with)."""
    return {}


def exact_run(cache, name):
    if name not in cache:
        res = planner.plan(scene(name), kernel="exact")
        assert res.solved, res.error
        cache[name] = res
    return cache[name]


@pytest.mark.parametrize("name", sorted(SCENES))
def test_every_kernel_validates_alike(name):
    inst = scene(name)
    verdicts = {k: validate(inst, kernel=k).valid for k in ("float", "exact", "symbolic")}
    assert verdicts == {"float": True, "exact": True, "symbolic": True}


@pytest.mark.parametrize("name,kernel", CASES)
def test_plans_and_certifies(name, kernel, exact_runs):
    inst = scene(name)
    res = planner.plan(inst, kernel=kernel)
    assert res.solved, res.error
    # the plan as the plan command writes it (a float plan snapped exactly), read back and certified exactly
    plan = load_plan(plan_output_json(res.plan, inst))
    cert = certify(inst, plan, kernel="exact")
    if kernel == "float":
        # a float planner's arcs round a corner at r up to rounding: the exact certifier may find it an ulp
        # inside (what float arithmetic can promise, docs/search.md); nothing more than that
        assert cert.certified or all(abs(v.gap_float) < 1e-12 for v in cert.violations), cert.violations
    else:
        assert cert.certified, cert.violations
    truth = exact_run(exact_runs, name)
    assert res.cost == pytest.approx(truth.cost, rel=1e-9)
    assert res.steps == truth.steps
    if kernel == "symbolic":
        assert [(m.agent, m.goal) for m in res.plan.moves] == [(m.agent, m.goal) for m in truth.plan.moves]


@pytest.mark.parametrize("name", sorted(set(SCENES) - {"hexagon"}))
def test_some_path_bends_round_the_obstacles(name, exact_runs):
    """The scenes are built so that the agents' way is blocked: some geodesic bends round an obstacle corner
    (an arc), except in the hole scene, whose agents reach their goals straight within their own component."""
    res = exact_run(exact_runs, name)
    arcs = sum(1 for m in res.plan.moves for p in m.path.pieces if hasattr(p, "center"))
    assert (arcs == 0) if name == "hole" else (arcs > 0)


def test_hole_agent_stays_in_its_component(exact_runs):
    res = exact_run(exact_runs, "hole")
    inside = next(m for m in res.plan.moves if m.agent == 0)
    assert inside.goal == 0  # the only goal in the hole


def test_wrap_vertices_are_the_convex_corners_of_the_union():
    """Hand-derived ground truth: the touching squares' union is a 4 × 4 block plus a square touching it at the
    corner (4, 4); the overlapping cross's convex corners are its eight arm ends (the crossing points of the arms'
    edges are reflex, the triangle's vertex inside the arm is no corner at all)."""
    from planner.freespace import FreeSpace

    K = get_kernel("exact")

    def wraps(name):
        return {(float(x), float(y)) for x, y in FreeSpace(K, scene(name)).wrap_vertices}

    assert wraps("touching_squares") == {(0, 0), (4, 0), (0, 4), (6, 4), (4, 6), (6, 6)}
    # (4, 4) is a pinch of two opposite quadrants: their hull is a half-plane and more, so no wrap vertex
    cross = {(0, 4), (0, 8), (12, 4), (4, 0), (8, 0), (4, 12), (8, 12), (15, 6), (12.5, 10)}
    assert wraps("overlapping") == cross
    hole = wraps("hole")
    assert hole == {(0, 0), (14, 0), (14, 14), (0, 14)}  # the hole's corners are reflex for the region; cuts none


@pytest.mark.parametrize("start,end", [((-4, -4), (18, 18)),      # straight across the ring and its hole
                                       ((12, -4), (12, 1)),       # into the ring along the cut below the hole
                                       ((-4, 7), (1, 7))])        # into the ring's wall from outside
def test_certifier_judges_the_polygon_with_holes(start, end):
    """A single move through the ring's material — including exactly along the cut between two of its pieces — is
    rejected; the same instance's planned moves are certified (above)."""
    inst = load_instance({"obstacles": SCENES["hole"]["obstacles"], "starts": [list(start)], "goals": [list(end)]})
    plan = load_plan({"radius": 1, "kind": "sequential",
                      "moves": [{"agent": 0, "goal": 0, "path": {"start": list(start), "pieces": [{"line": list(end)}]}}]})
    cert = certify(inst, plan, kernel="exact")
    assert not cert.certified and {v.check for v in cert.violations} == {"clearance"}
