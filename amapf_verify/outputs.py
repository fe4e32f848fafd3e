"""Output paths, in one place: checked before any work, written atomically, never over an input, ``-`` is stdout.

Every command declares its path arguments with :func:`output_argument` / :func:`input_argument` (or lists them
in ``OUTPUTS`` / ``INPUTS`` beside ``add_arguments``); ``cli.main`` calls :func:`check_outputs` on the parsed
arguments before the command runs, so a bad output path is exit 2 in milliseconds, not after minutes of work:

* a file output must be ``-`` (standard output, where the argument allows it), a new name, or an existing
  *regular* file that is writable — a directory, a device, a FIFO or a socket is refused (renaming over
  ``/dev/full`` would replace the node);
* the folder a file output goes into, and a folder output itself, is *proved* writable (:func:`prove_writable`):
  missing folders are created, a temporary file is created in the folder, one byte written to it and removed.
  Asking ``os.access`` is not enough: root passes it on ``/proc``, on a read-only mount and on a full disk, and a
  write there fails only after the work is done.  Folders created by the proof are removed again (the command
  creates them when it writes), so a run that stops on bad input leaves nothing behind;
* no output may be an input (the same name, a symbolic or a hard link to it: compared by device and inode).

Files are written through a temporary file beside the target and renamed (:func:`write_atomic`), so a failed run
never leaves half a file; the result gets the mode the umask gives a new file (``mkstemp`` alone would leave 0600).
"""

from __future__ import annotations

import os
import stat
import sys
import tempfile
from pathlib import Path

from .errors import MalformedInput

STDOUT = "-"


# ----- declaring path arguments ----------------------------------------------------------------------------
def _declare(parser, attr: str, entry) -> None:
    # kept as a parser default, so a nested sub-command (``import movingai``) carries its own declarations
    parser.set_defaults(**{attr: list(parser.get_default(attr) or []) + [entry]})


def output_argument(parser, *flags, kind: str = "file", stdout: bool = False, **kwargs):
    """``parser.add_argument(*flags, **kwargs)`` for an output path; ``kind`` "file" or "dir"; ``stdout`` allows
    ``-`` for standard output.  The path is checked by :func:`check_outputs` before the command runs."""
    action = parser.add_argument(*flags, **kwargs)
    _declare(parser, "_gate_outputs", (action.dest, kind, stdout, action.option_strings[-1] if action.option_strings
                                       else action.metavar or action.dest))
    return action


def input_argument(parser, *flags, **kwargs):
    """``parser.add_argument`` for an input file (or list of files); outputs may never name it."""
    action = parser.add_argument(*flags, **kwargs)
    _declare(parser, "_gate_inputs", action.dest)
    return action


def declared(parser) -> dict:
    """The declarations made on ``parser`` (parser defaults; empty lists for a command that declared none)."""
    return {"_gate_outputs": list(parser.get_default("_gate_outputs") or []),
            "_gate_inputs": list(parser.get_default("_gate_inputs") or [])}


# ----- checking ----------------------------------------------------------------------------------------------
def _identity(path: str):
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return None
    return (st.st_dev, st.st_ino)


def _input_paths(values) -> list:
    out = []
    for v in values:
        if v is None:
            continue
        if isinstance(v, (list, tuple)):
            out.extend(_input_paths(v))
            continue
        text = str(v)
        if text.startswith("embedded:") or text.lstrip().startswith("{") or text == STDOUT:
            continue
        out.append(text)
    return out


def check_output_file(path: str, where: str, inputs=(), allow_stdout: bool = False) -> None:
    """Refuse (MalformedInput) an output file path that cannot or must not be written; see the module text."""
    text = str(path)
    if text == STDOUT:
        if allow_stdout:
            return
        raise MalformedInput("'-' (standard output) is not accepted here; give a file name", where)
    if not text.strip():
        raise MalformedInput("empty output path", where)
    _refuse_inputs(text, where, inputs)
    try:
        st = os.stat(text)
    except FileNotFoundError:
        st = None
    except (OSError, ValueError) as exc:
        raise MalformedInput(f"cannot use {text!r} as an output: {exc.strerror or exc}", where) from None
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise MalformedInput(f"{text!r} is a folder; give a file name", where)
        if not stat.S_ISREG(st.st_mode):
            raise MalformedInput(f"{text!r} is not a regular file (a device, FIFO or socket); refusing to "
                                 "replace it", where)
        if not os.access(text, os.W_OK):
            raise MalformedInput(f"{text!r} is not writable", where)
    prove_writable(Path(text).parent, text, where)


def check_output_dir(path: str, where: str, inputs=()) -> None:
    """Refuse a folder output that is not a writable folder and cannot be created."""
    text = str(path)
    if not text.strip():
        raise MalformedInput("empty output folder", where)
    _refuse_inputs(text, where, inputs)
    p = Path(text)
    if p.exists() and not p.is_dir():
        raise MalformedInput(f"{text!r} exists and is not a folder", where)
    prove_writable(p, text, where)


