"""Generated scenes of any obstacle shape (``strategies.scene_instances``): every one validates in every kernel,
and the exact planner's plan of it passes the independent certifier."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify import strategies as S
from amapf_verify.certify import certify
from amapf_verify.geometry import polygon_defect
from amapf_verify.model import Instance, load_instance, validate
from amapf_verify.numbers import get_kernel

import planner
EXACT = get_kernel("exact")


@settings(max_examples=15, deadline=None)
@given(S.scene_instances(max_groups=2, max_agents=5))
def test_scenes_validate_plan_and_certify(inst):
    assert all(polygon_defect(EXACT, p) is None for p in inst.obstacles)
    assert validate(inst, kernel="exact").valid
    assert load_instance(inst.to_json()) == inst
    res = planner.plan(inst, kernel="exact")
    assert res.solved, res.error
    cert = certify(inst, res.plan)
    assert cert.certified, cert.violations[:2]


@settings(max_examples=25, deadline=None)
@given(S.obstacle_groups())
def test_obstacle_groups_are_simple_polygons(group):
    polys, _ = group
    assert all(polygon_defect(EXACT, p) is None for p in polys)


@settings(max_examples=15, deadline=None)
@given(S.rectilinear_polygons(), S.convex_polygons())
def test_shapes_are_non_convex_and_convex(rect, conv):
    from amapf_verify.geometry.predicates import orientation

    def turns(poly):
        n = len(poly)
        return {orientation(EXACT, poly[i - 1], poly[i], poly[(i + 1) % n]) for i in range(n)}

    assert turns(rect) == {1, -1}  # an L, U or comb has a reflex corner
    assert turns(conv) == {1}


@settings(max_examples=8, deadline=None)
@given(S.scene_instances(max_groups=2, max_agents=3))
def test_exact_validation_agrees_with_the_symbolic_kernel(inst):
    """Cross-kernel: the exact kernel's verdicts on generated scenes (clearances within 10⁻¹⁸ of √5·r) are the
    symbolic kernel's (the ground truth), violation for violation."""
    exact = validate(inst, kernel="exact")
    symbolic = validate(inst, kernel="symbolic")
    assert exact.valid and symbolic.valid


@settings(max_examples=8, deadline=None)
@given(S.scene_instances(max_groups=2, max_agents=3), st.integers(0, 3))
def test_a_point_moved_onto_an_obstacle_is_rejected_by_every_exact_kernel(inst, which):
    """Cross-kernel on an invalid twin: start 0 moved onto a vertex of an obstacle is rejected, with the same
    violations, by the exact and the symbolic kernel."""
    poly = inst.obstacles[which % len(inst.obstacles)]
    bad = Instance(starts=[poly[0]] + inst.starts[1:], goals=inst.goals, obstacles=inst.obstacles,
                   radius=inst.radius)
    exact = validate(bad, kernel="exact")
    symbolic = validate(bad, kernel="symbolic")
    assert not exact.valid
    assert [(v.kind, v.points, v.obstacle) for v in exact.violations] == \
        [(v.kind, v.points, v.obstacle) for v in symbolic.violations]
