"""Progress for long runs, in one place: a bar (tqdm) on a terminal; one line every few seconds otherwise.

CI logs are not terminals, and a job silent for minutes looks hung.  So when stderr is not a terminal:

* :class:`Progress` (named stages: the pipeline of ``demo`` / ``certify``) prints a stage's line when at least
  :data:`INTERVAL` seconds passed since the last line, always prints problems, and a heartbeat thread prints
  ``still running: STAGE`` when a single stage takes longer than that;
* :class:`bar` (a counted run: moves certified, pairs of a batch, search examples, sweep runs; :class:`counter`
  is its ``with … as tick`` form) prints ``DESC: done/total UNITs (p%), rate, elapsed, ETA …`` at most every
  :data:`INTERVAL` seconds and when the run is complete.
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
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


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


class bar:
    """The one progress bar for a counted run (moves certified, pairs of a batch, search examples, sweep runs):
    tqdm on a terminal (when the run is long enough to matter: ``total >= min_total``), otherwise a line
    ``DESC: done/total UNITs (p%), rate UNITs/min, elapsed, ETA …`` at most every ``interval`` seconds and, once it has
    spoken, when the run is complete.  ``update(n, note="")``, ``close()``; a context manager; ``enabled=False`` silences it."""

    def __init__(self, total: "int | None", desc: str, unit: str = "it", stream=None, interval: float = INTERVAL,
                 enabled: bool = True, terminal: "bool | None" = None, min_total: int = 1, **tqdm_options):
        self.stream = stream or sys.stderr
        self.total, self.desc, self.unit, self.interval, self.enabled = total, desc, unit, interval, enabled
        self.terminal = _is_tty(self.stream) if terminal is None else terminal
        self.done = 0
        self.t0 = self._last = time.perf_counter()
        self._printed = False
        self._tqdm = None
        if enabled and self.terminal and (total is None or total >= min_total):
            from tqdm import tqdm

            self._tqdm = tqdm(total=total, unit=unit, desc=desc, file=self.stream, **tqdm_options)

    def update(self, n: int = 1, note: str = "") -> None:
        self.done += n
        if not self.enabled:
            return
        if self._tqdm is not None:
            self._tqdm.update(n)
            if note:
                self._tqdm.set_postfix_str(note, refresh=False)
            return
        now = time.perf_counter()
        # the line at the end only for a run that has reported before (a short run stays silent in a log)
        if now - self._last >= self.interval or (self.done == self.total and self._printed):
            self._last, self._printed = now, True
            try:
                print(self.line(now, note), file=self.stream, flush=True)
            except (OSError, ValueError):  # the log went away (closed pipe or stream): stop talking
                self.enabled = False

    def line(self, now: "float | None" = None, note: str = "") -> str:
        now = time.perf_counter() if now is None else now
        elapsed = now - self.t0
        rate = self.done / elapsed if elapsed > 0 else 0.0
        if self.total:
            left = self.total - self.done
            eta = "done" if left <= 0 else f"ETA {_clock(left / rate)}" if rate > 0 else "ETA ?"
            count = f"{self.done}/{self.total} {self.unit}s ({100.0 * self.done / self.total:.0f}%)"
        else:
            eta, count = "", f"{self.done} {self.unit}s"
        return (f"{self.desc}: {count}, {rate * 60:.1f} {self.unit}s/min, {_clock(elapsed)} elapsed"
                + (f", {eta}" if eta else "") + (f" — {note}" if note else ""))

    def close(self) -> None:
        if self._tqdm is not None:
            self._tqdm.close()
            self._tqdm = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class counter(bar):
    """``with counter(total, "certify", unit="move") as tick: ... tick()`` — :class:`bar` whose context gives its
    ``update``; a tqdm bar on a terminal does not stay on the screen after the run."""

    def __init__(self, total: int, desc: str, unit: str = "it", stream=None, min_total: int = 1,
                 interval: float = INTERVAL, enabled: bool = True):
        super().__init__(total, desc, unit, stream, interval, enabled, min_total=min_total, leave=False)

    def __enter__(self):
        return self.update

    def tick(self, n: int = 1) -> None:
        self.update(n)
