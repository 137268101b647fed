"""SUMO started at once: the last SUMO launch of the same run, again, while the run gets ready.

Before ``sbeh-yield run`` can give SUMO its command line it spends about a second on Python,
pandas, reading and checking the scenario and finding its prepared network in the cache (on
a one-hour city scenario that is 5-9 % of the whole run). The program keeps the command line
of its first SUMO launch, with the files it wrote for it (the detectors), per scenario folder
and period, in the cache (``launch/<key>.json``). The next ``sbeh-yield run`` with the same key
starts SUMO with that command line in a forked child straight after parsing its arguments
(:func:`start`); the traffic layer adopts the child (:func:`claim`) only when

- the command line it has just computed is the same, its scratch folder aside (so the same
  seed, period, options, and the same content-addressed prepared network, routes and cleaned
  configuration: their paths name their content),
- the files it would write for SUMO have the same bytes, and
- this process built, repaired or rewrote nothing in the cache (else SUMO may have read a file
  before it was mended).

Otherwise the child is killed and SUMO starts as usual. An adopted child is the SUMO run the
layer would have started, started earlier: the results are the same (tested). The child dies
with the program (``PR_SET_PDEATHSIG``; killed at exit when not adopted) and its scratch folder
is removed. Off with ``SBEH_YIELD_PRELAUNCH=0``, under a pool or the collector, on one core,
and outside the ``sbeh-yield`` program (:func:`arm`: tests and notebooks calling ``main`` do not
fork).
"""

from __future__ import annotations

import atexit
import json
import logging
import os
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

#: Environment variable: ``0`` turns prelaunching off.
ENV = "SBEH_YIELD_PRELAUNCH"
#: Stands for the scratch folder in a kept command line.
WORK = "{work}"
#: Format of the kept launch (older records are not used).
VERSION = 1

log = logging.getLogger(__name__)


@dataclass
class Started:
    """A SUMO child started by :func:`start`: its process, the receiving end of its pipe, its
    scratch folder and the launch record it runs."""

    proc: object
    conn: object
    work: Path
    record: dict
    t0: float = 0.0  #: time.monotonic() at the start


@dataclass
class _State:
    armed: bool = False
    key: str | None = None
    started: Started | None = None
    remembered: bool = False


_STATE = _State()


def arm() -> None:
    """Allow prelaunching in this process (the ``sbeh-yield`` program does, before ``main``)."""
    _STATE.armed = True


def launch_key(scenario_dir: str | Path, **choices) -> str:
    """Key of a run's first SUMO launch: the scenario folder and the options that choose it."""
    from sbeh_yield.hashing import text_digest

    folder = Path(scenario_dir).resolve()
    return text_digest(json.dumps({"v": VERSION, "scenario": str(folder), **choices},
                                  sort_keys=True, default=str))[:32]


def _record_path(key: str) -> Path:
    from sbeh_yield.traffic import cache

    return cache.root() / cache.LAUNCHES / f"{key}.json"


def _usable() -> bool:
    """Armed and not turned off (whether this process may fork SUMO at all, the caller asks:
    :func:`sbeh_yield.traffic.driver.prelaunch_sumo`)."""
    return _STATE.armed and os.environ.get(ENV, "1") != "0"


def start(key: str, child) -> None:
    """Start the SUMO launch kept for ``key`` in a forked child, if there is one and it may run.

    ``child(conn, record, work)`` runs it there (:func:`sbeh_yield.traffic.driver.prelaunched_child`:
    the kept files into the scratch folder ``work``, then the kept session, its messages on ``conn``).
    """
    _STATE.key = key if _STATE.armed else None
    if not _usable():
        return
    try:
        record = json.loads(_record_path(key).read_text())
        if record.get("v") != VERSION:
            raise ValueError("another format")
    except (OSError, ValueError):
        return
    import multiprocessing

    work = Path(tempfile.mkdtemp(prefix="sbeh-traffic-"))
    ctx = multiprocessing.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)
    sys.stdout.flush()
    sys.stderr.flush()
    proc = ctx.Process(target=_in_child, args=(child, send, record, str(work)), daemon=True,
                       name="sbeh-yield-sumo")
    proc.start()
    send.close()
    _STATE.started = Started(proc, recv, work, record, time.monotonic())
    atexit.register(_discard)


def _in_child(child, conn, record: dict, work: str) -> None:
    import signal

    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # the parent kills it; no Python handler
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the parent, which ends it
    _die_with_parent()
    child(conn, record, work)


def _die_with_parent() -> None:
    """Linux: this process gets SIGKILL when its parent dies (no orphaned SUMO)."""
    try:
        import ctypes
        import signal

        ctypes.CDLL(None).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # pragma: no cover - not Linux
        pass


def _files(work: Path) -> dict[str, str]:
    """The files the run wrote into its scratch folder for SUMO, the folder as :data:`WORK`."""
    w = str(work)
    return {p.name: p.read_text().replace(w, WORK) for p in sorted(Path(work).iterdir()) if p.is_file()}


def claim(spec: dict, work: Path) -> Started | None:
    """The prelaunched child if it runs exactly the session ``spec`` describes
    (:func:`sbeh_yield.traffic.driver.session_spec`) with the files now in ``work`` (and no cache
    entry was built or mended in this process); else it is killed and None."""
    started = _STATE.started
    if started is None:
        return None
    _STATE.started = None
    from sbeh_yield.traffic import cache

    rec = started.record
    if cache.writes():
        why = "the cache was written in this run"
    elif {"args": rec["args"], "session": rec["session"]} != spec:
        why = "another SUMO command line"
    elif rec["files"] != _files(work):
        why = "other detectors"
    else:
        log.info("SUMO prelaunched: adopted (it started %s s before the run was ready)",
                 f"{_age_s(started):.2f}")
        return started
    log.info("SUMO prelaunched: discarded (%s)", why)
    _end(started)
    return None


def remember(spec: dict, work: Path) -> None:
    """Keep the first SUMO launch of an armed run (its session ``spec`` and the files in
    ``work``) for its key (atomically; best effort)."""
    if _STATE.key is None or _STATE.remembered:
        return
    _STATE.remembered = True
    try:
        record = {"v": VERSION, **spec, "files": _files(work)}
        path = _record_path(_STATE.key)
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        try:
            with os.fdopen(fd, "w") as fh:
                json.dump(record, fh)
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
    except (OSError, ValueError):
        pass


def _end(started: Started) -> None:
    """Kill a child that is not used and remove its scratch folder."""
    try:
        if started.proc.is_alive():
            started.proc.kill()
        started.proc.join()
        started.conn.close()
    except (OSError, ValueError, AssertionError):
        pass
    shutil.rmtree(started.work, ignore_errors=True)


def release(started: Started) -> None:
    """After an adopted child's run: remove its scratch folder (its process has been joined)."""
    shutil.rmtree(started.work, ignore_errors=True)


def discard(why: str = "not claimed") -> None:
    """End a child not claimed (yet): at exit, or once the run knows no SUMO runs in this process."""
    started, _STATE.started = _STATE.started, None
    if started is not None:
        log.info("SUMO prelaunched: discarded (%s)", why)
        _end(started)


def _age_s(started: Started) -> float:
    """Seconds since the child was started."""
    return time.monotonic() - started.t0


def _discard() -> None:
    discard()


__all__ = ["WORK", "arm", "start", "claim", "discard", "release", "remember", "launch_key", "Started", "ENV"]
