"""Filled-goal wraps (issue 18 item 4): the ``wrap-tiles`` generator family, its motifs, and the sweep's wrap
columns (``filled_goal_wraps``)."""

from itertools import combinations

import pytest
from gmpy2 import mpq

import planner
from amapf_verify import strategies as S
from amapf_verify.certify import certify
from amapf_verify.cli import main
from amapf_verify.model import Instance
from amapf_verify.model.plan import Arc, Line, Move, Path, Plan
from amapf_verify.model.validation import validate
from amapf_verify.numbers import get_kernel
from amapf_verify.sweep.generate import (MARGIN_DIGITS, WRAP_CORNER_MOTIFS, WRAP_MOTIFS, mixed_polygon,
                                         wrap_tiles_instance)
from amapf_verify.sweep.run import filled_goal_wraps
from amapf_verify.sweep.tasks import generated_tasks


def _sq(p, q):
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


@pytest.mark.parametrize("obstacles", [0, 3])
def test_wrap_tiles_sit_at_2_sqrt_2_withmixed_polygons(obstacles):
    """Closest pair at 2√2 to within 10⁻⁶ (plain rationals), the exact validator accepts 2√2 / √5 and refuses
    2√3; with obstacles, polygons of the asked number (triangles, rotated squares, L shapes)."""
    inst = wrap_tiles_instance(17, "2sqrt2", "sqrt5", obstacles, seed=4)
    pts = list(inst.starts) + list(inst.goals)
    closest = min(_sq(p, q) for p, q in combinations(pts, 2))
    assert 8 <= closest <= (mpq(8) ** 0.5 + mpq(1, 10 ** MARGIN_DIGITS)) ** 2 + mpq(1, 10 ** 9)
    assert inst.m == 17 and len(inst.obstacles) == obstacles
    assert validate(inst, separation="2*sqrt(2)", clearance="sqrt(5)", kernel="exact").valid
    assert not validate(inst, separation="2*sqrt(3)", clearance="sqrt(5)", kernel="exact").valid
    assert wrap_tiles_instance(17, "2sqrt2", "sqrt5", obstacles, seed=4).to_json() == inst.to_json()
    assert wrap_tiles_instance(17, "2sqrt2", "sqrt5", obstacles, seed=5).to_json() != inst.to_json()


def _motif_instance(motif):
    a, c = S._hex_spacing(mpq(8), mpq(1), MARGIN_DIGITS, 0)
    site = lambda i, k: (i * a + (a / 2 if k % 2 else 0), k * c)  # noqa: E731
    polys = [mixed_polygon(motif[2][0], site(*motif[2][1]), motif[2][2])] if len(motif) > 2 else []
    return Instance(starts=[site(*q) for q in motif[0]], goals=[site(*q) for q in motif[1]], obstacles=polys,
                    radius=mpq(1), name="motif")


def _wraps_by_geometry(K, inst, plan) -> int:
    """Moves with an arc centred on an earlier move's goal whose first point is at distance 2r from it (exact)."""
    filled, n = [], 0
    for mv in plan.moves:
        cur, hit = mv.path.start, False
        for pc in mv.path.pieces:
            if isinstance(pc, Arc):
                for g in filled:
                    gx, gy = K.num(inst.goals[g][0]), K.num(inst.goals[g][1])
                    if K.sign(K.num(pc.center[0]) - gx) == 0 and K.sign(K.num(pc.center[1]) - gy) == 0:
                        hit |= K.sign((K.num(cur[0]) - gx) ** 2 + (K.num(cur[1]) - gy) ** 2 - 4) == 0
            cur = pc.to
        n += hit
        filled.append(mv.goal)
    return n


@pytest.mark.parametrize("k", range(len(WRAP_MOTIFS)))
def test_every_wrap_motif_alone_turns_round_a_filled_goal(k):
    K = get_kernel("exact")
    inst = _motif_instance(WRAP_MOTIFS[k])
    res = planner.plan(inst, "last-exit", "exact", progress=False)
    assert res.solved and res.steps["6a"] + res.steps["6b"] >= 1
    assert _wraps_by_geometry(K, inst, res.plan) >= 1
    assert certify(inst, res.plan, kernel="exact").certified


