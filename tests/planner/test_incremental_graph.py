"""The tangent graph updated after filled goals (kept candidates, the edge R-tree, kept arc verdicts) equals the
graph built from scratch for the same F, on random sequences of filled goals, in the exact kernel.  Ground truth:
a build with fresh candidates and no kept verdicts."""


import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from amapf_verify.numbers import get_kernel
from planner.freespace import FreeSpace
from planner.geodesics import SegmentCandidates, TangentGraph




def edge_table(g):
    """{(tail key, head key, kind): length} of the graph's edges, by identities that survive rebuilds."""
    u, v, w, kind = g.edges
    return {(g.node_key(a), g.node_key(b), int(k)): float(x) for a, b, x, k in zip(u, v, w, kind)}


def assert_same_graph(updated, scratch):
    a, b = edge_table(updated), edge_table(scratch)
    assert a.keys() == b.keys(), (sorted(set(a) - set(b))[:3], sorted(set(b) - set(a))[:3])
    assert all(a[k] == pytest.approx(b[k], rel=1e-12, abs=1e-12) for k in a)
    assert updated.N == scratch.N


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**31 - 1), st.sampled_from(["dense", "warehouse"]))
def test_updated_graph_equals_a_build_from_scratch(bench_planner, seed, scene):
    inst = bench_planner.SCENES[scene](16, seed % 7 + 1)
    rng = np.random.default_rng(seed)
    fs = FreeSpace(get_kernel("exact"), inst)
    starts, goals = list(range(inst.m)), list(range(inst.m))
    cand = SegmentCandidates(fs)
    TangentGraph(fs, starts, goals, candidates=cand)
    retested = 0
    for _ in range(int(rng.integers(2, 5))):
        for _ in range(int(rng.integers(1, 4))):  # one or more moves between two graphs, as in the planner
            s = starts.pop(int(rng.integers(len(starts))))
            g = goals.pop(int(rng.integers(len(goals))))
            fs.fill(g)
        updated = TangentGraph(fs, starts, goals, candidates=cand)
        retested += cand.last_retested
        scratch_fs = FreeSpace(get_kernel("exact"), inst)
        for g in fs.filled:
            scratch_fs.fill(g)
        assert_same_graph(updated, TangentGraph(scratch_fs, starts, goals))
        total = len(cand.tangent["id"]) + len(cand.bitangent["id"]) + len(cand.direct["id"])
        assert cand.last_retested <= total
    assert s is not None


def test_an_update_measures_only_the_edges_near_the_new_disc(bench_planner):
    inst = bench_planner.SCENES["dense"](40, 1)
    fs = FreeSpace(get_kernel("exact"), inst)
    starts, goals = list(range(inst.m)), list(range(inst.m))
    cand = SegmentCandidates(fs)
    TangentGraph(fs, starts, goals, candidates=cand)
    total = len(cand.tangent["id"]) + len(cand.bitangent["id"]) + len(cand.direct["id"])
    starts.remove(0)
    goals.remove(0)
    fs.fill(0)
    g = TangentGraph(fs, starts, goals, candidates=cand)
    assert 0 < cand.last_retested < total / 4
    # most elementary arcs keep their verdicts
    assert g.arcs_tested < len(cand.arc_keys) / 2


def test_the_new_discs_retested_in_blocks_give_the_same_graph(bench_planner, monkeypatch):
    """A rebuild re-tests the kept edges against the new discs in blocks of ``NEAR_BLOCK`` discs (memory): blocks of
    one disc give the graph and the re-test count of one block."""
    import planner.geodesics as GD

    inst = bench_planner.SCENES["dense"](24, 2)

    def after_fills(block):
        monkeypatch.setattr(GD, "NEAR_BLOCK", block)
        fs = FreeSpace(get_kernel("exact"), inst)
        starts, goals = list(range(inst.m)), list(range(inst.m))
        cand = SegmentCandidates(fs)
        TangentGraph(fs, starts, goals, candidates=cand)
        for g in (3, 7, 11, 15, 19):
            starts.remove(g)
            goals.remove(g)
            fs.fill(g)
        return TangentGraph(fs, starts, goals, candidates=cand), cand.last_retested

    (one, n_one), (blocks, n_blocks) = after_fills(256), after_fills(1)
    assert n_one > 0 and n_blocks == n_one
    assert_same_graph(blocks, one)
