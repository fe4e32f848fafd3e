"""Waypoint tracks — a CSV of ``agent,t,x,y`` rows, one per waypoint, straight at constant speed in between — as an
exact labeled timed plan for a given instance.

This is what OMPL's ``PathGeometric::printAsMatrix`` gives with a time column added, and what MAPF-R and ROS tools
write as (t, x, y) tracks.  The format:

* a header row naming the four columns ``agent``, ``t``, ``x``, ``y`` (in any order, nothing else), then one row
  per waypoint; blank lines are skipped;
* ``agent`` is an index into the instance's starts (0, 1, …): agent k starts at start k and must end at goal k
  (``"agents": "labeled"``); rows of different agents may interleave (a tool may write them by time);
* ``t``, ``x``, ``y`` are exact numbers as written (decimals or ``p/q``; ``0.1`` is 1/10, never a double);
* an agent's times must not decrease from one of its rows to the next.

Each agent's first waypoint is its move's start and first time; each later waypoint adds a ``line`` to it, or a
``wait`` when it repeats the point.  Before its first time an agent stands at its first waypoint, after its last it
stays there (``"at_goal": "stay"``); whether those are the instance's start and goal, and whether the motion is
safe and within speed 1, is the certifier's to decide.  An agent without rows gets no move.  A malformed file
exits 2 naming the line.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from ..errors import MalformedInput
from ..numbers.reading import read_exact_rational
from . import decimal_number

COLUMNS = ("agent", "t", "x", "y")


def _read_text(path) -> str:
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MalformedInput("tracks file not found", str(p)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MalformedInput(f"cannot read the tracks file: {exc}", str(p)) from None


def read_tracks(text: str, agents: int, where: str = "tracks") -> dict:
    """{agent: [(t, x, y), ...]} in row order, numbers exact; ``agents`` is the instance's number of starts."""
    rows = csv.reader(io.StringIO(text))
    header, tracks = None, {}
    for row in rows:
        line = rows.line_num
        at = f"{where}, line {line}"
        cells = [c.strip() for c in row]
        if not any(cells):
            continue
        if header is None:
            if sorted(cells) != sorted(COLUMNS):
                raise MalformedInput(f"the header row names the columns agent,t,x,y, got {','.join(cells)[:60]!r}",
                                     at)
            header = [cells.index(c) for c in COLUMNS]
            continue
        if len(cells) != len(COLUMNS):
            raise MalformedInput(f"{len(cells)} fields, expected 4 (agent,t,x,y)", at)
        agent_text, t_text, x_text, y_text = (cells[k] for k in header)
        if not agent_text.isdigit() or int(agent_text) >= agents:
            raise MalformedInput(f"agent {agent_text[:20]!r} is not an index 0..{agents - 1} of the instance's "
                                 f"starts", at)
        agent = int(agent_text)
        t, x, y = (read_exact_rational(v, f"{at}: {name}") for v, name in ((t_text, "t"), (x_text, "x"),
                                                                           (y_text, "y")))
        track = tracks.setdefault(agent, [])
        if track and t < track[-1][0]:
            raise MalformedInput(f"agent {agent}'s time {t_text} is before its previous waypoint's "
                                 f"{decimal_number(track[-1][0])}", at)
        track.append((t, x, y))
    if header is None:
        raise MalformedInput("no header row agent,t,x,y", where)
    if not tracks:
        raise MalformedInput("no waypoints", where)
    return tracks


def tracks_plan(tracks: dict, radius) -> dict:
    """Labeled timed plan JSON for the tracks: a line (or a wait, at a repeated point) per waypoint after the first."""
    moves = []
    for agent in sorted(tracks):
        points = tracks[agent]
        _, x0, y0 = points[0]
        pieces, cur = [], (x0, y0)
        for _, x, y in points[1:]:
            pieces.append({"wait" if (x, y) == cur else "line": [decimal_number(x), decimal_number(y)]})
            cur = (x, y)
        moves.append({"agent": agent, "goal": agent,
                      "path": {"start": [decimal_number(x0), decimal_number(y0)], "pieces": pieces},
                      "times": [decimal_number(t) for t, _, _ in points]})
    return {"radius": decimal_number(radius), "kind": "timed", "agents": "labeled", "at_goal": "stay",
            "moves": moves}


def import_tracks(path, instance) -> dict:
    """The plan JSON of a tracks CSV for ``instance`` (an :class:`~amapf_verify.model.Instance`)."""
    return tracks_plan(read_tracks(_read_text(path), len(instance.starts), str(path)), instance.radius)
