"""One execution seam, three engines: ``local`` (this process), ``processes`` (a local process pool, default on
every core) and ``dask`` (``dask.distributed``: a running scheduler given by address, or a ``LocalCluster``
started and stopped for the run).

A *task* is a function named by text (``"package.module:function"``, imported on the worker) applied to a JSON
payload; its result comes back as JSON text.  Nothing else crosses the wire — no pickled objects that a worker of
another version would misread — and every result carries the worker's amapf-verify version, which is checked.
Payloads must be plain JSON whose exact numbers are strings or integers (``Instance.to_json()`` is): they are
decoded with the standard decoder on the worker.

Failures are never dropped:

* an exception the task raises is retried by the engine (``retries``; Dask's own ``retries=`` on ``submit``) and,
  once retries are spent, comes back as a :class:`TaskOutcome` with ``error`` set;
* a worker that dies or is lost while running a task: Dask reschedules the task elsewhere (the scheduler's
  ``allowed-failures``, default 3, then ``KilledWorker``); the process pool is rebuilt and the tasks that were in
  flight are resubmitted (``retries`` times).  Either way the retry is counted in :attr:`Engine.incidents`.

Tasks may report progress with :func:`task_progress` (a count of units done): it reaches the caller's
``progress`` callback from every engine (in process; a manager queue from the pool; Dask's event topics).

Large read-only numeric arrays a run's tasks all need (the planner's graph) are shipped once, not per task:
:meth:`Engine.share` puts them in shared memory (``processes``: one ``multiprocessing.shared_memory`` segment the
pool's workers map, zero-copy), scatters them to every worker (``dask``: ``client.scatter(broadcast=True)``, raw
bytes and their dtype and shape — still no pickled objects) or keeps them (``local``); ``map(..., shared=handle)``
then calls the task as ``function(payload, arrays)`` with read-only numpy arrays; :meth:`Engine.unshare` frees
them.  The process pool is kept from one ``map`` to the next (a run maps many small batches) and rebuilt only when a
worker dies.

A task function marked with :func:`own_process` runs, on a Dask worker, in a child process of its own (its
progress relayed over a pipe).  A Dask worker is a threaded process: its event loop uses the global ``random``
module while a task runs (``dask.sizeof`` samples lists with ``random.sample`` for every message it sends;
comm retries jitter with ``random.random``).  Hypothesis seeds and watches that global state around each draw,
so a search shard drawing in a worker thread sees it advanced mid-draw — it warns "Do not use the random module
inside strategies", and shrinking and replay lose their determinism.  The process pool's workers run one task
in one thread, so they need no such isolation.
"""

from __future__ import annotations

import contextlib
import importlib
import json
import os
import queue as queue_mod
import socket
import subprocess
import sys
import threading
import time
import uuid
from dataclasses import dataclass, field

from . import __version__

ENGINES = ("local", "processes", "dask")
#: default retries of a task whose attempt raised or whose worker was lost
DEFAULT_RETRIES = 2
#: the Dask event topics tasks write to
PROGRESS_TOPIC = "amapf-verify-progress"
ATTEMPT_TOPIC = "amapf-verify-failed-attempt"


class EngineError(RuntimeError):
    """The engine could not start (no dask installed, no scheduler at the address, a version mismatch)."""


@dataclass
class TaskOutcome:
    """What came back for one task: its ``result`` (parsed JSON) or an ``error`` (after every retry)."""

    key: str
    result: object = None
    error: "str | None" = None
    worker: "str | None" = None

    @property
    def ok(self) -> bool:
        return self.error is None


@dataclass
class Incidents:
    """Retries and failures seen during a run (reported, never silently dropped)."""

    lost_workers: list = field(default_factory=list)  # [{"worker", "tasks": [keys]}]
    failed_attempts: list = field(default_factory=list)  # [{"key", "error"}] attempts that raised, then retried
    failed_tasks: list = field(default_factory=list)  # [{"key", "error"}] no retry left

    def to_json(self) -> dict:
        rescheduled = sorted({k for w in self.lost_workers for k in w["tasks"]})
        return {"lost_workers": len(self.lost_workers), "tasks_rescheduled_after_lost_worker": rescheduled,
                "failed_attempts": self.failed_attempts, "failed_tasks": self.failed_tasks}

    def summary(self) -> str:
        j = self.to_json()
        return (f"{j['lost_workers']} lost worker(s), {len(j['tasks_rescheduled_after_lost_worker'])} task(s) "
                f"rescheduled, {len(self.failed_attempts)} failed attempt(s) retried, "
                f"{len(self.failed_tasks)} task(s) failed for good")


