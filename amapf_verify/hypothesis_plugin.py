"""hypothesis plugin: ``st.from_type(Instance)`` draws from :func:`amapf_verify.strategies.instances`.

Registered through the ``hypothesis`` entry point (pyproject.toml), which hypothesis runs while it is being
imported — in *every* project of an environment where amapf-verify is installed.  Importing the model there would
cost that project 0.2–0.4 s (gmpy2, python-flint, numpy), so :func:`register` registers at once only when the model
is loaded already, and otherwise when it is: nobody can call ``st.from_type(Instance)`` without importing
``Instance`` first.  (Hand-written because the standard library has no post-import hook; ``wrapt`` has one but is
not a dependency of this project: a finder on ``sys.meta_path`` that wraps the one module's ``exec_module``.)
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import sys

#: the package that exports Instance: registering needs it, and only it (registered after the whole package has
#: run, since drawing imports the strategies, which import the model)
MODEL = "amapf_verify.model"


def register() -> None:
    """The entry point: register now if the model is loaded, else right after it is first imported."""
    if MODEL in sys.modules:
        register_instance_strategy()
    elif not any(isinstance(f, _AfterModelImport) for f in sys.meta_path):
        sys.meta_path.insert(0, _AfterModelImport())


def register_instance_strategy() -> None:
    """Register ``Instance`` → valid near-bound instances of any family (up to 6 agents, obstacles of any shape).
    A function of the type, not a strategy: hypothesis calls it at ``st.from_type`` time, so the strategies module
    is imported then (registering a strategy, even a deferred one, would evaluate it at once to check it is not
    empty — while the model may still be importing)."""
    from hypothesis import strategies as st

    from .model import Instance

    def resolve(_type):
        from .strategies import instances

        return instances(max_agents=6)

    st.register_type_strategy(Instance, resolve)


class _AfterModelImport(importlib.abc.MetaPathFinder):
    """Finds nothing itself: when :data:`MODEL` is about to be imported it removes itself, finds the module's spec
    the ordinary way and runs :func:`register_instance_strategy` right after the module's code."""

    def find_spec(self, name, path=None, target=None):
        if name != MODEL:
            return None
        sys.meta_path.remove(self)
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is None or spec.loader is None or not hasattr(spec.loader, "exec_module"):
            return spec
        exec_module = spec.loader.exec_module

        def exec_then_register(module):
            exec_module(module)
            register_instance_strategy()

        spec.loader.exec_module = exec_then_register
        return spec
