"""The search engine: hypothesis's targeted search and shrinking, spread over processes in *shards*.

A shard is one hypothesis run (its own seed, its share of the examples or the time budget) described by a plain
JSON dict; :func:`search_shard` turns that dict into a JSON result dict and is a pure function of it apart from the
optional example database.  :func:`run_search` makes the shards, hands them to an *executor* — an
:class:`amapf_verify.engines.Engine` (``local``, a process pool, or ``dask.distributed``: a LocalCluster or a
running scheduler; give ``use_database=False`` or a path every worker shares then) — collects the
counterexamples and writes them to the :class:`~.store.CounterexampleStore`.  The shards are fixed by the target
and the seed, not by the engine or the number of workers, so the same seed gives the same answer on every engine.

Inside a shard, every candidate instance is decided by :func:`~.targets.examine`; the verdict's ``margin`` feeds
``hypothesis.target()`` (steering generation towards the bound) and a found counterexample fails the test, so
hypothesis shrinks it to a minimal one (few agents, simple numbers) and saves it in its example database — the
next run replays it first.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import time
import warnings

from ..engines import own_process
from ..jsonio import dumps
from ..model.constants import RELAXED_SEPARATION
from .targets import TARGETS, TargetUnavailable, examine

class CounterexampleFound(Exception):
    """Raised inside the hypothesis test so that hypothesis shrinks the instance."""


class _BudgetSpent(BaseException):
    """Stops a shard when its time is up (a BaseException, so hypothesis does not treat it as a failure)."""


def target_arms(target: str, separation_sq, separation_text: str = RELAXED_SEPARATION, kernel: str = "exact") -> list:
    """The instance strategies ("arms") each target searches — where its counterexamples are most likely.  Each
    shard searches one arm (shard k → arm k mod len(arms)), so every family gets its share of the budget rather
    than what hypothesis's mutator happens to favour in one mixed run:

    * ``collision``, ``cost-bound``: the knife-edge standalone test (any depth, and at the double-rounding scale
      10⁻¹⁵ … 10⁻¹⁸), the Fig. 5 configurations (6(a), 6(b)), small near-bound instances without and with
      obstacles;
    * ``theorem5``: goals next to obstacle corners where paths wrap round, clearance-tight obstacles, the rest;
    * ``decision``: float-representable instances — dyadic grazing goals and packings down to 2⁻⁴⁶, Fig. 5, the
      rest (rounded to doubles, still valid);
    * ``lemma``: the 6(a)/6(b) configurations, grazing goals, the rest.

    With ``kernel="float"`` (the planner's kernel) every arm is rounded to doubles (still valid), so that the
    float planner reads the instance without rounding and a certifier's verdict is about the plan, not about the
    input's rounding."""
    from hypothesis import strategies as st

    from .. import strategies as S

    sq = separation_sq
    fig5 = [S.fig5_instances("6a", sq)] + ([S.fig5_instances("6b", sq)] if sq < 16 else [])
    small = [S.instances(max_agents=5, separation_sq=sq, obstacles=False),
             S.instances(max_agents=5, separation_sq=sq, obstacles=True),
             S.scene_instances(2, 5, sq)]  # obstacles of any shape: convex, L/U/comb, touching, overlapping
    if kernel == "float" and target != "decision":
        return [S.float_representable(a, separation_text)
                for a in target_arms(target, separation_sq, separation_text, "exact")]
    # at separation ≥ 4r a goal within a hair of 2r from the middle of another agent's path is (almost) never in
    # an optimal assignment (exchanging the goals is shorter), so the deep grazing arm would be unsatisfiable
    deep = [S.grazing_instances(sq, min_digits=15)] if sq < 16 else []
    if target in ("collision", "cost-bound"):
        return [S.grazing_instances(sq), *deep, *fig5, *small]
    if target == "theorem5":
        from .cycles import cycle_arms  # cyclic blocking, 2- and 3-cycles, with and without a corner (issue 12)

        return [S.corner_wrap_instances(6, sq), S.corner_wrap_instances(4, sq), S.clearance_instances(2, 6, sq),
                S.scene_instances(3, 6, sq), st.one_of(*small), *cycle_arms(sq)]
    if target == "decision":
        return [S.float_representable(a, separation_text) for a in (
            S.grazing_instances(sq, max_digits=46, min_digits=8, base=2),
            S.hexagonal_packings(2, 12, sq, max_digits=44, min_digits=8, base=2),
            st.one_of(*fig5), st.one_of(*small))]
    if target == "lemma":
        return [*fig5, S.grazing_instances(sq), st.one_of(*small)]
    raise ValueError(f"unknown target {target!r} (choose from {', '.join(TARGETS)})")


def instance_key(instance_json: dict) -> str:
    """A short content hash naming a counterexample (same instance → same name)."""
    return hashlib.sha256(dumps(instance_json).encode()).hexdigest()[:12]


@own_process  # hypothesis draws need the global random state to themselves (see amapf_verify.engines)
def search_shard(spec: dict) -> dict:
    """Run one shard (see the module docstring).  ``spec``: target, options (algorithm, kernel), separation_sq
    (text of a rational), separation (text), arm (index into :func:`target_arms`), seed, max_examples or
    budget_seconds (counted from the shard's start), database (a folder or None).  Progress (examined instances)
    goes to :func:`amapf_verify.engines.task_progress`.

    Returns ``{"examined", "found": [{"instance", "verdict"}], "closest": {"margin", "instance"}}``."""
    from gmpy2 import mpq
    from hypothesis import HealthCheck, Phase, Verbosity, given, settings
    from hypothesis import target as htarget
    from hypothesis.database import DirectoryBasedExampleDatabase
    from hypothesis.errors import Unsatisfiable

    target = spec["target"]
    options = spec.get("options", {})
    arms = target_arms(target, mpq(spec["separation_sq"]), spec.get("separation", RELAXED_SEPARATION),
                       options.get("kernel", "exact"))
    strategy = arms[spec.get("arm", 0) % len(arms)]
    deadline = time.time() + spec["budget_seconds"] if spec.get("budget_seconds") else None
    from ..engines import task_progress

    state = {"examined": 0, "last": None, "closest": None, "unreported": 0, "reported_at": time.time()}
    examples = hashlib.sha256()  # the examined instances in order: what "same seed, same examples" compares

    def report(force=False):
        if state["unreported"] and (force or time.time() - state["reported_at"] > 0.2):
            task_progress(state["unreported"])
            state["unreported"], state["reported_at"] = 0, time.time()

    # one database folder per arm: a saved choice sequence only means the same instance under the same strategy
    db = (DirectoryBasedExampleDatabase(os.path.join(spec["database"], f"arm-{spec.get('arm', 0)}"))
          if spec.get("database") else None)
    max_examples = spec.get("max_examples") or 10 ** 9

    @settings(max_examples=max_examples, database=db, deadline=None, derandomize=False, verbosity=Verbosity.quiet,
              suppress_health_check=list(HealthCheck), report_multiple_bugs=False, print_blob=False,
              phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink])
    @given(strategy)
    def probe(instance):
        if deadline is not None and time.time() > deadline:
            raise _BudgetSpent()
        data = instance.to_json()
        examples.update(instance_key(data).encode())
        verdict = examine(target, data, options)
        state["examined"] += 1
        state["unreported"] += 1
        report()
        margin = verdict["margin"]
        if state["closest"] is None or margin < state["closest"]["margin"]:
            state["closest"] = {"margin": margin, "instance": data, "summary": verdict["summary"]}
        htarget(-margin, label="closeness to a counterexample")
        if verdict["found"]:
            state["last"] = {"instance": data, "verdict": verdict}
            raise CounterexampleFound(verdict["kind"])

    # Reproducible *and* replaying: hypothesis's public @seed also switches the example database off, and
    # derandomize=True forbids one, so the seed is set on the wrapped test the way @seed does it, minus the
    # database override; the database key is fixed per target/arm so that any later run replays the failures.
    # (Private hypothesis attributes, checked by tests/search/test_search.py: determinism and replay.)
    probe._hypothesis_internal_use_seed = int(spec.get("seed", 0))
    probe._hypothesis_internal_database_key = f"amapf-verify search {target} arm {spec.get('arm', 0)}".encode()
    with warnings.catch_warnings(record=True) as caught:  # recorded for the result, and shown as they would be
        warnings.simplefilter("default")
        try:
            probe()
        except CounterexampleFound:
            pass
        except Unsatisfiable:
            pass  # this arm draws no valid instance at this separation: it examined nothing, which the result says
        except _BudgetSpent:
            pass  # time is up: keep the smallest counterexample seen (hypothesis accepts only smaller ones)
    for w in caught:
        warnings.showwarning(w.message, w.category, w.filename, w.lineno)
    report(force=True)
    found = [state["last"]] if state["last"] is not None else []
    return {"examined": state["examined"], "found": found, "closest": state["closest"],
            "examples": examples.hexdigest(), "warnings": [f"{w.category.__name__}: {w.message}" for w in caught]}


