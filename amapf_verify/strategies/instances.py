"""Everything: any valid family (what ``st.from_type(Instance)`` draws), and float-representable instances."""

from __future__ import annotations

from gmpy2 import mpq
from hypothesis import strategies as st

from ..model import Instance
from .exact import MAX_MARGIN_DIGITS, radii, RELAXED_SEPARATION_SQ
from .points import hexagonal_packings, swapped_blocks, tight_point_sets
from .clearance import clearance_instances, corner_wrap_instances
from .obstacles import scene_instances
from .steps import fig5_instances, grazing_instances


def as_doubles(instance: Instance) -> Instance:
    """The instance with every coordinate (and the radius) rounded to the nearest double — exactly that double's
    rational value — so a float kernel reads it without rounding.

    Example::

        >>> from amapf_verify.model import Instance
        >>> inst = as_doubles(Instance(starts=[(mpq(1, 3), mpq(0))], goals=[(mpq(4), mpq(0))]))
        >>> inst.starts[0][0] == mpq(*(1 / 3).as_integer_ratio())
        True
    """

    def rd(q):
        return mpq(*float(q).as_integer_ratio())

    def pts(ps):
        return [(rd(x), rd(y)) for x, y in ps]

    return Instance(starts=pts(instance.starts), goals=pts(instance.goals),
                    obstacles=[pts(o) for o in instance.obstacles], radius=rd(instance.radius),
                    bounds=None if instance.bounds is None else tuple(pts(instance.bounds)), name=instance.name)


def float_representable(strategy: st.SearchStrategy, separation="2*sqrt(3)") -> st.SearchStrategy:
    """Instances of ``strategy`` rounded to doubles (:func:`as_doubles`) that are still valid at ``separation``
    (checked exactly by :func:`amapf_verify.model.validation.validate`) — inputs for float-kernel planners whose
    decisions an exact re-check can compare without a rounded input in between.  Margins below the doubles'
    spacing do not survive rounding; use the ``base=2`` (dyadic) variants of :func:`hexagonal_packings` and
    :func:`grazing_instances` for margins down to 2⁻⁴⁴.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5, deadline=None)
        ... @given(float_representable(hexagonal_packings(2, 4, base=2, walls=False)))
        ... def check(instance):
        ...     assert all(float(x) == x for p in instance.starts for x in p)
        >>> check()
    """
    from ..model.validation import validate

    return strategy.map(as_doubles).filter(lambda inst: validate(inst, separation=separation).valid)


def instances(max_agents: int = 12, separation_sq=RELAXED_SEPARATION_SQ, obstacles=None,
              max_digits: int = MAX_MARGIN_DIGITS) -> st.SearchStrategy:
    """Any valid near-bound instance of the families above, up to ``max_agents`` agents (hundreds are fine for
    the packings).  ``obstacles``: None (either), True (only families with obstacles) or False (none).

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5, deadline=None)
        ... @given(instances(max_agents=4))
        ... def check(instance):
        ...     from amapf_verify.model import validate
        ...     assert validate(instance).valid
        >>> check()
    """

    @st.composite
    def free_sets(draw):
        r = draw(radii())
        pts = draw(tight_point_sets(4, 2 * max_agents, separation_sq, r, max_digits))
        if len(pts) % 2:
            pts = pts[:-1]
        order = draw(st.permutations(range(len(pts))))
        m = len(pts) // 2
        return Instance(starts=[pts[i] for i in order[:m]], goals=[pts[i] for i in order[m:]], radius=r,
                        name="tight point set")

    rows = max(1, min(6, max_agents))
    free = [free_sets(),
            hexagonal_packings(2, max(2, max_agents), separation_sq, max_digits=max_digits, walls=False),
            swapped_blocks(rows, max(1, max_agents // rows), separation_sq, max_digits=max_digits, walls=False),
            fig5_instances("6a", separation_sq, max_digits=max_digits, extra_agents=max(0, min(2, max_agents - 2))),
            *([fig5_instances("6b", separation_sq, max_digits=max_digits,
                              extra_agents=max(0, min(2, max_agents - 2)))] if mpq(separation_sq) < 16 else []),
            grazing_instances(separation_sq, max_digits=max_digits, extra_agents=max(0, min(2, max_agents - 2)))]
    walled = [hexagonal_packings(2, max(2, max_agents), separation_sq, max_digits=max_digits, walls=True),
              swapped_blocks(rows, max(1, max_agents // rows), separation_sq, max_digits=max_digits, walls=True),
              clearance_instances(3, max(2, max_agents), separation_sq, max_digits=max_digits),
              corner_wrap_instances(max(2, max_agents), separation_sq, max_digits=max_digits),
              scene_instances(3, max(2, max_agents), separation_sq)]
    if obstacles is True:
        return st.one_of(walled)
    if obstacles is False:
        return st.one_of(free)
    return st.one_of(free + walled)
