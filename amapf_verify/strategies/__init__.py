"""Hypothesis strategies for AMAPF-LA instances whose constraints are nearly tight — a public API.

Use them in your own tests to throw adversarial inputs at a planner or a validator::

    from hypothesis import given
    from amapf_verify import strategies as amapf_st

    @given(amapf_st.instances(max_agents=8))
    def test_my_planner(instance):
        ...

Every strategy draws **exact rational** coordinates (``gmpy2.mpq``) and returns
:class:`amapf_verify.model.Instance` objects (or points).  The constraints of the paper (section 4, Theorem 6) are

* *separation*: every two start/goal centres at distance ≥ 2√3·r (relaxed algorithm; 4·r for the original one);
* *clearance*: every start/goal centre at distance ≥ √5·r from every obstacle.

The strategies put many of these distances *just above* the bound — in [bound, bound + ε] with ε down to 10⁻¹⁸ —
and the ``invalid_by_a_hair`` strategies put one *just below*.  Bounds are given by their squares in units of r²
(``separation_sq=12`` means 2√3·r, ``16`` means 4·r, ``CLEARANCE_SQ = 5`` means √5·r), so every construction is
exact: a length L with L ≥ √X is a rational whose square is compared with the rational X, and directions are
rational unit vectors ((1−u²)/(1+u²), 2u/(1+u²)), so |L·direction|² = L² exactly.

Shrinking goes towards few agents, no obstacles, the direction (1, 0), radius 1 and short decimals (a margin of
10⁻¹ rather than 10⁻¹⁸), so a failing example shrinks to something a person can read.

Families, one module each by what it draws (as hypothesis's own strategies are laid out): :mod:`.exact`
(bounds, square-root bounds, unit vectors, radii, directions, tight lengths), :mod:`.points`, :mod:`.clearance`,
:mod:`.obstacles`, :mod:`.steps`, :mod:`.invalid`, :mod:`.instances`.  Every name below is importable from
``amapf_verify.strategies`` itself: :func:`near_bound_pairs`, :func:`tight_point_sets`, :func:`hexagonal_packings`,
:func:`swapped_blocks`, :func:`clearance_instances`, :func:`corner_wrap_instances`, :func:`fig5_instances`
(configurations aimed at steps 6(a) / 6(b)), :func:`grazing_instances` (the standalone test of eq. 6 on a knife's
edge), :func:`invalid_by_a_hair`, obstacles of any shape — :func:`convex_polygons`, :func:`rectilinear_polygons`
(L, U, comb), :func:`touching_obstacles` (grid cells, flush, overlapping), :func:`obstacle_groups` and the scenes
built from them, :func:`scene_instances` — and :func:`instances` (any of the valid families; also what
``st.from_type(Instance)`` draws).  Every public strategy's docstring ends with a runnable example.
"""

from __future__ import annotations

from hypothesis import strategies as st

from ..model import Instance
from .clearance import clearance_instances, corner_wrap_instances
from .exact import (CLEARANCE_SQ, MAX_MARGIN_DIGITS, ORIGINAL_SEPARATION_SQ, RELAXED_SEPARATION_SQ, _sq,
                    _sq_clearance, directions, radii, sqrt_lower, sqrt_upper, tight_lengths, unit_vector)
from .instances import as_doubles, float_representable, instances
from .invalid import Hair, invalid_by_a_hair
from .obstacles import (convex_polygons, obstacle_groups, rectilinear_polygons, scene_instances,
                        touching_obstacles)
from .points import _hex_sites, _hex_spacing, hexagonal_packings, near_bound_pairs, swapped_blocks, tight_point_sets
from .steps import fig5_instances, grazing_instances

__all__ = [
    "CLEARANCE_SQ", "MAX_MARGIN_DIGITS", "ORIGINAL_SEPARATION_SQ", "RELAXED_SEPARATION_SQ", "Hair",
    "as_doubles", "clearance_instances", "convex_polygons", "corner_wrap_instances", "directions", "fig5_instances",
    "float_representable", "grazing_instances",
    "hexagonal_packings",
    "instances", "invalid_by_a_hair", "near_bound_pairs", "obstacle_groups", "radii", "rectilinear_polygons",
    "scene_instances", "sqrt_lower", "sqrt_upper", "swapped_blocks",
    "tight_lengths", "tight_point_sets", "touching_obstacles", "unit_vector",
]


# st.from_type(Instance): also registered here, so that it works with hypothesis's plugins off
# (HYPOTHESIS_NO_PLUGINS); with them on, amapf_verify.hypothesis_plugin registers the same strategy
st.register_type_strategy(Instance, st.deferred(lambda: instances(max_agents=6)))