def run_search(target: str, *, max_examples: "int | None" = None, budget_seconds: "float | None" = None,
               seed: int = 0, separation: str = RELAXED_SEPARATION, algorithm: str = "relaxed", kernel: str = "exact",
               out: "str | os.PathLike | None" = None, workers: "int | None" = None, shards: "int | None" = None,
               executor=None, progress: "bool | None" = None, use_database: bool = True) -> dict:
    """Hunt counterexamples for ``target`` (one of :data:`TARGETS`) near the bounds.

    Stops after ``max_examples`` candidates or ``budget_seconds``, split over ``shards`` (default: one per arm of
    :func:`target_arms`) run on ``workers`` processes (default: every core).  ``separation``: the pairwise bound
    the instances are generated at (exact text, e.g. ``2*sqrt(3)``, ``3.3``, ``4``; below the algorithm's
    requirement the planner is run anyway).  ``out``: folder for the counterexample store and the example
    database.  ``executor``: see the module docstring (the Dask seam).  Returns the result dict printed by
    ``search --json``:
    ``{"target", "examined", "seconds", "counterexamples": [...], ...}``."""
    from ..model.validation import parse_bound
    from .store import CounterexampleStore

    if target not in TARGETS:
        raise ValueError(f"unknown target {target!r} (choose from {', '.join(TARGETS)})")
    if (max_examples is None) == (budget_seconds is None):
        raise ValueError("give exactly one of max_examples and budget_seconds")
    if target == "lemma":
        try:
            import proofs.per_run  # noqa: F401  (the lemma target's checker, issue 5)
        except ImportError as exc:
            raise TargetUnavailable("the lemma target needs proofs.per_run.check_trace (issue 5), which is not "
                                    f"available: {exc}") from None
    sep_text, sep_sq_text = parse_bound(separation, "separation")
    from ..numbers import get_kernel

    sep_sq = get_kernel("exact").num(sep_sq_text)
    if not get_kernel("exact").is_rational(sep_sq):
        raise ValueError(f"the separation's square must be rational, got ({sep_text})² = {sep_sq_text}")
    if workers is None and hasattr(executor, "describe"):  # a cluster's width, not this machine's, shares the budget
        workers = executor.describe().get("workers")
    workers = workers or os.cpu_count() or 1
    n_arms = len(target_arms(target, sep_sq, sep_text, kernel))
    shards = shards or n_arms  # fixed by the target, not the machine: the same seed gives the same result anywhere
    if budget_seconds is not None:
        # the shards share the workers: each gets its slice of workers × budget
        rounds = -(-shards // min(workers, shards))
        per_shard, shard_budget = [None] * shards, float(budget_seconds) / rounds
    else:
        per_shard = [max_examples // shards + (1 if k < max_examples % shards else 0) for k in range(shards)]
        shard_budget = None
    store = CounterexampleStore(out) if out is not None else None
    # one example database per target and separation: replays go to the search that found them
    database = str(store.database_dir(target, sep_sq_text)) if (store is not None and use_database) else None
    if progress is None:  # a bar on a terminal, a line every few seconds in a log (amapf_verify.progress)
        progress = True
    t0 = time.perf_counter()
    specs = [{"target": target, "options": {"algorithm": algorithm, "kernel": kernel},
              "separation_sq": str(sep_sq), "separation": sep_text, "arm": k % n_arms, "seed": seed * 1000 + k,
              "max_examples": per_shard[k], "budget_seconds": shard_budget, "database": database}
             for k in range(shards) if per_shard[k] is None or per_shard[k] > 0]
    results = _execute(specs, executor, workers, progress, total=max_examples, budget=budget_seconds)
    seconds = time.perf_counter() - t0

    found = {}
    for res in results:
        for item in res["found"]:
            found.setdefault(instance_key(item["instance"]), item)
    counterexamples = []
    for key in sorted(found):
        item = found[key]
        entry = {"id": key, "kind": item["verdict"]["kind"], "summary": item["verdict"]["summary"],
                 "m": len(item["instance"]["starts"]), "instance": item["instance"]}
        if store is not None:
            entry["files"] = store.save(target, key, item["instance"], item["verdict"])
        counterexamples.append(entry)
    closest = [r["closest"] for r in results if r.get("closest")]
    closest = min(closest, key=lambda c: (c["margin"], dumps(c["instance"]))) if closest else None
    examined = sum(r["examined"] for r in results)
    verdict = (f"{len(counterexamples)} counterexample(s) found among {examined} examined instances"
               if counterexamples else f"no counterexample among {examined} examined instances")
    return {"target": target, "examined": examined, "seconds": round(seconds, 3), "counterexamples": counterexamples,
            "verdict": verdict, "seed": seed, "separation": sep_text, "algorithm": algorithm, "kernel": kernel,
            "shards": len(specs), "closest_margin": None if closest is None else closest["margin"],
            "closest_instance": None if closest is None else closest["instance"]}


def _execute(specs, executor, workers, progress, total, budget):
    """Run the shards on the executor (an :class:`~amapf_verify.engines.Engine`; by default this process for
    one worker or one shard, else a local process pool), with a progress bar on a terminal.  The results come
    back in shard order whatever order they finish in."""
    from ..engines import Engine

    own = executor is None
    engine = executor if not own else Engine("local" if workers <= 1 or len(specs) == 1 else "processes",
                                             workers=min(workers, len(specs)))
    if not isinstance(engine, Engine):
        raise TypeError("executor must be an amapf_verify.engines.Engine (JSON in, JSON out)")
    bar = None
    if progress:
        from ..progress import bar as progress_bar

        bar = progress_bar(total=total, unit="inst", desc="search",
                           postfix=None if budget is None else {"budget": f"{budget:g}s"})
    results = {}
    try:
        if own:
            engine.__enter__()
        payloads = {f"shard-{k:03d}": spec for k, spec in enumerate(specs)}
        for outcome in engine.map("amapf_verify.search.engine:search_shard", payloads,
                                  progress=None if bar is None else bar.update):
            if not outcome.ok:  # reported, never dropped: a shard that could not run is an error of the run
                raise RuntimeError(f"search {outcome.key} failed on {engine.name}: {outcome.error}")
            results[outcome.key] = outcome.result
    finally:
        if bar is not None:
            bar.close()
        if own:
            engine.close()
    return [results[k] for k in sorted(results)]


def result_json(result: dict) -> str:
    """The ``--json`` text: the result with the counterexample instances referenced by file (when stored)."""
    out = {k: v for k, v in result.items() if k != "closest_instance"}
    out["counterexamples"] = [{k: v for k, v in c.items() if k != "instance" or "files" not in c}
                              for c in result["counterexamples"]]
    return json.dumps(out, indent=1, ensure_ascii=False, allow_nan=False)