@pytest.mark.parametrize("k", range(len(WRAP_CORNER_MOTIFS)))
def test_every_corner_motif_alone_turns_round_a_filled_goal_and_a_polygon_corner(k):
    K = get_kernel("exact")
    inst = _motif_instance(WRAP_CORNER_MOTIFS[k])
    assert validate(inst, separation="2*sqrt(2)", clearance="sqrt(5)", kernel="exact").valid
    res = planner.plan(inst, "last-exit", "exact", progress=False)
    assert res.solved and _wraps_by_geometry(K, inst, res.plan) >= 1
    corner = [pc for mv in res.plan.moves for pc in mv.path.pieces if isinstance(pc, Arc) and any(
        K.sign(K.num(pc.center[0]) - K.num(v[0])) == 0 and K.sign(K.num(pc.center[1]) - K.num(v[1])) == 0
        for v in inst.obstacles[0])]
    assert corner
    assert certify(inst, res.plan, kernel="exact").certified


def test_filled_goal_wraps_counts_arcs_of_radius_2r_round_filled_goals_only():
    """A hand-made plan: agent 0 fills g0 = (0, 0); agent 1 turns round g0 at radius 2 (counted), round g0 at
    radius 1 (not: an obstacle corner's radius) and round g1 before g1 is filled (not)."""
    inst = Instance(starts=[(mpq(0), mpq(-6)), (mpq(-6), mpq(2))], goals=[(mpq(0), mpq(0)), (mpq(10), mpq(0))],
                    obstacles=[], radius=mpq(1), name="hand")
    m0 = Move(0, 0, Path((mpq(0), mpq(-6)), [Line((mpq(0), mpq(0)))]))
    m1 = Move(1, 1, Path((mpq(-6), mpq(2)), [Line((mpq(0), mpq(2))), Arc((mpq(0), mpq(0)), (mpq(2), mpq(0)), False),
                                             Line((mpq(1), mpq(0))), Arc((mpq(0), mpq(0)), (mpq(0), mpq(-1)), False),
                                             Line((mpq(8), mpq(0))), Arc((mpq(10), mpq(0)), (mpq(12), mpq(0)), True),
                                             Line((mpq(10), mpq(0)))]))
    plan = Plan([m0, m1])
    assert filled_goal_wraps(inst, plan, ["5", "6b"]) == {"filled_goal_arcs": 1, "wrapping_moves": 1,
                                                         "wrapping_moves_6": 1, "wrapping_moves_6b": 1,
                                                         "corner_arcs": 1}
    assert filled_goal_wraps(inst, Plan([m1, m0]))["filled_goal_arcs"] == 0  # g0 not yet filled


def test_wrap_tiles_tasks_name_their_family_and_hex_ids_stay():
    hex_tasks = generated_tasks([4], ["2sqrt3"], ["sqrt5"], [0], 1, "relaxed", "exact", False)
    assert hex_tasks[0]["id"].startswith("gen-m4-") and "family" not in hex_tasks[0]["params"]
    tiles = generated_tasks([4], ["2sqrt2"], ["sqrt5"], [0], 1, "last-exit", "exact", False, family="wrap-tiles")
    assert tiles[0]["id"].startswith("gen-wrap-tiles-m4-") and tiles[0]["params"]["family"] == "wrap-tiles"


def test_the_command_offers_every_generator_family():
    import argparse

    from amapf_verify.commands.sweep import add_arguments
    from amapf_verify.sweep.generate import FAMILIES

    parser = argparse.ArgumentParser()
    add_arguments(parser)
    family = next(a for a in parser._actions if a.dest == "family")
    assert tuple(family.choices) == FAMILIES


def test_the_step6_motif_tiles_wrap_in_their_step6_moves():
    from amapf_verify.sweep.generate import family_instance

    inst = family_instance("wrap-tiles-6", 10, "2sqrt2", "sqrt5", 2, seed=1)
    res = planner.plan(inst, "last-exit", "exact", progress=False)
    counts = filled_goal_wraps(inst, res.plan, [mv.info["branch"] for mv in res.plan.moves])
    assert counts["wrapping_moves_6"] >= 1 and len(inst.obstacles) >= 1
    assert _wraps_by_geometry(get_kernel("exact"), inst, res.plan) == counts["wrapping_moves"]
    assert certify(inst, res.plan, kernel="exact").certified


def test_family_without_generate_is_bad_input(tmp_path, capsys):
    folder = tmp_path / "in"
    folder.mkdir()
    code = main(["sweep", "--instances", str(folder), "--family", "wrap-tiles", "--out", str(tmp_path / "o")])
    assert code == 2 and "--family" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
