"""Regression: obstacles with different vertex counts in one instance (a triangle, a hexagon, an L-shaped rack)
used to crash the planner (``shapely.polygons`` on ragged rings).  Planned in the exact kernel, the plan must pass
the independent certifier."""

import pytest

from amapf_verify.certify import certify
from amapf_verify.model import load_instance

import planner

MIXED_SMALL = {
    "radius": 1,
    "obstacles": [[[4, 3], [7, 3], [5, 6]],
                  [[12, 2], [14, 1], [16, 2], [16, 4], [14, 5], [12, 4]],
                  [[3, 11], [9, 11], [9, 13], [5, 13], [5, 17], [3, 17]]],
    "starts": [[0, 0], [0, 8], [10, 8], [18, 16]],
    "goals": [[19, 0], [14, 9], [9, 17], [0, 20]],
}


def test_ragged_obstacles_plan_and_certify():
    inst = load_instance(MIXED_SMALL)
    res = planner.plan(inst, kernel="exact")
    assert res.solved, res.error
    cert = certify(inst, res.plan)
    assert cert.certified, cert.violations
