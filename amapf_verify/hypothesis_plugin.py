"""hypothesis plugin: ``st.from_type(Instance)`` draws from :func:`amapf_verify.strategies.instances`.

Registered through the ``hypothesis`` entry point (pyproject.toml), which hypothesis runs while it is being
imported — possibly because :mod:`amapf_verify.strategies` is importing it — so this module imports neither
hypothesis's internals nor the strategies module at its top: the strategy is deferred until first drawn."""

from __future__ import annotations


def register() -> None:
    """Register ``Instance`` → valid near-bound instances of any family (up to 6 agents, obstacles of any shape)."""
    from hypothesis import strategies as st

    from .model import Instance

    def draw():
        from .strategies import instances

        return instances(max_agents=6)

    st.register_type_strategy(Instance, st.deferred(draw))
