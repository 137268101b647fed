"""A cache that cannot lie: content-addressed folders whose every file is checked on use.

Each cache **entry** is a folder (``<root>/<kind>/<key>/``) built in a temporary folder beside
it and renamed into place, with ``digests.json`` written last: the SHA-256 and size of every
file the builder made. Using an entry checks every file against that record; a missing,
truncated or edited file, or a missing or unreadable ``digests.json``, makes the entry
**damaged**: it is removed and built again, with one :class:`CacheWarning` line. An entry's
:attr:`Entry.digest` (a SHA-256 over its file digests) names the content a run used, so a
unit key that includes it changes whenever the content would.

The cache keeps a **manifest of its own** (``<root>/.sbeh-yield-entries/<kind>/<key>.<digest>``,
one empty file per entry, written before the entry is moved into place): an entry is used only
when its digest is one the product recorded for it, so an entry whose files and ``digests.json``
were both edited (a configuration given ``--summary-output /elsewhere.xml``) is discarded and
rebuilt before SUMO reads it. :func:`clear` removes only recorded entries (their recorded files),
and only in a folder holding this product's ``CACHEDIR.TAG`` and manifest; any other folder is
refused.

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
from sbeh_yield.errors import InputError

#: Name of the record written last into every entry.
DIGESTS = "digests.json"
#: Part of every entry's key: code writing another layout (older versions, other branches
#: sharing ``~/.cache``) never meets these entries under the same name.
LAYOUT = "verified-2"
#: Environment variable overriding the cache root.
ENV = "SBEH_YIELD_CACHE"
#: Kinds of entries (subfolders of the root): bump-split networks, remapped route and additional
#: files, the cleaned SUMO configurations (:func:`sbeh_yield.inputs.sumocfg.run_config`), the
#: installed SUMO's option template (:func:`sbeh_yield.inputs.sumocfg.sumo_template`), routes
#: sampled to a scenario's ``[demand]`` counts (:mod:`sbeh_yield.traffic.counted_routes`).
KINDS = ("net", "routes", "sumocfg", "template", "demand")
#: The manifest: one file ``<kind>/<key>.<entry digest>`` per entry this product built.
RECORDS = ".sbeh-yield-entries"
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


#: Set by the process that warned about an unusable cache folder (``{wanted: fallback}``, JSON):
#: its workers (pool, Dask-local, which inherit the environment) use the same fallback without
#: warning again, so a run says it once, not once per process.
NOTED_ENV = "SBEH_YIELD_CACHE_FALLBACK_NOTED"


@functools.lru_cache(maxsize=16)
def _usable_root(want: str | None) -> Path:
    reason = "no home folder" if want is None else writable_reason(Path(want))
    if reason is None:
        return Path(want)
    try:
        noted = json.loads(os.environ.get(NOTED_ENV, "{}"))
    except ValueError:
        noted = {}
    known = noted.get(want or "") if isinstance(noted, dict) else None
    if isinstance(known, str) and writable_reason(Path(known)) is None and _private(Path(known)):
        return Path(known)  # the run's parent process said it already
    fallback = fallback_root()
    if writable_reason(fallback) is not None or not _private(fallback):
        fallback = Path(tempfile.mkdtemp(prefix="sbeh-yield-cache-"))
    warn(f"cannot use the cache folder {want or '~/.cache/sbeh-yield'} ({reason}); "
         f"using {fallback} (set {ENV} to choose another)")
    os.environ[NOTED_ENV] = json.dumps({**(noted if isinstance(noted, dict) else {}), want or "": str(fallback)})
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
        (path / RECORDS).mkdir(exist_ok=True)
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
    if not _recorded(folder, _load(folder).digest):
        return "its content is not what this product recorded for it"
    return None


def _record_path(folder: Path, digest: str) -> Path:
    """The manifest file of the entry ``<root>/<kind>/<key>`` with content ``digest``."""
    folder = Path(folder)
    return folder.parent.parent / RECORDS / folder.parent.name / f"{folder.name}.{digest}"


def _recorded(folder: Path, digest: str) -> bool:
    return _record_path(folder, digest).is_file()


def _unrecord(folder: Path) -> None:
    """Forget every digest recorded for the entry at ``folder``."""
    records = Path(folder).parent.parent / RECORDS / Path(folder).parent.name
    if records.is_dir():
        for p in records.glob(f"{Path(folder).name}.*"):
            p.unlink(missing_ok=True)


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


def discard(folder: Path, why: str) -> None:
    """Remove the entry at ``folder`` and forget its recorded digests, with one
    :class:`CacheWarning` (a recorded entry its user found wrong: it is built again on next use)."""
    warn(f"damaged cache entry ({why}); removed and rebuilt", folder)
    _remove(Path(folder))
    _unrecord(Path(folder))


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
        _unrecord(folder)
    folder.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}.", suffix=".part", dir=folder.parent))
    try:
        meta = build(tmp) or {}
        (tmp / DIGESTS).write_text(json.dumps(_record(tmp, meta), indent=1, sort_keys=True))
        mark = _record_path(folder, _load(tmp).digest)  # recorded before it can be used
        mark.parent.mkdir(parents=True, exist_ok=True)
        mark.touch()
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

def current_root() -> Path:
    """The cache folder a run would use now, found without creating or tagging anything: the
    preferred folder if it exists and is writable, else the temporary fallback if it exists,
    else the preferred one (not created yet)."""
    want = preferred_root()
    if want is not None and want.is_dir() and os.access(want, os.W_OK | os.X_OK):
        return want
    fallback = fallback_root()
    if fallback.is_dir():
        return fallback
    return want if want is not None else fallback


def info(where: Path | None = None) -> dict:
    """Location (see :func:`current_root`), entries per kind, their size [bytes] and the damaged
    ones (edited, unrecorded, or from an older version) of the cache. Creates nothing."""
    base = Path(where) if where is not None else current_root()
    out = {"root": str(base), "exists": base.is_dir(), "env": ENV, "kinds": {}}
    for kind in KINDS:
        entries = sorted(p for p in (base / kind).glob("*") if p.is_dir() and not p.name.startswith(".")) \
            if (base / kind).is_dir() else []
        size = sum(f.stat().st_size for e in entries for f in e.rglob("*") if f.is_file())
        bad = [e.name for e in entries if damage(e) is not None]
        out["kinds"][kind] = {"entries": len(entries), "bytes": size, "damaged": bad}
    return out


def is_ours(base: Path) -> str | None:
    """None if ``base`` is a cache folder this product made (its ``CACHEDIR.TAG`` and manifest
    folder are there), else why not."""
    tag = base / TAG_NAME
    try:
        ours = tag.is_file() and not tag.is_symlink() and "sbeh-yield" in tag.read_text(errors="replace")
    except OSError:
        ours = False
    if not ours:
        return f"no {TAG_NAME} of sbeh-yield"
    records = base / RECORDS
    if not records.is_dir() or records.is_symlink():
        return f"no {RECORDS} manifest"
    return None


def clear(where: Path | None = None) -> int:
    """Remove the entries this product recorded in its manifest (each entry's recorded files,
    then its folder if empty) and its own leftovers (``.part`` builds, ``.damaged-`` entries);
    nothing else. Returns how many entries were removed. A folder that is not this product's
    cache (:func:`is_ours`) is refused with an :class:`~sbeh_yield.errors.InputError`."""

    base = Path(where) if where is not None else current_root()
    if not base.exists():
        return 0
    why = is_ours(base)
    if why is not None:
        raise InputError(f"not an sbeh-yield cache ({why}); nothing removed (set {ENV} to the cache "
                         "folder, or remove the folder yourself)", file=base)
    n = 0
    for kind in KINDS:
        records = base / RECORDS / kind
        folder = base / kind
        if records.is_dir() and folder.is_dir() and not folder.is_symlink():
            keys = {p.name.split(".", 1)[0] for p in records.iterdir() if "." in p.name}
            for key in sorted(keys):
                entry = folder / key
                if entry.is_dir() and not entry.is_symlink():
                    n += _remove_recorded(entry)
                _unrecord(entry)
            for p in folder.iterdir():  # this product's leftovers: killed builds, damaged entries
                mine = (p.name.startswith(".") and p.name.endswith(".part")
                        and p.name[1:].split(".", 1)[0] in keys | _keys_like(p)) \
                    or (p.name.startswith(".damaged-") and _keys_like(p))
                if mine and p.is_dir() and not p.is_symlink():
                    shutil.rmtree(p, ignore_errors=True)
        _rmdir_empty(folder)
    return n


def _keys_like(p: Path) -> set:
    """The entry key in a leftover's name when it looks like one of this product's (hex)."""
    name = p.name.removeprefix(".damaged-").lstrip(".")
    head = name.split(".", 1)[0].split("-", 1)[0]
    return {head} if len(head) >= 16 and all(c in "0123456789abcdef" for c in head) else set()


def _remove_recorded(entry: Path) -> int:
    """Delete the files ``digests.json`` lists (and itself) inside ``entry``, then empty folders;
    1 if the entry folder is gone."""
    try:
        files = list(json.loads((entry / DIGESTS).read_text()).get("files", {}))
    except (OSError, ValueError, AttributeError):
        files = []
    inside = entry.resolve()
    for name in [*files, DIGESTS]:
        p = entry / name
        try:
            if p.resolve().is_relative_to(inside) and p.resolve() != inside and (p.is_file() or p.is_symlink()):
                p.unlink()
        except OSError:
            pass
    for d in sorted((d for d in entry.rglob("*") if d.is_dir() and not d.is_symlink()), reverse=True):
        _rmdir_empty(d)
    _rmdir_empty(entry)
    return 0 if entry.exists() else 1


def _rmdir_empty(folder: Path) -> None:
    try:
        folder.rmdir()
    except OSError:
        pass


__all__ = ["CacheWarning", "Entry", "ensure", "damage", "root", "preferred_root", "fallback_root",
           "current_root", "info", "clear", "discard", "is_ours", "DIGESTS", "ENV", "RECORDS"]
