"""The output folder: checked before any work, its commit journal settled before any read.

Before a simulation, :func:`check_out` makes sure ``--out`` can take the reports (not a file,
writable, with room, no same-named file this product did not write, not a folder no report
belongs in: :func:`check_target`). The report writer (:mod:`sbeh_yield.output.reports`) moves the
reports into place under a journal; :func:`recover` finishes a commit a dead run left half done
and :func:`settle` makes every reader of ``--out`` finish or refuse one first.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Iterable

import pyarrow.parquet as pq

from sbeh_yield.errors import InputError
from sbeh_yield.io import atomic_path
from sbeh_yield.lifeline import alive

#: What the last run wrote into the folder, with its provenance.
MANIFEST = "sbeh-yield-reports.json"
#: The pending commit (pid, staging folder, files).
JOURNAL = ".sbeh-yield-commit.json"
STAGING_PREFIX = ".staging-"
#: Room asked of the output folder before a run [bytes]: the reports of a day of a 24-bump
#: district take ~15 MB; a full disk must be found before the simulation, not after it.
MIN_FREE_BYTES = 64 * 2**20

def check_target(out: str | Path, *, source: str | Path | None = None, field: str = "out") -> Path:
    """Refuse an output folder no report belongs in: ``""`` (it would be the current folder),
    the file system's root, the home folder, or the input folder ``source`` itself (a scenario
    folder: its reports would mix with its inputs). Returns ``Path(out)``."""
    if str(out).strip() == "":
        raise InputError("empty; name the output folder", field=field)
    try:
        where = Path(out).expanduser().resolve()
        home = Path.home().resolve()
    except (RuntimeError, OSError, KeyError):
        where, home = Path(out).absolute(), None
    if where == Path(where.anchor):
        raise InputError(f"{out} is the file system's root; name a folder for the reports", field=field)
    if home is not None and where == home:
        raise InputError(f"{out} is your home folder; name a folder for the reports", field=field)
    if source is not None:
        try:
            same = where == Path(source).resolve()
        except (RuntimeError, OSError):
            same = False
        if same:
            raise InputError(f"{out} is the input folder itself; name another folder for the reports", field=field)
    return Path(out)


def check_out(out: str | Path, names: Iterable[str], *, store: str | Path | None = None,
              min_free_bytes: int = MIN_FREE_BYTES, source: str | Path | None = None) -> Path:
    """Check that ``out`` (and ``store``) can take the reports ``names`` (and is not a folder
    :func:`check_target` refuses); raise a one-line InputError if not."""
    out = check_target(out, source=source)
    _check_folder(out, "out")
    if store is not None:
        _check_folder(Path(store), "store")
    recover(out)
    mine = set(_manifest(out).get("files", []))
    for name in names:
        path = out / name
        if path.is_dir():
            raise InputError(f"{path} is a folder where the report {name} goes", field="out")
        if path.exists() and name not in mine and not _ours(path):
            raise InputError(f"{path} exists and was not written by sbeh-yield; move it or choose another "
                             f"output folder", field="out")
    base = out if out.exists() else _existing_parent(out)
    free = shutil.disk_usage(base).free
    if free < min_free_bytes:
        raise InputError(f"{base} has {free / 2**20:.0f} MiB free; the reports need at least "
                         f"{min_free_bytes / 2**20:.0f} MiB", field="out")
    return out


def _check_folder(path: Path, what: str) -> None:
    if path.exists() and not path.is_dir():
        raise InputError(f"{path} is a file, not a folder", field=what)
    parent = path if path.exists() else _existing_parent(path)
    if not parent.is_dir():
        raise InputError(f"{parent} is a file, not a folder", field=what)
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(f"{parent} is not writable", field=what)


def _existing_parent(path: Path) -> Path:
    p = path.absolute()
    while not p.exists():
        p = p.parent
    return p


def _ours(path: Path) -> bool:
    """A Parquet file with this product's provenance metadata."""
    if path.suffix != ".parquet":
        return False
    try:
        return b"sbeh_yield" in (pq.read_schema(path).metadata or {})
    except Exception:  # not Parquet at all
        return False


