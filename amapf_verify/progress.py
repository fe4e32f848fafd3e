"""Progress for long runs, in one place: a bar (tqdm) on a terminal; one line every few seconds otherwise.

CI logs are not terminals, and a job silent for minutes looks hung.  So when stderr is not a terminal:

* :class:`Progress` (named stages: the pipeline of ``demo`` / ``certify``) prints a stage's line when at least
  :data:`INTERVAL` seconds passed since the last line, always prints problems, and a heartbeat thread prints
  ``still running: STAGE`` when a single stage takes longer than that;
* :func:`counter` (a known number of steps: moves certified, pairs of a batch) prints ``DESC: done/total (p%),
  ETA …`` at most every :data:`INTERVAL` seconds.
"""

from __future__ import annotations

import sys
import threading
import time

#: seconds between two progress lines in a non-terminal log
INTERVAL = 5.0


def _is_tty(stream) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


def _clock(seconds: float) -> str:
    seconds = int(seconds + 0.5)
    return f"{seconds // 60}m{seconds % 60:02d}s" if seconds >= 60 else f"{seconds}s"


class Progress:
    """Stage lines on stderr: every line on a terminal; in a log, one every few seconds plus a heartbeat.
    ``enabled=False`` silences it (library use, tests)."""

    def __init__(self, enabled: "bool | None" = None, stream=None, interval: float = INTERVAL):
        self.stream = stream or sys.stderr
        self.enabled = True if enabled is None else enabled
        self.tty = _is_tty(self.stream)
        self.interval = interval
        self.t0 = time.perf_counter()
        self._last = -1e9
        self._label = None
        self._since = self.t0
        self._lock = threading.Lock()
        self._heartbeat = None
        self._closed = False

    def _print(self, text: str) -> None:
        try:
            print(f"[{time.perf_counter() - self.t0:7.1f} s] {text}", file=self.stream, flush=True)
        except (OSError, ValueError):  # the log went away (closed pipe or stream): stop talking
            self.enabled = False
        self._last = time.perf_counter()

    def close(self) -> None:
        """Stop the heartbeat (the run is over)."""
        with self._lock:
            self._label = None
            self._closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __call__(self, text: str) -> None:
        if not self.enabled:
            return
        with self._lock:
            now = time.perf_counter()
            problem = text.startswith("  ")  # run_stage indents the line of a stage that did not pass
            if not problem:
                self._label, self._since = text, now
            if self.tty or problem or now - self._last >= self.interval:
                self._print(text)
            if not self.tty and self._heartbeat is None and not self._closed:
                self._heartbeat = threading.Thread(target=self._beat, name="progress-heartbeat", daemon=True)
                self._heartbeat.start()

    def _beat(self) -> None:
        while True:
            time.sleep(self.interval / 2)
            with self._lock:
                if self._closed or not self.enabled:
                    return
                now = time.perf_counter()
                if (self._label is not None and now - self._last >= self.interval
                        and now - self._since >= self.interval):
                    self._print(f"still running: {self._label} ({_clock(now - self._since)} so far)")


class counter:
    """``with counter(total, "certify", unit="move") as tick: ... tick()`` — tqdm on a terminal (when the run is
    long enough to matter: ``total >= min_total``), else a line every few seconds with an ETA (none for a run
    shorter than that)."""

    def __init__(self, total: int, desc: str, unit: str = "it", stream=None, min_total: int = 1,
                 interval: float = INTERVAL, enabled: bool = True):
        self.total, self.desc, self.unit = total, desc, unit
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.min_total = min_total
        self.interval = interval
        self.done = 0
        self.bar = None
        self.t0 = time.perf_counter()
        self._last = self.t0

    def __enter__(self):
        if self.enabled and _is_tty(self.stream) and self.total >= self.min_total:
            from tqdm import tqdm

            self.bar = tqdm(total=self.total, unit=self.unit, desc=self.desc, file=self.stream, leave=False)
        return self.tick

    def tick(self, n: int = 1) -> None:
        self.done += n
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(n)
            return
        now = time.perf_counter()
        if now - self._last >= self.interval:
            self._last = now
            elapsed = now - self.t0
            pct = 100.0 * self.done / self.total if self.total else 100.0
            eta = elapsed * (self.total - self.done) / self.done if self.done else None
            print(f"{self.desc}: {self.done}/{self.total} {self.unit}s ({pct:.0f}%), {_clock(elapsed)} elapsed"
                  + (f", ETA {_clock(eta)}" if eta is not None else ""), file=self.stream, flush=True)

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.close()
        return False


class bar:
    """A tqdm-like bar (``update(n)``, ``close()``, a context manager): tqdm on a terminal, otherwise one line every
    few seconds (with an ETA when ``total`` is known)."""

    def __init__(self, total: "int | None", desc: str, unit: str = "it", stream=None, interval: float = INTERVAL,
                 **tqdm_options):
        self.stream = stream or sys.stderr
        self.total, self.desc, self.unit, self.interval = total, desc, unit, interval
        self.n = 0
        self.t0 = self._last = time.perf_counter()
        self._tqdm = None
        if _is_tty(self.stream):
            from tqdm import tqdm

            self._tqdm = tqdm(total=total, unit=unit, desc=desc, file=self.stream, **tqdm_options)

    def update(self, n: int = 1) -> None:
        self.n += n
        if self._tqdm is not None:
            self._tqdm.update(n)
            return
        now = time.perf_counter()
        if now - self._last < self.interval:
            return
        self._last = now
        elapsed = now - self.t0
        done = f"{self.n}/{self.total} {self.unit}s" if self.total else f"{self.n} {self.unit}s"
        eta = ""
        if self.total and self.n:
            eta = f", ETA {_clock(elapsed * (self.total - self.n) / self.n)}"
        try:
            print(f"{self.desc}: {done}, {_clock(elapsed)} elapsed{eta}", file=self.stream, flush=True)
        except (OSError, ValueError):
            self.interval = float("inf")

    def close(self) -> None:
        if self._tqdm is not None:
            self._tqdm.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
