"""The cyclic-blocking strategies and the slack optimiser (amapf_verify/search/cycles.py): generated instances are
valid at their separation (validated exactly), and below 4/√3 the optimiser's negative slack is an exactly
verified counterexample; above it the certified theorem says no negative slack can exist."""

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings

from amapf_verify.certify.theorem5 import check_free_space
from amapf_verify.model import load_instance
from amapf_verify.model.validation import validate
from amapf_verify.search.cycles import cycle_configuration, cycle_instances, exact_instance, free_slack, optimise


@pytest.mark.parametrize("length", [2, 3])
def test_configuration_scaled_to_separation(length):
    rng = np.random.default_rng(1)
    s, g = cycle_configuration(rng.uniform(-1, 1, 4 * length), length, 2.5)
    pts = np.vstack([s, g])
    d = min(math.dist(a, b) for a, b in itertools.combinations(pts, 2))
    assert abs(d - 2.5) < 1e-12


def test_hexagram_template_slack_is_the_height_gap():
    # the zero-parameter 3-cycle is the hexagram: slack σ√3/2 − 2 (the height of an equilateral triangle)
    for sep in (2.2, 2.5, 3.0):
        s, g = cycle_configuration(np.zeros(12), 3, sep)
        assert abs(free_slack(s, g) - (sep * math.sqrt(3) / 2 - 2)) < 1e-9


def test_optimiser_below_bound_finds_exact_counterexample():
    slack, x = optimise(3, 2.25, seed=0, starts_n=2, maxiter=200)
    assert slack < 0
    s, g = cycle_configuration(x, 3, 2.25)
    data = exact_instance(s, g, "2.25")
    assert data is not None
    assert check_free_space(load_instance(data))["verdict"] == "no-standalone-goal"


@settings(max_examples=8, deadline=None)
@given(cycle_instances(5, 3, corner=True))
def test_cycle_instances_valid(inst):
    assert validate(inst, separation="sqrt(5)", clearance="sqrt(5)", kernel="exact").valid
    assert len(inst.obstacles) == 1 and inst.m == 3
