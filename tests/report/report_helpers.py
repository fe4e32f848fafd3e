"""Hand-made inputs for the report tests: a small instance with one obstacle and a plan whose paths are exact
(lines and one arc), plus a trace-shaped branch list.  Ground truth is written by hand from the geometry."""

from amapf_verify.model import Arc, Instance, Line, Move, Path, Plan
from gmpy2 import mpq


def small_instance() -> Instance:
    return Instance.from_json({"name": "two agents", "radius": 1,
                               "obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],
                               "starts": [[0, 0], [10, 0]], "goals": [[0, 10], [10, 10]]})


def small_plan() -> Plan:
    """Agent 0 goes straight up (step 5); agent 1 goes up with a half-turn arc round (10, 5) (marked 6a)."""
    m0 = Move(0, 0, Path((mpq(0), mpq(0)), [Line((mpq(0), mpq(10)))]), info={"branch": "5"})
    m1 = Move(1, 1, Path((mpq(10), mpq(0)), [Line((mpq(10), mpq(3))),
                                             Arc((mpq(10), mpq(5)), (mpq(10), mpq(7)), True),
                                             Line((mpq(10), mpq(10)))]), info={"branch": "6a"})
    return Plan(moves=[m0, m1], radius=1, algorithm="relaxed", kernel="exact")


def report_model(**over) -> dict:
    """A report model as the pipeline writes it, for one certified instance (values chosen by hand)."""
    inst = {"name": "two agents", "m": 2, "obstacles": 1, "radius": {"exact": "1", "float": 1.0}, "bounds": False,
            "validation": {"status": "ok", "valid": True, "violations": [], "seconds": 0.01},
            "plans": {"exact": {"status": "ok", "solved": True, "kernel": "exact", "algorithm": "relaxed",
                                "steps": {"5": 1, "6a": 1, "6b": 0}, "cost": {"exact": "20", "float": 20.0},
                                "lower_bound": {"exact": "20", "float": 20.0},
                                "excess": {"exact": "0", "float": 0.0}, "bound": {"exact": "8", "float": 8.0},
                                "within_bound": True, "seconds": 0.2}},
            "certificate": {"status": "certified", "certified": True, "violations": 0,
                            "min_agent_gap": {"exact": "8", "float": 8.0},
                            "min_clearance": {"exact": "3", "float": 3.0}, "seconds": 0.1},
            "recheck": {"status": "ok", "agrees": True, "iterations": 2, "disagreements": 0, "seconds": 0.1},
            "kernel_disagreements": 0,
            "lemma_checks": {"status": "ok", "checked": 2, "failed": 0,
                             "by_lemma": {"lemma1": {"checked": 1, "failed": 0}, "lemma2": {"checked": 1, "failed": 0}},
                             "seconds": 0.1},
            "certified": True}
    inst.update(over.pop("instance", {}))
    report = {"format": "amapf-verify-report/1", "title": "test", "certified": True,
              "suite": {"source": "given", "status": "ok", "instances": ["two agents"]}, "instances": [inst],
              "lemmas": [{"lemma": lm, "status": "certified", "method": "exact branch-and-bound", "seconds": 1.5}
                         for lm in ("lemma1", "lemma2", "lemma4", "lemma5", "last-exit")],
              "search": {"status": "ok", "target": "collision", "seed": 0, "max_examples": 10, "examined": 10,
                         "found": 0, "counterexamples": [], "seconds": 2.0},
              "versions": {"python": "3"}}
    report.update(over)
    return report