def _manifest(out: Path) -> dict:
    try:
        return json.loads((out / MANIFEST).read_text())
    except (OSError, ValueError):
        return {}


# --- the leftovers of earlier runs --------------------------------------------------------------

def _pid_alive(pid: int) -> bool:
    return alive(pid)


def recover(out: Path) -> None:
    """Finish a commit that a dead run left half done, and remove dead runs' staging folders and ``.part`` files."""
    if not out.is_dir():
        return
    journal = out / JOURNAL
    plan = _journal(out)
    if plan is not None and not _pid_alive(plan["pid"]) and (out / plan["staging"]).is_dir():
        _move_all(out, out / plan["staging"], plan["files"], plan.get("manifest", {}))
        journal.unlink(missing_ok=True)
    for p in out.iterdir():
        if p.name.startswith(STAGING_PREFIX):
            pid = _pid_of(p.name[len(STAGING_PREFIX):])
            if pid is not None and not _pid_alive(pid):
                shutil.rmtree(p, ignore_errors=True)
        elif p.name.startswith(".") and p.name.endswith(".part"):
            pid = _pid_of(p.name.rsplit(".", 3)[-3] if p.name.count(".") >= 3 else "")
            if pid is None or not _pid_alive(pid):
                if p.is_dir():
                    shutil.rmtree(p, ignore_errors=True)
                else:
                    p.unlink(missing_ok=True)


def _journal(out: Path) -> dict | None:
    """The pending commit of ``out`` (``pid``, ``staging``, ``files``, ``manifest``), or None:
    no journal, or one that cannot be read (left for :func:`settle` to refuse)."""
    try:
        plan = json.loads((out / JOURNAL).read_text())
        plan["pid"] = int(plan.get("pid", 0))
        if not (isinstance(plan["staging"], str) and isinstance(plan["files"], list)
                and Path(plan["staging"]).name == plan["staging"] and plan["staging"].startswith(STAGING_PREFIX)):
            return None
        return plan
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def settle(out: str | Path) -> Path:
    """Make ``out`` safe to read: a commit its writer left half done is finished (the writer is
    dead and its staging folder is there), else refused: one :class:`InputError` line (a writer
    still moving files, a journal that cannot be read or finished). Every reader of a run's
    ``--out`` calls this first, so it never reads two runs' reports mixed."""
    out = Path(out)
    if not (out / JOURNAL).exists():
        return out
    plan = _journal(out)
    if plan is not None and _pid_alive(plan["pid"]) and plan["pid"] != os.getpid():
        raise InputError(f"a run (pid {plan['pid']}) is moving its reports into place; read them when it "
                         "has finished", file=out / JOURNAL)
    try:
        recover(out)
    except OSError as err:
        raise InputError(f"the reports are half moved and cannot be completed here ({err.strerror}); "
                         "run the command that wrote them again", file=out / JOURNAL) from None
    if (out / JOURNAL).exists():
        raise InputError("the reports are half moved and the rest of them is gone (the journal cannot be "
                         "read or its staging folder is missing): they would mix two runs; run the command "
                         "that wrote them again", file=out / JOURNAL)
    return out


def _pid_of(text: str) -> int | None:
    head = text.split("-", 1)[0]
    return int(head) if head.isdigit() else None


def _move_all(out: Path, staging: Path, names: list[str], manifest: dict) -> None:
    for name in names:
        src = staging / name
        if src.exists():
            os.replace(src, out / name)
    with atomic_path(out / MANIFEST) as tmp:
        tmp.write_text(json.dumps(manifest, indent=1, sort_keys=True, default=str))


__all__ = ["MANIFEST", "JOURNAL", "STAGING_PREFIX", "MIN_FREE_BYTES", "check_target", "check_out", "recover", "settle"]
