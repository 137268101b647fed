"""A cache that cannot lie: content-addressed folders whose every file is checked on use.

Each cache **entry** is a folder (``<root>/<kind>/<key>/``) built in a temporary folder beside
it and renamed into place, with ``digests.json`` written last: the SHA-256 and size of every
file the builder made. Using an entry checks every file against that record; a missing,
truncated or edited file, or a missing or unreadable ``digests.json``, makes the entry
**damaged**: it is removed and built again, with one :class:`CacheWarning` line. An entry's
:attr:`Entry.digest` (a SHA-256 over its file digests) names the content a run used, so a
unit key that includes it changes whenever the content would.

The **root** is ``$SBEH_YIELD_CACHE`` or ``~/.cache/sbeh-yield``. If it cannot be created or
written (a read-only home or cache folder, no home at all) a folder under the system's
temporary directory is used instead, with one warning per process.
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from sbeh_yield.hashing import file_sha256, text_digest

#: Name of the record written last into every entry.
DIGESTS = "digests.json"
#: Part of every entry's key: code writing another layout (older versions, other branches
#: sharing ``~/.cache``) never meets these entries under the same name.
LAYOUT = "verified-1"
#: Environment variable overriding the cache root.
ENV = "SBEH_YIELD_CACHE"
#: Kinds of entries (subfolders of the root); ``clear`` removes only these.
KINDS = ("net", "routes")
#: https://bford.info/cachedir/ : backup tools skip a folder holding this file.
TAG_NAME = "CACHEDIR.TAG"
TAG = "Signature: 8a477f597d28d172789f06886806bc55\n# sbeh-yield cache of prepared SUMO networks and routes\n"


class CacheWarning(UserWarning):
    """The cache was damaged and repaired, or its location could not be used."""


def warn(message: str, where: str | Path = "sbeh-yield cache") -> None:
    """One warning line (``<where>:0: CacheWarning: <message>``), filterable as usual."""
    warnings.warn_explicit(" ".join(message.split()), CacheWarning, filename=str(where), lineno=0)


# --- the root -----------------------------------------------------------------------------------

def preferred_root() -> Path | None:
    """``$SBEH_YIELD_CACHE``, else ``~/.cache/sbeh-yield``; None when there is no home folder."""
    env = os.environ.get(ENV)
    if env:
        return Path(env)
    try:
        return Path.home() / ".cache" / "sbeh-yield"
    except (RuntimeError, KeyError):  # no HOME and no password entry
        return None


def fallback_root() -> Path:
    """The temporary cache folder used when the preferred one is unusable (one per user)."""
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    return Path(tempfile.gettempdir()) / f"sbeh-yield-cache-{uid}"


def root(preferred: Path | None = None) -> Path:
    """A usable (created, writable) cache root: ``preferred`` (default :func:`preferred_root`)
    or, with one :class:`CacheWarning`, :func:`fallback_root`."""
    want = preferred_root() if preferred is None else Path(preferred)
    return _usable_root(None if want is None else str(want))


@functools.lru_cache(maxsize=16)
def _usable_root(want: str | None) -> Path:
    reason = "no home folder" if want is None else writable_reason(Path(want))
    if reason is None:
        return Path(want)
    fallback = fallback_root()
    if writable_reason(fallback) is not None or not _private(fallback):
        fallback = Path(tempfile.mkdtemp(prefix="sbeh-yield-cache-"))
    warn(f"cannot use the cache folder {want or '~/.cache/sbeh-yield'} ({reason}); "
         f"using {fallback} (set {ENV} to choose another)")
    return fallback


def _private(path: Path) -> bool:
    """A shared temporary folder is used only if it is ours and nobody else may write to it."""
    try:
        st = path.lstat()
    except OSError:
        return False
    if path.is_symlink():
        return False
    if not hasattr(os, "getuid"):  # pragma: no cover - Windows: a per-user temporary folder
        return True
    return st.st_uid == os.getuid() and not st.st_mode & 0o022


def writable_reason(path: Path) -> str | None:
    """None if ``path`` is (or can be made) a writable folder, else why not."""
    try:
        path.mkdir(parents=True, exist_ok=True, mode=0o700 if path == fallback_root() else 0o777)
        fd, probe = tempfile.mkstemp(prefix=".probe-", dir=path)
        os.close(fd)
        os.unlink(probe)
        tag = path / TAG_NAME
        if not tag.exists():
            tag.write_text(TAG)
    except OSError as err:
        return err.strerror or type(err).__name__
    except RuntimeError as err:  # pragma: no cover - symlink loops on older Pythons
        return str(err)
    return None


# --- entries ------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Entry:
    """A verified cache entry: its folder and ``{file name: sha256}`` of its files."""

    path: Path
    files: dict
    meta: dict

    @property
    def digest(self) -> str:
        """SHA-256 over the entry's file names and digests (and its meta record)."""
        return text_digest(json.dumps({"files": self.files, "meta": self.meta}, sort_keys=True))


