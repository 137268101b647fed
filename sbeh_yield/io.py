"""Files at the ground of the package: atomic writes that every layer uses, with the mode the
umask gives a new file (not the temporary file's 0600)."""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator


def current_umask() -> int:
    """The process's file-mode creation mask, read without changing it where Linux shows it
    (``/proc/self/status``, thread-safe), else by setting and restoring it."""
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)  # pragma: no cover - not Linux
    os.umask(mask)
    return mask


def share_mode(path: str | Path, *, folder: bool = False) -> None:
    """Give ``path`` the mode a plain ``open``/``mkdir`` would (``0o666``/``0o777`` less the umask:
    0644/0755 under umask 022), not the 0600/0700 of :mod:`tempfile`, so a shared project folder
    can read what the product wrote."""
    os.chmod(path, (0o777 if folder else 0o666) & ~current_umask())


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; move it into place only if the block succeeds,
    with the mode the umask gives a new file (:func:`share_mode`).

    The temporary name carries the writer's pid, so a later run can tell a dead run's leftover
    (:func:`sbeh_yield.output.reports.recover`) from a live one's.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.{os.getpid()}.", suffix=".part", dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        if tmp_path.is_file():  # a writer may replace the file (its own mode): set it last
            share_mode(tmp_path)
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


__all__ = ["atomic_path", "share_mode", "current_umask"]
