"""The paper's constants (amapf_verify.model.constants): each exact text is the square root of its exact square,
in every exact kernel, and each double is the nearest one to it (checked against the symbolic kernel)."""

import pytest

from amapf_verify.model import constants as C
from amapf_verify.numbers import get_kernel

NAMES = ["RELAXED_SEPARATION", "ORIGINAL_SEPARATION", "CLEARANCE", "LEMMA2_SHARP_SEPARATION",
         "THEOREM5_FREE_SEPARATION"]


@pytest.mark.parametrize("kernel", ["exact", "symbolic"])
@pytest.mark.parametrize("name", NAMES)
def test_the_text_is_the_square_root_of_the_square(name, kernel):
    K = get_kernel(kernel)
    x = K.num(getattr(C, name))
    assert K.sign(x) > 0 and K.cmp(x * x, K.num(getattr(C, name + "_SQ"))) == 0


@pytest.mark.parametrize("name", NAMES)
def test_the_double_is_the_nearest_one(name):
    import sympy

    nearest = float(sympy.N(sympy.sympify(getattr(C, name)), 40))  # 40 digits, rounded once to a double
    assert getattr(C, name + "_FLOAT") == nearest


def test_the_algorithms_requirements_are_the_papers():
    assert C.SEPARATION == {"original": "4", "relaxed": "2*sqrt(3)", "last-exit": "2*sqrt(2)"}
    assert C.CLEARANCE == "sqrt(5)"