def _refuse_inputs(text: str, where: str, inputs) -> None:
    ident = _identity(text)
    real = os.path.realpath(text)
    for inp in _input_paths(inputs):
        same = (ident is not None and ident == _identity(inp)) or os.path.realpath(inp) == real
        if same:
            raise MalformedInput(f"output {text!r} is the input {inp!r}; refusing to overwrite an input", where)


def prove_writable(folder: Path, text: str, where: str) -> None:
    """Prove that ``folder`` can hold the output ``text``: create the missing folders, create a temporary file in
    it, write one byte, remove it; then remove the folders created here.  Any failure is MalformedInput naming the
    path and the reason (the operating system's words)."""
    folder = folder if str(folder) else Path(".")
    missing = []
    probe = folder
    while True:  # the nearest existing ancestor must be a folder
        try:
            st = os.stat(probe)
        except FileNotFoundError:
            if probe == probe.parent:
                break
            missing.append(probe)
            probe = probe.parent
            continue
        except (OSError, ValueError) as exc:
            raise MalformedInput(f"cannot write {text!r}: {_reason(exc)}", where) from None
        if not stat.S_ISDIR(st.st_mode):
            raise MalformedInput(f"cannot write {text!r}: {str(probe)!r} is not a folder", where)
        break
    created = []
    try:
        for sub in reversed(missing):
            try:
                os.mkdir(sub)
            except FileExistsError:  # made meanwhile by someone else: fine if it is a folder (the probe tells)
                continue
            except OSError as exc:
                raise MalformedInput(f"cannot write {text!r}: cannot create folder {str(sub)!r}: {_reason(exc)}",
                                     where) from None
            created.append(sub)
        try:
            fd, tmp = tempfile.mkstemp(prefix=".amapf-verify-probe.", suffix=".tmp", dir=str(folder))
        except OSError as exc:
            raise MalformedInput(f"cannot write {text!r}: cannot create a file in {str(folder)!r}: {_reason(exc)}",
                                 where) from None
        try:
            try:
                # a full device lets an empty file be created and refuses the first byte (no fsync: its cost
                # is the disk's, and the block reservation at write time is what reports a full disk)
                os.write(fd, b"\0")
            finally:
                os.close(fd)
        except OSError as exc:
            raise MalformedInput(f"cannot write {text!r}: writing in {str(folder)!r} fails: {_reason(exc)}",
                                 where) from None
        finally:
            _remove_quietly(tmp, os.unlink)
    finally:
        for sub in reversed(created):
            _remove_quietly(sub, os.rmdir)


def _reason(exc: BaseException) -> str:
    return getattr(exc, "strerror", None) or str(exc)


def _remove_quietly(path, remove) -> None:
    try:
        remove(path)
    except OSError:  # already gone, or (a folder) someone put a file in it meanwhile: leave it
        return


def check_outputs(args) -> None:
    """Check every declared output of a parsed command line against the rules above (before any work)."""
    inputs = [getattr(args, dest, None) for dest in getattr(args, "_gate_inputs", [])]
    outputs = getattr(args, "_gate_outputs", [])
    seen: dict = {}
    for dest, kind, allow_stdout, where in outputs:
        value = getattr(args, dest, None)
        if value is None:
            continue
        others = inputs
        if kind == "dir":
            check_output_dir(value, where, others)
        else:
            check_output_file(value, where, others, allow_stdout=allow_stdout)
        if str(value) != STDOUT:  # two outputs of one run must not be one file either
            key = _identity(str(value)) or os.path.realpath(str(value))
            if key in seen:
                raise MalformedInput(f"{value!r} is also given as {seen[key]}", where)
            seen[key] = where


def output_folder(args) -> "Path | None":
    """The folder a command writes into (for the internal-error log), when it has one that exists."""
    for dest, kind, _stdout, _where in getattr(args, "_gate_outputs", []):
        value = getattr(args, dest, None)
        if value is None or str(value) == STDOUT:
            continue
        p = Path(str(value)) if kind == "dir" else Path(str(value)).parent
        if p.is_dir() and os.access(p, os.W_OK):
            return p
    return None


# ----- writing -----------------------------------------------------------------------------------------------
def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: "str | os.PathLike", data: "str | bytes") -> None:
    """Write ``data`` to ``path``: ``-`` is standard output; otherwise a temporary file beside the target renamed
    into place, with the mode the umask gives new files.  A path naming a non-regular file is refused."""
    if str(path) == STDOUT:
        if isinstance(data, bytes):
            sys.stdout.flush()
            sys.stdout.buffer.write(data)
        else:
            sys.stdout.write(data)
        sys.stdout.flush()
        return
    p = Path(path)
    try:
        st = os.stat(p)
    except FileNotFoundError:
        st = None
    if st is not None and not stat.S_ISREG(st.st_mode):  # never rename over a device, folder, FIFO
        raise MalformedInput("not a regular file; refusing to replace it", str(p))
    p.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=str(p.parent))
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, mode, **({} if mode == "wb" else {"encoding": "utf-8"})) as fh:
            fh.write(data)
        os.replace(tmp, p)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def make_output_dir(path: "str | os.PathLike") -> Path:
    """Create an output folder (and its parents); a path naming a file is malformed input."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise MalformedInput("exists and is not a folder", str(p))
    p.mkdir(parents=True, exist_ok=True)
    return p
