"""Same input, same plan on every CPU: the plan JSON does not depend on numpy's SIMD dispatch (docs/planner.md,
"Reproducible across CPUs").  numpy runs AVX-512 kernels (SVML) for arctan2, arccos, exp, log, … when the CPU has
them, and they differ from the C library's in the last bits; ``NPY_DISABLE_CPU_FEATURES`` makes a second process take
the path of a CPU without AVX-512.  On a CPU without AVX-512 both processes run the same kernels and the test cannot
tell: skipped.  The instances: mixed_shapes (exact; before the fix 5/1/0 steps with AVX-512, 4/2/0 without) and the
bench's dense scene at m = 60 (float; before the fix steps 5/6a 54/6 with AVX-512, 55/5 without)."""

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest
from numpy._core._multiarray_umath import __cpu_features__

ROOT = Path(__file__).resolve().parents[2]
# the feature groups numpy 2 dispatches its AVX-512 kernels on (X86_V4 = AVX512_SKX, and the newer ones above it)
NO_AVX512 = "X86_V4 AVX512_ICL"

pytestmark = pytest.mark.skipif(not __cpu_features__.get("AVX512_SKX"),
                                reason="this CPU has no AVX-512: both processes would run the same numpy kernels")

PLAN = """
import hashlib, sys
sys.path.insert(0, {bench!r})
from numpy._core._multiarray_umath import __cpu_features__
assert __cpu_features__["AVX512_SKX"] == {native!r}, "NPY_DISABLE_CPU_FEATURES not taken"
import planner
from amapf_verify.jsonio import dumps
from amapf_verify.model import embedded, plan_output_json
if {name!r} == "dense":
    import bench_planner
    inst = bench_planner.dense_instance(60, 1)
else:
    inst = embedded.load({name!r})
res = planner.plan(inst, "relaxed", {kernel!r}, trace=False, progress=False)
assert res.plan is not None
print(hashlib.sha256(dumps(plan_output_json(res.plan, inst)).encode()).hexdigest())
"""


def _plan_sha256(name, kernel, native):
    env = {k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"}
    if not native:
        env["NPY_DISABLE_CPU_FEATURES"] = NO_AVX512
    code = PLAN.format(bench=str(ROOT / "bench"), native=native, name=name, kernel=kernel)
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout.split()[-1]


@pytest.mark.parametrize("name, kernel", [("mixed_shapes", "exact"), ("dense", "float")])
def test_plan_json_independent_of_avx512(name, kernel):
    assert _plan_sha256(name, kernel, True) == _plan_sha256(name, kernel, False)