def _record(folder: Path, meta: dict) -> dict:
    files = {}
    for p in sorted(folder.rglob("*")):
        if p.is_file() and p.name != DIGESTS:
            files[p.relative_to(folder).as_posix()] = {"sha256": file_sha256(p), "size": p.stat().st_size}
    return {"files": files, "meta": meta}


def damage(folder: Path) -> str | None:
    """None if ``folder`` is a complete, unaltered entry, else what is wrong with it."""
    try:
        rec = json.loads((folder / DIGESTS).read_text())
        files = rec["files"]
        if not isinstance(files, dict) or not isinstance(rec.get("meta", {}), dict):
            return f"{DIGESTS} is malformed"
    except FileNotFoundError:
        return f"{DIGESTS} is missing"
    except (OSError, ValueError, KeyError, TypeError) as err:
        return f"{DIGESTS} is unreadable ({type(err).__name__})"
    for name, want in files.items():
        p = folder / name
        try:
            size = p.stat().st_size
            if size != want["size"]:
                return f"{name} has {size} bytes, {want['size']} recorded"
            if file_sha256(p) != want["sha256"]:
                return f"{name} does not match its recorded digest"
        except FileNotFoundError:
            return f"{name} is missing"
        except OSError as err:
            return f"{name} is unreadable ({err.strerror})"
        except (KeyError, TypeError):
            return f"{DIGESTS} is malformed"
    return None


def _load(folder: Path) -> Entry:
    rec = json.loads((folder / DIGESTS).read_text())
    return Entry(folder, {k: v["sha256"] for k, v in rec["files"].items()}, rec.get("meta", {}))


def _remove(folder: Path) -> None:
    """Move a damaged entry aside (atomic), then delete it."""
    trash = folder.with_name(f".damaged-{folder.name}-{os.getpid()}")
    try:
        os.replace(folder, trash)
    except OSError:
        trash = folder
    if trash.is_dir() and not trash.is_symlink():
        shutil.rmtree(trash, ignore_errors=True)
    else:
        trash.unlink(missing_ok=True)


def ensure(folder: Path, build: Callable[[Path], dict | None]) -> Entry:
    """The verified entry at ``folder``, built by ``build(tmp)`` if absent or damaged.

    ``build`` writes the entry's files into the empty folder ``tmp`` and returns a small JSON
    record (or None) kept in ``digests.json`` as the entry's ``meta``. A damaged entry is
    removed and rebuilt with one :class:`CacheWarning`.
    """
    folder = Path(folder)
    if folder.exists():
        why = damage(folder)
        if why is None:
            return _load(folder)
        warn(f"damaged cache entry ({why}); removed and rebuilt", folder)
        _remove(folder)
    folder.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}.", suffix=".part", dir=folder.parent))
    try:
        meta = build(tmp) or {}
        (tmp / DIGESTS).write_text(json.dumps(_record(tmp, meta), indent=1, sort_keys=True))
        try:
            os.rename(tmp, folder)
        except OSError:  # another process finished the same entry first: use theirs if sound
            if damage(folder) is not None:
                raise
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return _load(folder)


# --- info and clear -----------------------------------------------------------------------------

def info(where: Path | None = None) -> dict:
    """Location (the one in use: see :func:`root`), entries per kind, their size [bytes] and the
    damaged ones (or from an older version, without ``digests.json``) of the cache."""
    base = Path(where) if where is not None else root()
    out = {"root": str(base), "exists": base.is_dir(), "env": ENV, "kinds": {}}
    for kind in KINDS:
        entries = sorted(p for p in (base / kind).glob("*") if p.is_dir() and not p.name.startswith(".")) \
            if (base / kind).is_dir() else []
        size = sum(f.stat().st_size for e in entries for f in e.rglob("*") if f.is_file())
        bad = [e.name for e in entries if damage(e) is not None]
        out["kinds"][kind] = {"entries": len(entries), "bytes": size, "damaged": bad}
    return out


def clear(where: Path | None = None) -> int:
    """Remove every entry (the ``net`` and ``routes`` folders), nothing else; returns how many."""
    base = Path(where) if where is not None else root()
    n = 0
    for kind in KINDS:
        folder = base / kind
        if folder.is_dir() and not folder.is_symlink():
            n += sum(1 for p in folder.iterdir() if not p.name.startswith(".") and p.is_dir())
            shutil.rmtree(folder)
    return n


__all__ = ["CacheWarning", "Entry", "ensure", "damage", "root", "preferred_root", "fallback_root",
           "info", "clear", "DIGESTS", "ENV"]
