"""The strategies' documentation runs: every public strategy's docstring example (doctest), ``st.from_type``,
and the example of docs/search.md under exactly the settings it states."""

import doctest
import inspect
import re
from pathlib import Path

import pytest
from hypothesis import settings
from hypothesis import strategies as st

from amapf_verify import strategies as S
from amapf_verify.model import Instance, validate

DOCS = Path(__file__).resolve().parents[2] / "docs" / "search.md"
HELPERS = {"sqrt_upper", "sqrt_lower", "unit_vector", "as_doubles"}  # exact helpers, not strategies
PUBLIC_STRATEGIES = [n for n in S.__all__ if callable(getattr(S, n)) and not inspect.isclass(getattr(S, n))]


@pytest.mark.parametrize("name", PUBLIC_STRATEGIES)
def test_every_public_strategy_has_a_running_example(name):
    fn = getattr(S, name)
    doc = inspect.getdoc(fn) or ""
    assert "Example::" in doc and (name in HELPERS or ">>> check()" in doc), f"{name} has no docstring example"
    module = inspect.getmodule(fn)  # the module that defines it (the package re-exports it)
    test = doctest.DocTestParser().get_doctest(doc, {**vars(S), **vars(module)}, name, module.__file__, 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    assert runner.failures == 0 and runner.tries > 0


def test_from_type_gives_valid_instances():
    from hypothesis import given

    @settings(max_examples=10, deadline=None)
    @given(st.from_type(Instance))
    def check(inst):
        assert isinstance(inst, Instance) and inst.m >= 1 and validate(inst).valid

    check()


@pytest.mark.slow
def test_search_docs_example_passes_with_its_stated_settings():
    text = DOCS.read_text(encoding="utf-8")
    block = re.search(r"## The strategies.*?```python\n(.*?)```", text, re.S).group(1)
    namespace: dict = {}
    previous = getattr(settings, "_current_profile", None) or "dev"
    settings.load_profile("default")  # hypothesis's own defaults, not this suite's profile
    try:
        exec(compile(block, str(DOCS), "exec"), namespace)
        for name in ("test_planner_is_safe", "test_validator"):
            namespace[name]()
    finally:
        settings.load_profile(previous)


@pytest.mark.parametrize("code", ["from amapf_verify import strategies",  # before hypothesis: no import cycle
                                  "import hypothesis\nfrom amapf_verify import strategies",
                                  # the entry point alone makes from_type work
                                  "from hypothesis import given, settings, strategies as st\n"
                                  "from amapf_verify.model import Instance\n"
                                  "assert isinstance(st.from_type(Instance).example(), Instance)"])
def test_imports_in_a_fresh_interpreter(code):
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-W", "ignore", "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
