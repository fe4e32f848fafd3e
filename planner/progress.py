"""Progress of a long planning run: a tqdm bar (iterations done / m, with its ETA) when stderr is a terminal,
otherwise one line every few seconds (logs and CI keep a readable record instead of carriage returns)."""

from __future__ import annotations

import sys
import time

#: seconds between two progress lines when stderr is not a terminal
LINE_EVERY = 5.0


class Progress:
    def __init__(self, total: int, desc: str, stream=None, every: float = LINE_EVERY):
        self.total, self.desc = total, desc
        self.stream = stream if stream is not None else sys.stderr
        self.every = every
        self.t0 = self.last = time.monotonic()
        self.done = 0
        self.bar = None
        if getattr(self.stream, "isatty", lambda: False)():
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc=desc, unit="move", file=self.stream, leave=False)

    def update(self, done: int) -> None:
        if self.bar is not None:
            self.bar.update(done - self.done)
        self.done = done
        now = time.monotonic()
        if self.bar is None and now - self.last >= self.every:
            self.last = now
            rate = done / (now - self.t0)
            eta = (self.total - done) / rate if rate > 0 else float("inf")
            print(f"{self.desc} {done}/{self.total} moves, {now - self.t0:.0f} s, ETA {eta:.0f} s",
                  file=self.stream, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
