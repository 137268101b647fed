"""Nothing left behind by a killed run: child processes end with their parent, and the
temporary folders of dead processes are removed by the next run.

- :func:`die_with_parent`: a worker (pool, Dask-local, the forked SUMO) asks the kernel for
  ``SIGKILL`` when its parent dies (Linux ``prctl(PR_SET_PDEATHSIG)``; elsewhere a thread that
  watches the parent's PID). A ``kill -9`` of ``sbeh-yield run`` then takes its ~340 MB workers
  (and, their pipes closed, multiprocessing's resource tracker) with it.
- :func:`mkdtemp` / :func:`temporary_folder`: ``<tmp>/sbeh-<kind>-<pid>-<random>``, the owner's
  PID in the name, so that :func:`sweep` (called as a run starts) can remove the folders whose
  owner is dead. A folder whose PID is alive (its owner, or a process that reused the number)
  is left alone.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import signal
import sys
import tempfile
import threading
from pathlib import Path
from typing import Iterator

#: ``prctl`` option: the signal the kernel sends this process when its parent thread ends.
PR_SET_PDEATHSIG = 1
#: Seconds between looks at the parent where ``prctl`` is missing (not Linux).
WATCH_S = 1.0
#: Temporary folders of this product: ``sbeh-<kind>-<pid>-<random>``.
NAME = re.compile(r"^sbeh-([a-z]+)-(\d+)-")


def die_with_parent(parent_pid: int) -> None:
    """End this process (SIGKILL) when ``parent_pid``, its parent, dies; at once if it already has."""
    armed = False
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            armed = libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
        except (OSError, AttributeError):
            armed = False
    if os.getppid() != parent_pid:  # the parent died before the request took effect
        os._exit(1)
    if not armed:
        threading.Thread(target=_watch, args=(parent_pid,), daemon=True, name="sbeh-lifeline").start()


def _watch(parent_pid: int) -> None:  # pragma: no cover - not Linux
    import time

    while os.getppid() == parent_pid:
        time.sleep(WATCH_S)
    os._exit(1)


def mkdtemp(kind: str, dir: str | Path | None = None) -> Path:
    """A new private temporary folder ``sbeh-<kind>-<pid>-...`` (removed by :func:`sweep` once
    this process is dead, if it does not remove it itself)."""
    return Path(tempfile.mkdtemp(prefix=f"sbeh-{kind}-{os.getpid()}-", dir=dir))


@contextlib.contextmanager
def temporary_folder(kind: str, dir: str | Path | None = None) -> Iterator[str]:
    """:func:`mkdtemp` as a context manager (removed on exit), like ``tempfile.TemporaryDirectory``."""
    path = mkdtemp(kind, dir)
    try:
        yield str(path)
    finally:
        shutil.rmtree(path, ignore_errors=True)


def alive(pid: int) -> bool:
    """Whether a process ``pid`` exists (one of another user's counts as alive; a zombie, dead
    but not yet reaped by an init that does not reap, as in many containers, does not)."""
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return True
    return state not in ("Z", "X")


def sweep(where: str | Path | None = None) -> list[Path]:
    """Remove the temporary folders (``sbeh-<kind>-<pid>-...`` in ``where``, default the system's
    temporary folder) owned by this user whose process is dead; returns those removed."""
    base = Path(where) if where is not None else Path(tempfile.gettempdir())
    removed = []
    try:
        names = os.listdir(base)
    except OSError:
        return removed
    uid = os.getuid() if hasattr(os, "getuid") else None
    for name in names:
        m = NAME.match(name)
        if m is None or alive(int(m.group(2))):
            continue
        path = base / name
        try:
            st = path.lstat()
        except OSError:
            continue
        if path.is_symlink() or not path.is_dir() or (uid is not None and st.st_uid != uid):
            continue
        shutil.rmtree(path, ignore_errors=True)
        removed.append(path)
    return removed


__all__ = ["die_with_parent", "mkdtemp", "temporary_folder", "sweep", "alive"]