# ----- the worker side --------------------------------------------------------------------------------------------
_progress_sink = threading.local()


def own_process(function):
    """Mark a task function to run in a process of its own on a Dask worker (see the module docstring)."""
    function.needs_own_process = True
    return function


#: this worker's mapped shared-memory segments: handle id → (segment, {name: array}); the newest few only
_SHARED_SEGMENTS: dict = {}
_SHARED_KEEP = 2


def shared_arrays(handle) -> dict:
    """The arrays of a :meth:`Engine.share` handle, on whichever side this runs (read-only numpy arrays)."""
    import numpy as np

    kind = handle["kind"]
    if kind == "local":
        return handle["arrays"]
    if kind == "dask":  # the scattered bytes, held by the worker's data store: views, no copy
        return {name: _frombuffer(np, handle["blobs"][name], meta) for name, meta in handle["meta"].items()}
    hit = _SHARED_SEGMENTS.get(handle["id"])
    if hit is None:
        from multiprocessing import shared_memory

        segment = shared_memory.SharedMemory(name=handle["segment"])
        arrays = {name: _frombuffer(np, segment.buf, meta) for name, meta in handle["meta"].items()}
        while len(_SHARED_SEGMENTS) >= _SHARED_KEEP:  # an older version: unmapped when its last view goes
            old_id = next(iter(_SHARED_SEGMENTS))
            old_segment, _ = _SHARED_SEGMENTS.pop(old_id)
            with contextlib.suppress(BufferError):
                old_segment.close()
        hit = _SHARED_SEGMENTS[handle["id"]] = (segment, arrays)
    return hit[1]


def _frombuffer(np, buffer, meta):
    dtype, shape, offset = meta
    count = int(np.prod(shape)) if shape else 1
    arr = np.frombuffer(buffer, dtype=np.dtype(dtype), count=count, offset=offset).reshape(shape)
    arr.flags.writeable = False
    return arr


def _call(function: str, payload: str, shared):
    fn = resolve(function)
    args = (json.loads(payload),) if shared is None else (json.loads(payload), shared_arrays(shared))
    return fn, args


def task_progress(n: int = 1) -> None:
    """Report ``n`` more units of work done from inside a task (no-op when nobody listens)."""
    sink = getattr(_progress_sink, "sink", None)
    if sink is not None and n:
        sink(n)


def resolve(function: str):
    """``"package.module:function"`` → the function (imported here, on the worker)."""
    module, sep, name = function.partition(":")
    if not sep or not module or not name:
        raise ValueError(f"a task function is named 'package.module:function', got {function!r}")
    return getattr(importlib.import_module(module), name)


def run_task(function: str, key: str, payload: str, channel=None, shared=None) -> str:
    """Run one task on a worker: JSON text in, JSON text out (``{"version", "worker", "result"}``).

    ``channel``: where :func:`task_progress` goes — a queue (the process pool), ``"dask"`` (the worker's event
    log) or None.  ``shared``: a :meth:`Engine.share` handle (the task is then called with the arrays too).  An
    attempt that raises is logged on Dask (so the retry is reported) and re-raised."""
    worker = f"{socket.gethostname()}:{os.getpid()}"
    dask_worker = None
    if channel == "dask":
        from distributed import get_worker

        dask_worker = get_worker()
        worker = dask_worker.address
        _progress_sink.sink = lambda n: dask_worker.log_event(PROGRESS_TOPIC, {"key": key, "n": n})
    elif channel is not None:
        _progress_sink.sink = channel.put
    else:
        _progress_sink.sink = None
    try:
        fn = resolve(function)
        if dask_worker is not None and getattr(fn, "needs_own_process", False):
            if shared is not None:
                raise ValueError(f"{function}: a task in a process of its own cannot take shared arrays")
            result = _run_in_child(function, payload, _progress_sink.sink)
        else:
            fn, args = _call(function, payload, shared)
            result = fn(*args)
        return json.dumps({"version": __version__, "worker": worker, "result": result}, allow_nan=False)
    except BaseException as exc:
        if dask_worker is not None:
            dask_worker.log_event(ATTEMPT_TOPIC, {"key": key, "error": _describe(exc)})
        raise
    finally:
        _progress_sink.sink = None


#: the child's protocol on its standard output: one line per message
_CHILD_PROGRESS, _CHILD_RESULT = "amapf-verify-progress ", "amapf-verify-result "


