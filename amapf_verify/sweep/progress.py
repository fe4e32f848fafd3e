"""Progress of a long run: a tqdm bar on a terminal, otherwise one line every few seconds with the rate and ETA
(so that a non-terminal log — a CI job, a batch system — shows the run is alive and when it will end)."""

from __future__ import annotations

import sys
import time


class RunProgress:
    def __init__(self, total: int, desc: str = "sweep", stream=None, interval: float = 10.0,
                 enabled: bool = True, terminal: "bool | None" = None):
        self.stream = stream or sys.stderr
        self.total, self.desc, self.interval, self.enabled = total, desc, interval, enabled
        self.terminal = self.stream.isatty() if terminal is None else terminal
        self.done = 0
        self.t0 = self.last = time.monotonic()
        self.bar = None
        if enabled and self.terminal:
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit="run", desc=desc, file=self.stream)

    def update(self, n: int = 1, note: str = "") -> None:
        self.done += n
        if self.bar is not None:
            self.bar.update(n)
            if note:
                self.bar.set_postfix_str(note, refresh=False)
            return
        now = time.monotonic()
        if self.enabled and (now - self.last >= self.interval or self.done == self.total):
            self.last = now
            self.stream.write(self.line(now, note) + "\n")
            self.stream.flush()

    def line(self, now: "float | None" = None, note: str = "") -> str:
        now = time.monotonic() if now is None else now
        elapsed = now - self.t0
        rate = self.done / elapsed if elapsed > 0 else 0.0
        left = self.total - self.done
        eta = f"ETA {_clock(left / rate)}" if rate > 0 and left > 0 else ("done" if left <= 0 else "ETA ?")
        pct = 100.0 * self.done / self.total if self.total else 100.0
        return (f"{self.desc}: {self.done}/{self.total} runs ({pct:.0f} %), {rate * 60:.1f} runs/min, "
                f"{_clock(elapsed)} elapsed, {eta}" + (f" — {note}" if note else ""))

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"
