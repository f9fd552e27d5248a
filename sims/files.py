"""Writing outputs whole or not at all, and checking output paths before any work.

Every file the package or the workflow writes (MCAP, JSON, CSV, Markdown, PNG, PDF) goes through
:func:`atomic_path`: the content is written to a temporary file ``.<name>.<random>.tmp`` beside the
output and renamed onto it only when complete, so an interrupted run leaves no half-written
output. A temporary left by a process killed outright (SIGKILL cannot be caught) is removed the
next time the same output is written; SIGTERM (what Snakemake and SLURM send) is turned into an
ordinary exit by :func:`exit_on_sigterm`, so the temporary is removed at once.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

from sims.errors import UserError

__all__ = [
    "OutputError",
    "atomic_path",
    "check_output_path",
    "exit_on_sigterm",
    "start_job",
    "write_csv",
    "write_text",
]


class OutputError(UserError):
    """An output path that cannot be written; the message names it."""


def check_output_path(path: str | os.PathLike, what: str = "--out") -> Path:
    """The output ``path`` as a Path, if a file can be written there; else :class:`OutputError`.

    Checked before any work, so that a bad path is not found after the whole simulation: not
    empty, not a directory, and its folder either writable or creatable.
    """
    text = os.fspath(path)
    if not text.strip():
        raise OutputError(f"{what} = {text!r} is not allowed: give a file name")
    out = Path(text)
    if out.is_dir():
        raise OutputError(f"{what} = {text!r} is a directory; give a file name inside it")
    folder = out.parent
    while not folder.exists():
        folder = folder.parent
    if not folder.is_dir():
        raise OutputError(f"{what} = {text!r} cannot be written: {folder} is not a directory")
    try:  # os.access says yes to root everywhere (/proc, read-only mounts): try for real
        fd, probe = tempfile.mkstemp(prefix=".write-probe.", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise OutputError(
            f"{what} = {text!r} cannot be written: {folder}: {e.strerror or e}"
        ) from None
    return out


def _remove_stale(path: Path) -> None:
    for stale in path.parent.glob(f".{path.name}.*.tmp"):
        with contextlib.suppress(OSError):
            stale.unlink()


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """A temporary path to write ``path``'s content to; renamed onto ``path`` on success.

    The folder is created if needed; stale temporaries of the same output are removed first; on
    any exception (KeyboardInterrupt and SystemExit included) the temporary is removed and
    ``path`` is left as it was. The file gets the usual permissions (umask), not mkstemp's 0600.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    _remove_stale(path)
    fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    tmp = Path(name)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def exit_on_sigterm() -> None:
    """Turn SIGTERM into ``SystemExit(143)`` so that cleanup (``finally``, :func:`atomic_path`)
    runs; call it once in an entry point (the CLI, a workflow script)."""

    def handler(signum, frame):
        sys.exit(128 + signum)

    signal.signal(signal.SIGTERM, handler)


def write_csv(frame, path: str | os.PathLike, **to_csv_kwargs) -> None:
    """Write a pandas DataFrame as CSV through :func:`atomic_path`."""
    with atomic_path(path) as tmp:
        frame.to_csv(tmp, **to_csv_kwargs)


def write_text(path: str | os.PathLike, text: str) -> None:
    """Write a text file (UTF-8) through :func:`atomic_path`."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def start_job(log_path: str | os.PathLike) -> None:
    """What every workflow script does first: send stderr (warnings, tracebacks) to the job's log
    beside its output, make SIGTERM clean up like any other exit, and report the package's own
    errors (bad input, a damaged log: ``ValueError`` subclasses whose message names the key or
    file) as one line ``error: …`` instead of a traceback."""
    sys.stderr = open(log_path, "w")  # noqa: SIM115 (stays open for the job's lifetime)
    exit_on_sigterm()
    default = sys.excepthook

    def hook(kind, value, tb):
        if isinstance(value, UserError):
            print(f"error: {value}", file=sys.stderr)
            sys.stderr.flush()
        else:
            default(kind, value, tb)

    sys.excepthook = hook