def _run_in_child(function: str, payload: str, sink) -> object:
    """Run a task in a fresh interpreter (``subprocess``, not ``multiprocessing``: a Dask worker is a daemonic
    process, which may not have multiprocessing children).  The payload goes in on stdin; progress and the result
    come back as lines on stdout; the child's stderr (its warnings, a traceback) is passed on to this worker's."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))  # what this worker imports
    proc = subprocess.Popen([sys.executable, "-c", "from amapf_verify.engines import _child_main; _child_main()",
                             function], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, encoding="utf-8", env=env)
    errors: list = []

    def relay_stderr():
        for line in proc.stderr:
            errors.append(line)
            sys.stderr.write(line)

    relay = threading.Thread(target=relay_stderr, daemon=True)
    relay.start()
    proc.stdin.write(payload)
    proc.stdin.close()
    result, have_result = None, False
    for line in proc.stdout:
        if line.startswith(_CHILD_PROGRESS):
            if sink is not None:
                sink(int(line[len(_CHILD_PROGRESS):]))
        elif line.startswith(_CHILD_RESULT):
            result, have_result = json.loads(line[len(_CHILD_RESULT):]), True
    code = proc.wait()
    relay.join()
    if code != 0 or not have_result:
        last = next((ln.strip() for ln in reversed(errors) if ln.strip()), f"exit status {code}")
        raise RuntimeError(f"the task's own process failed: {last}")
    return result


def _child_main() -> None:
    """The child of :func:`_run_in_child`: the task named in argv, its payload on stdin."""
    out = sys.stdout
    lock = threading.Lock()

    def progress(n):
        with lock:
            out.write(f"{_CHILD_PROGRESS}{int(n)}\n")
            out.flush()

    sys.stdout = sys.stderr  # whatever the task prints must not mix with the protocol
    _progress_sink.sink = progress
    result = resolve(sys.argv[1])(json.loads(sys.stdin.read()))
    with lock:
        out.write(_CHILD_RESULT + json.dumps(result, allow_nan=False) + "\n")
        out.flush()


def _describe(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"[:500]


def _run_in_process(function: str, key: str, payload: str, progress, shared=None) -> str:
    _progress_sink.sink = progress
    try:
        fn, args = _call(function, payload, shared)
        result = fn(*args)
        return json.dumps({"version": __version__, "worker": "local", "result": result}, allow_nan=False)
    finally:
        _progress_sink.sink = None


def _decode(key: str, text: str) -> TaskOutcome:
    envelope = json.loads(text)
    if envelope.get("version") != __version__:
        return TaskOutcome(key, error=f"the worker runs amapf-verify {envelope.get('version')}, this client "
                                      f"{__version__}: install the same version on every worker",
                           worker=envelope.get("worker"))
    return TaskOutcome(key, result=envelope["result"], worker=envelope.get("worker"))


# ----- the client side --------------------------------------------------------------------------------------------
class Engine:
    """``with Engine("dask", workers=2) as engine: for outcome in engine.map(fn, payloads): ...``

    ``workers``: processes (``processes``; default every core) or LocalCluster workers (``dask`` without
    ``scheduler``; default every core, one thread each).  ``scheduler``: address of a running ``dask scheduler``
    (``dask`` only).  ``retries``: see the module docstring."""

    def __init__(self, name: str = "processes", workers: "int | None" = None, scheduler: "str | None" = None,
                 retries: int = DEFAULT_RETRIES, connect_timeout: str = "20s"):
        if name not in ENGINES:
            raise ValueError(f"unknown engine {name!r} (choose from {', '.join(ENGINES)})")
        if scheduler is not None and name != "dask":
            raise ValueError("--scheduler needs --engine dask")
        self.name = name
        self.workers = workers or os.cpu_count() or 1
        self.scheduler = scheduler
        self.retries = retries
        self.connect_timeout = connect_timeout
        self.incidents = Incidents()
        self.client = self.cluster = None
        self._pool = None
        self._segments = {}  # handle id → the shared-memory segment this client created (processes)

    # -- life cycle
    def __enter__(self) -> "Engine":
        if self.name == "dask":
            self._start_dask()
        return self

    def __exit__(self, exc_type, *exc) -> None:
        self.close(abandon=exc_type is not None and issubclass(exc_type, KeyboardInterrupt))

    def close(self, abandon: bool = False) -> None:
        """Release the workers.  ``abandon`` (Ctrl-C, a batch system's SIGTERM): the pool's processes are
        terminated instead of waited for — a run in flight may take minutes, and the sweep re-runs it on resume."""
        for handle_id in list(self._segments):
            self.unshare({"kind": "shm", "id": handle_id})
        if self._pool is not None:
            if abandon:  # the executor has no public way to stop a running task before Python 3.14
                for proc in list((getattr(self._pool, "_processes", None) or {}).values()):
                    proc.terminate()
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
        if self.client is not None:
            with contextlib.suppress(Exception):
                self.client.close()
            self.client = None
        if self.cluster is not None:
            with contextlib.suppress(Exception):
                self.cluster.close()
            self.cluster = None

    def _start_dask(self) -> None:
        try:
            from distributed import Client, LocalCluster
        except ImportError as exc:  # pragma: no cover - dask[distributed] is a dependency
            raise EngineError(f"--engine dask needs dask.distributed: {exc}") from None
        if self.scheduler is not None:
            try:
                self.client = Client(self.scheduler, timeout=self.connect_timeout)
            except (OSError, TimeoutError) as exc:
                raise EngineError(f"cannot reach the dask scheduler at {self.scheduler}: {exc}") from None
        else:
            # worker processes (not threads): the planner is pure Python and holds the GIL; no dashboard
            import warnings

            import dask

            # the nanny's MALLOC_TRIM_THRESHOLD_=65536 switches off glibc's adaptive mmap threshold: every large
            # array is then fresh pages (a Dijkstra call's 10 MB of rows: 5-6x slower, planner/columns.py); this
            # cluster lives for one run, so the allocator's defaults — those of a local process — are kept
            environ = {k: v for k, v in dask.config.get("distributed.nanny.pre-spawn-environ", {}).items()
                       if k != "MALLOC_TRIM_THRESHOLD_"}
            with warnings.catch_warnings(), dask.config.set({"distributed.nanny.pre-spawn-environ": environ}):
                # the scheduler's HTTP port is taken (another cluster): any port does
                warnings.filterwarnings("ignore", message="Port .* is already in use")
                self.cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                            dashboard_address=None, silence_logs=40)
            self.client = Client(self.cluster)

    def describe(self) -> dict:
        out = {"engine": self.name, "retries": self.retries}
        if self.name == "dask":
            out["scheduler"] = self.scheduler or "LocalCluster"
            with contextlib.suppress(Exception):
                out["workers"] = len(self.client.scheduler_info(n_workers=-1)["workers"])
        else:
            out["workers"] = 1 if self.name == "local" else self.workers
        return out

    # -- arrays shipped once
    def share(self, arrays: dict) -> dict:
        """Ship ``{name: numpy array}`` (plain numeric dtypes) to the workers once; returns the handle to pass as
        ``map(..., shared=handle)`` — the task is then called as ``function(payload, {name: read-only array})``
        — and to :meth:`unshare` when no task needs them any more."""
        import numpy as np

        arrays = {str(k): np.ascontiguousarray(v) for k, v in arrays.items()}
        for name, a in arrays.items():
            if a.dtype.hasobject or a.dtype.kind not in "biuf":
                raise ValueError(f"shared array {name!r}: a plain numeric dtype is needed, got {a.dtype}")
        handle_id = uuid.uuid4().hex
        if self.name == "local":
            return {"kind": "local", "id": handle_id, "arrays": arrays}
        if self.name == "dask":
            meta = {name: (a.dtype.str, list(a.shape), 0) for name, a in arrays.items()}
            blobs = {name: a.tobytes() for name, a in arrays.items()}
            [future] = self.client.scatter([{"kind": "dask", "id": handle_id, "meta": meta, "blobs": blobs}],
                                           hash=False)
            return {"kind": "dask", "id": handle_id, "future": future}
        from multiprocessing import resource_tracker, shared_memory

        # the pool's workers must share this process's resource tracker (fork inherits a running one; spawn is
        # handed its descriptor), or a worker's own tracker would unlink the segment when that worker exits
        resource_tracker.ensure_running()
        meta, offset = {}, 0
        for name, a in arrays.items():
            meta[name] = (a.dtype.str, list(a.shape), offset)
            offset += -(-a.nbytes // 64) * 64  # each array 64-byte aligned
        segment = shared_memory.SharedMemory(create=True, size=max(offset, 1))
        for name, a in arrays.items():
            _, shape, at = meta[name]
            np.ndarray(a.shape, dtype=a.dtype, buffer=segment.buf, offset=at)[...] = a
        self._segments[handle_id] = segment
        return {"kind": "shm", "id": handle_id, "segment": segment.name, "meta": meta}

    def unshare(self, handle: dict) -> None:
        """Free what :meth:`share` shipped (workers drop their mapping when they map a newer one)."""
        if handle["kind"] == "shm":
            segment = self._segments.pop(handle["id"], None)
            if segment is not None:
                with contextlib.suppress(BufferError):
                    segment.close()
                with contextlib.suppress(FileNotFoundError):
                    segment.unlink()
        elif handle["kind"] == "dask":
            with contextlib.suppress(Exception):
                handle["future"].release()

    # -- the seam
    def map(self, function: str, payloads: dict, progress=None, shared: "dict | None" = None):
        """Run ``function`` (named ``"module:function"``) on every payload of ``{key: JSON-ready payload}``;
        yield a :class:`TaskOutcome` per key as tasks finish (in completion order).  ``progress(n)`` receives
        :func:`task_progress` reports.  ``shared``: a :meth:`share` handle — each task is called with its arrays
        as a second argument."""
        texts = {str(k): json.dumps(v, allow_nan=False) for k, v in payloads.items()}
        if not texts:
            return
        if shared is not None and shared["kind"] != ("shm" if self.name == "processes" else self.name):
            raise ValueError(f"a {shared['kind']} handle cannot be used on the {self.name} engine")
        if self.name == "local":
            yield from self._map_local(function, texts, progress, shared)
        elif self.name == "processes":
            yield from self._map_processes(function, texts, progress, shared)
        else:
            yield from self._map_dask(function, texts, progress, shared)

    def _map_local(self, function, texts, progress, shared=None):
        for key, text in texts.items():
            attempts = 0
            while True:
                try:
                    yield _decode(key, _run_in_process(function, key, text, progress, shared))
                    break
                except Exception as exc:
                    attempts += 1
                    if attempts > self.retries:
                        self.incidents.failed_tasks.append({"key": key, "error": _describe(exc)})
                        yield TaskOutcome(key, error=_describe(exc), worker="local")
                        break
                    self.incidents.failed_attempts.append({"key": key, "error": _describe(exc)})

    def _map_processes(self, function, texts, progress, shared=None):
        from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
        from concurrent.futures.process import BrokenProcessPool

        manager = channel = None
        if progress is not None:
            import multiprocessing

            manager = multiprocessing.Manager()
            channel = manager.Queue()
        attempts = {k: 0 for k in texts}
        todo = list(texts)
        futures: dict = {}
        try:
            while todo:
                if self._pool is None:  # kept across maps: a run may map many small batches
                    self._pool = ProcessPoolExecutor(max_workers=self.workers)
                futures = {self._pool.submit(run_task, function, k, texts[k], channel, shared): k for k in todo}
                todo, lost = [], []
                pending = set(futures)
                while pending:
                    done, pending = wait(pending, timeout=0.2, return_when=FIRST_COMPLETED)
                    _drain(channel, progress)
                    for fut in done:
                        key = futures[fut]
                        try:
                            yield _decode(key, fut.result())
                        except BrokenProcessPool:
                            lost.append(key)  # a worker process died: every task in flight is lost with it
                        except Exception as exc:
                            attempts[key] += 1
                            if attempts[key] > self.retries:
                                self.incidents.failed_tasks.append({"key": key, "error": _describe(exc)})
                                yield TaskOutcome(key, error=_describe(exc))
                            else:
                                self.incidents.failed_attempts.append({"key": key, "error": _describe(exc)})
                                todo.append(key)
                _drain(channel, progress)
                if lost:  # a broken pool takes no more tasks: a new one for the retries and the next maps
                    self._pool.shutdown(wait=True, cancel_futures=True)
                    self._pool = None
                    self.incidents.lost_workers.append({"worker": "a pool process", "tasks": sorted(lost)})
                    for key in lost:
                        attempts[key] += 1
                        if attempts[key] > self.retries:
                            error = "the worker process died while running it (no retry left)"
                            self.incidents.failed_tasks.append({"key": key, "error": error})
                            yield TaskOutcome(key, error=error)
                        else:
                            todo.append(key)
        finally:
            for fut in futures:  # the caller stopped early: what has not started is not run
                fut.cancel()
            if manager is not None:
                manager.shutdown()

    def _map_dask(self, function, texts, progress, shared=None):
        from distributed import as_completed

        client = self.client
        since = time.time()
        run = uuid.uuid4().hex[:8]  # task keys unique per run: a resumed sweep's keys are new tasks to Dask
        if progress is not None:
            client.subscribe_topic(PROGRESS_TOPIC, lambda event: progress(event[1]["n"]))
        # the key is the task's own name, so the scheduler's events name it; pure=False: a re-run is a new run
        extra = () if shared is None else (shared["future"],)  # resolved to the scattered data on the worker
        futures = {client.submit(run_task, function, k, texts[k], "dask", *extra, key=f"amapf-verify-{k}-{run}",
                                 retries=self.retries, pure=False): k for k in texts}
        dask_key = {f.key: k for f, k in futures.items()}
        try:
            for fut in as_completed(futures):
                key = futures[fut]
                if fut.status == "finished":
                    yield _decode(key, fut.result())
                else:
                    try:
                        error = _describe(fut.exception())
                    except BaseException as exc:  # cancelled (the scheduler restarted, the client was closed)
                        error = f"{fut.status}: {_describe(exc)}"
                    self.incidents.failed_tasks.append({"key": key, "error": error})
                    yield TaskOutcome(key, error=error)
                fut.release()
        finally:
            if progress is not None:
                with contextlib.suppress(Exception):
                    client.unsubscribe_topic(PROGRESS_TOPIC)
            for f in futures:
                f.release()
            self._collect_dask_incidents(since, dask_key)

    def _collect_dask_incidents(self, since: float, dask_key: dict) -> None:
        """The scheduler's record of what was retried: workers removed while processing our tasks (Dask
        rescheduled those), and attempts that raised (``retries=``)."""
        with contextlib.suppress(Exception):
            for stamp, msg in self.client.get_events("all"):
                if stamp < since or not isinstance(msg, dict) or msg.get("action") != "remove-worker":
                    continue
                ours = sorted(dask_key[k] for k in msg.get("processing-tasks", ()) if k in dask_key)
                if ours and not msg.get("expected"):
                    self.incidents.lost_workers.append({"worker": msg.get("worker"), "tasks": ours})
        failed_for_good = {f["key"] for f in self.incidents.failed_tasks}
        with contextlib.suppress(Exception):
            for stamp, msg in self.client.get_events(ATTEMPT_TOPIC):
                if stamp >= since and msg.get("key") in set(dask_key.values()):
                    self.incidents.failed_attempts.append({"key": msg["key"], "error": msg.get("error")})
        # the last failed attempt of a task that failed for good is that failure, not a retried attempt
        for key in failed_for_good:
            for k in range(len(self.incidents.failed_attempts) - 1, -1, -1):
                if self.incidents.failed_attempts[k]["key"] == key:
                    del self.incidents.failed_attempts[k]
                    break


def _drain(channel, progress) -> None:
    if channel is None:
        return
    while True:
        try:
            n = channel.get_nowait()
        except (queue_mod.Empty, EOFError, OSError):
            return
        progress(n)


def add_engine_arguments(parser, default: str = "processes") -> None:
    """``--engine``, ``--scheduler`` and ``--workers`` for a command (search, certify --suite, sweep)."""
    parser.add_argument("--engine", choices=ENGINES, default=default,
                        help=f"where the work runs: local (this process), processes (a process pool), dask "
                             f"(dask.distributed; default {default})")
    parser.add_argument("--scheduler", metavar="ADDRESS", default=None,
                        help="a running dask scheduler (tcp://host:8786) for --engine dask; without it a "
                             "LocalCluster is started and stopped for the run")
    parser.add_argument("--workers", type=positive_int, default=None, metavar="N",
                        help="worker processes for processes / a LocalCluster (default: every core)")


def positive_int(text):
    import argparse

    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def engine_from_args(args) -> Engine:
    """The :class:`Engine` the command-line flags ask for (bad combinations are malformed arguments)."""
    from .errors import MalformedInput

    if getattr(args, "scheduler", None) and args.engine != "dask":
        raise MalformedInput("--scheduler needs --engine dask", "--scheduler")
    return Engine(args.engine, workers=getattr(args, "workers", None), scheduler=getattr(args, "scheduler", None))


def start(engine: Engine) -> Engine:
    """Enter the engine, turning a start-up failure into one clear line (exit 2: the address is an argument)."""
    from .errors import MalformedInput

    try:
        return engine.__enter__()
    except EngineError as exc:
        raise MalformedInput(str(exc), "--scheduler" if engine.scheduler else "--engine") from None


__all__ = ["ENGINES", "Engine", "EngineError", "Incidents", "TaskOutcome", "add_engine_arguments",
           "engine_from_args", "run_task", "shared_arrays", "start", "task_progress"]

