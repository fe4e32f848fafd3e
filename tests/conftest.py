"""Shared fixtures: one suite, every kernel (CGAL style) — ``kernel`` runs a test once per kernel."""

import os

import pytest
from hypothesis import HealthCheck, settings

from amapf_verify.numbers import KERNEL_NAMES, get_kernel

settings.register_profile("ci", deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture], derandomize=True)
settings.register_profile("dev", deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
settings.load_profile("ci" if os.environ.get("CI") else os.environ.get("HYPOTHESIS_PROFILE", "dev"))


@pytest.fixture(params=KERNEL_NAMES)
def kernel(request):
    """Each kernel in turn: the same test cases instantiated for float, exact and symbolic."""
    return get_kernel(request.param)


@pytest.fixture(params=["exact", "symbolic"])
def exact_kernel(request):
    """Kernels whose every decision must be right."""
    return get_kernel(request.param)


@pytest.fixture
def reference():
    """The ground truth for tests: the symbolic kernel."""
    return get_kernel("symbolic")


@pytest.fixture(scope="session")
def bench_planner():
    """``bench/bench_planner.py`` as a module (it is a script, not a package module): its seeded scenes
    (``SCENES``: warehouse, dense, slanted) are the planner tests' instances at small m."""
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "bench_planner", Path(__file__).resolve().parents[1] / "bench" / "bench_planner.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
