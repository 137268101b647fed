"""The one SUMO driver: start libsumo, step the period, gather SUMO's messages, close.

Both the traffic layer (:func:`sbeh_yield.traffic.layer.run_traffic`) and the traffic-cost runs
(:func:`sbeh_yield.studies.costs.simulate`) run SUMO through :func:`run_sumo`; what differs
between them is an explicit option:

- ``extra_args``: more SUMO options (the tripinfo and emissions devices of the cost runs);
- ``end_early``: stop once SUMO expects no more vehicles (``getMinExpectedNumber() == 0``);
- ``fork``: libsumo steps in a forked copy of this process (same library, same arguments, no
  TraCI socket) while this one parses the output as it grows and, first, does what it was given
  to do meanwhile (``while_waiting``); libsumo holds the GIL while it steps, so a thread could
  not overlap with it. Without it SUMO steps here and the :class:`~sbeh_yield.traffic.layer.
  InstantReader` parses every ``poll_bytes``. Whether to fork is the caller's choice, made once
  (:func:`sbeh_yield.batch.run.fork_sumo`);
- ``emission_classes``: also return each vehicle type's emission class.

SUMO's warnings and errors go to a scratch ``--error-log`` (``--no-warnings false``: the option
hid teleports, emergency braking, vehicles SUMO refused to insert, unknown routes...), and the
process's stderr is pointed at a scratch file while libsumo runs, so thousands of SUMO lines are
not printed; :class:`SumoLog` counts them by kind and keeps the first few of each verbatim.

Any error SUMO raises while loading or running (an unknown vType, edge or route; a vehicle that
cannot be routed) becomes one :class:`~sbeh_yield.errors.InputError` line naming the SUMO file
that defines the item (found by its id in the scenario's files), the item and SUMO's own
message. libsumo's own exceptions hold SWIG pointers and cannot be pickled; none leaves here.

Traffic accounting at the end (``SumoRun.stats``): ``vehicles_loaded`` (SUMO read their
definition and their depart time came; ``vehicles_loaded_ahead``: read ahead of their later
departure, not counted), ``vehicles_inserted``, ``vehicles_not_inserted`` (the
difference: still waiting for a free place, ``vehicles_waiting_at_end``, or discarded by SUMO),
``vehicles_running_at_end``, ``teleports`` (and ``teleports_jam``/``_yield``/``_wrong_lane``),
``end_s_reached`` (the SUMO time at the end), per bump ``vehicles_on_bump_lanes_at_end``, and
``sumo_forked`` (SUMO stepped in a forked child).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Iterable

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.scenario import open_xml
from sbeh_yield.traffic import netprep
from sbeh_yield import lifeline

if TYPE_CHECKING:
    import pandas as pd

#: Simulated seconds between parsing rounds and progress reports.
CHUNK_S = 600.0
#: Lines of each kind of SUMO message kept verbatim in :class:`SumoLog`.
FIRST_PER_KIND = 3

_LEVEL = re.compile(r"^(Warning|Error|Fatal|Quitting)[^:]*:\s*(.*)$")
_QUOTED = re.compile(r"'[^']*'")
_NUMBER = re.compile(r"(?<![A-Za-z_])[-+]?\d+(\.\d+)?(e[-+]?\d+)?")
_TIME = re.compile(r",?\s*time[=:]\s*[-+0-9.e]+\.?\s*$")


@dataclass
class SumoLog:
    """SUMO's warnings and errors of one run.

    ``counts``: number of lines per kind (the message with quoted ids and numbers masked,
    ``"Error: Vehicle '…' will not be able to depart using the given velocity (slow lane
    ahead)"``); ``first``: the first ``FIRST_PER_KIND`` lines of each kind, verbatim; ``text``:
    the whole log (what a run writes as ``sumo.log``).
    """

    text: str = ""
    counts: dict[str, int] = field(default_factory=dict)
    first: dict[str, list[str]] = field(default_factory=dict)

    @classmethod
    def parse(cls, text: str) -> "SumoLog":
        """Count the lines of a SUMO ``--error-log`` by kind (continuation lines join their
        message)."""
        log = cls(text=text)
        for line in text.splitlines():
            m = _LEVEL.match(line.strip())
            if not m:
                continue
            kind = f"{m.group(1)}: {_mask(m.group(2))}"
            log.counts[kind] = log.counts.get(kind, 0) + 1
            keep = log.first.setdefault(kind, [])
            if len(keep) < FIRST_PER_KIND:
                keep.append(line.strip())
        return log

    @property
    def warnings(self) -> int:
        return sum(n for k, n in self.counts.items() if k.startswith("Warning"))

    @property
    def errors(self) -> int:
        return sum(n for k, n in self.counts.items() if not k.startswith("Warning"))

    def last_messages(self, n: int = 2) -> list[str]:
        """The last ``n`` messages of the log, without their level, oldest first."""
        out = []
        for line in reversed(self.text.splitlines()):
            m = _LEVEL.match(line.strip())
            if m and m.group(1) != "Quitting":
                out.append(m.group(2).strip())
                if len(out) == n:
                    break
        return out[::-1]

    def summary(self) -> dict:
        """Counts by kind (most frequent first) and the first lines of each, JSON-ready."""
        kinds = sorted(self.counts, key=lambda k: (-self.counts[k], k))
        return {"warnings": self.warnings, "errors": self.errors,
                "kinds": [{"kind": k, "count": self.counts[k], "first": self.first[k]}
                          for k in kinds]}


def _mask(message: str) -> str:
    """A message's kind: quoted ids -> '…', numbers -> N, a trailing ``time=...`` dropped."""
    text = _TIME.sub("", message.strip())
    text = _QUOTED.sub("'…'", text)
    return _NUMBER.sub("N", text).rstrip(" .!")


@dataclass
class SumoRun:
    """What one SUMO run returned: parsed detector records, the vehicle types SUMO loaded, its
    accounting and its log."""

    records: dict | None
    type_info: dict[str, tuple[str, float]]
    emission_classes: dict[str, str]
    stats: dict
    log: SumoLog


@dataclass(frozen=True)
class Sources:
    """Files an error is traced back to: SUMO inputs (searched for the failing id, as given by
    the user, not the prepared copies) and the file to blame when none defines it."""

    sumo_files: tuple[Path, ...]
    fallback: Path | None

    @classmethod
    def of(cls, scenario) -> "Sources":
        files = [*scenario.route_files, *scenario.additional_files]
        if scenario.sumo_config is not None:
            files.append(scenario.sumo_config)
        return cls(tuple(Path(f) for f in files),
                   scenario.sumo_config or scenario.toml_path)


def full_args(args: list[str], work: Path, extra_args: Iterable[str] = ()) -> list[str]:
    """SUMO's whole command line: ``args``, ``extra_args`` and the log options into ``work``."""
    return [*args, *extra_args, "--no-warnings", "false", "--error-log", str(work / "sumo.error.log"),
            "--log", str(work / "sumo.all.log")]


def bump_lanes(detectors: "pd.DataFrame | None") -> tuple[tuple[str, str], ...] | None:
    """``(bump_id, lane_id)`` of each detector (what the accounting at the end counts)."""
    if detectors is None:
        return None
    return tuple(zip(map(str, detectors["bump_id"]), map(str, detectors["lane_id"])))


def run_sumo(args: list[str], begin_s: float, end_s: float, *, reader, work: Path,
             sources: Sources, detectors: "pd.DataFrame | None" = None,
             extra_args: Iterable[str] = (), end_early: bool = False, poll_bytes: int = 0,
             emission_classes: bool = False, chunk_s: float = CHUNK_S,
             progress: Callable[[float, int], None] | None = None, fork: bool = False,
             while_waiting: Callable[[], None] | None = None) -> SumoRun:
    """Run SUMO (libsumo) over ``[begin_s, end_s)`` and read its detector output.

    Parameters
    ----------
    args : list of str
        SUMO's command line (:func:`sbeh_yield.traffic.layer.sumo_args`).
    begin_s, end_s : float
        The simulated period [s].
    reader : InstantReader
        Parses the instant-loop output, in this process.
    work : Path
        Scratch folder (the SUMO log and captured stderr go there).
    sources : Sources
        Where SUMO errors are traced back to.
    detectors : DataFrame, optional
        ``bump_id, lane_id`` per detector: vehicles on those lanes at the end are counted.
    extra_args : iterable of str
        More SUMO options.
    end_early : bool
        Stop when SUMO expects no more vehicles.
    poll_bytes : int
        A parsing round once this many bytes [B] of output are new.
    emission_classes : bool
        Also return ``vtype_id -> emission class``.
    chunk_s : float
        Simulated seconds [s] between parsing rounds and ``progress(sim_time_s, crossings)``.
    fork : bool
        Run libsumo in a forked child (:func:`_run_forked`) while this process calls
        ``while_waiting`` once, then parses the output as it grows. The caller makes sure a fork
        is safe here (:func:`fork_is_safe`). False: SUMO steps in this process.
    while_waiting : callable, optional
        With ``fork``: called once while SUMO runs; an exception it raises is ignored (what
        it prepares is done again, and fails again, where it is needed).

    Raises
    ------
    InputError
        SUMO could not load or run the scenario (one line: file, item, SUMO's message).
    """

    args = full_args(args, work, extra_args)
    netprep.sumo_home()
    session = _Session(args, float(begin_s), float(end_s), float(chunk_s), end_early,
                       bump_lanes(detectors), emission_classes, work / "sumo.error.log",
                       work / "sumo.stderr", sources)
    if fork:
        type_info, eclass, stats = _run_forked(session, reader, poll_bytes, progress, while_waiting)
    else:
        def chunk(t: float, _types: dict) -> None:
            reader.poll(min_bytes=poll_bytes)
            if progress is not None:
                progress(t, reader.count)

        type_info, eclass, stats = session.run(chunk)
        _release_freed_memory()  # what SUMO freed at close: room for the tables
    reader.poll(final=True)
    log = SumoLog.parse(_read_log(session.err_log))
    stats["sumo_warnings"], stats["sumo_errors"] = log.warnings, log.errors
    stats["sumo_forked"] = bool(fork)
    return SumoRun(reader.result(), type_info, eclass, stats, log)


@dataclass(frozen=True)
class _Session:
    """One libsumo session: start, step the period in chunks, count, close (in this process
    or in a forked child); SUMO's errors come out as :class:`InputError`."""

    args: list
    begin_s: float
    end_s: float
    chunk_s: float
    end_early: bool
    bump_lanes: tuple[tuple[str, str], ...] | None  #: (bump_id, lane_id) of each detector
    emission_classes: bool
    err_log: Path
    stderr_file: Path
    sources: Sources

    def run(self, on_chunk: Callable[[float, dict], None]) -> tuple[dict, dict, dict]:
        """``(type_info, emission_classes, stats)``; ``on_chunk(t, type_info)`` after each chunk."""
        import libsumo

        type_info: dict[str, tuple[str, float]] = {}
        eclass: dict[str, str] = {}
        quiet = _Quiet(self.stderr_file)
        try:
            with quiet:
                libsumo.start(self.args)
        except Exception as err:  # libsumo's TraCIException / FatalTraCIError
            raise sumo_error(err, _read_log(self.err_log), self.sources, when="loading") from None
        try:
            t = self.begin_s
            while t < self.end_s:
                t = min(t + self.chunk_s, self.end_s)
                with quiet:
                    libsumo.simulationStep(t)
                _update_types(libsumo, type_info)
                on_chunk(t, type_info)
                if self.end_early and libsumo.simulation.getMinExpectedNumber() <= 0:
                    break
            _update_types(libsumo, type_info)
            stats = _accounting(libsumo, self.bump_lanes)
            if self.emission_classes:
                eclass = {tid: libsumo.vehicletype.getEmissionClass(tid)
                          for tid in libsumo.vehicletype.getIDList()}
        except Exception as err:
            if not _from_sumo(err):
                raise
            failed = (err, f"t = {_sumo_time(libsumo):g} s")
        else:
            failed = None
        finally:
            with quiet:
                libsumo.close()  # flushes the output and the log
        if failed is not None:  # the log, flushed at close, often holds the cause
            raise sumo_error(failed[0], _read_log(self.err_log), self.sources,
                             when=failed[1]) from None
        return type_info, eclass, stats


#: Seconds between looks at the output while a forked SUMO runs.
FORK_POLL_S = 0.05


def _run_forked(session: _Session, reader, poll_bytes: int,
                progress: Callable[[float, int], None] | None,
                while_waiting: Callable[[], None] | None) -> tuple[dict, dict, dict]:
    """:meth:`_Session.run` in a forked child; meanwhile ``while_waiting()``, then parse the
    output as it grows. Raises what the child raised; a child that dies without a result
    (killed, out of memory, a crash inside SUMO) is a RuntimeError with its exit code."""
    proc, recv = fork_session(session)
    try:
        if while_waiting is not None:
            try:
                while_waiting()
            except Exception:  # only a head start: the real step does it again and says why
                pass
        while True:
            if not recv.poll(FORK_POLL_S):
                reader.poll(min_bytes=poll_bytes)
                continue
            try:
                kind, value = recv.recv()
            except EOFError:
                break
            if kind == "done":
                return value
            if kind == "error":
                raise value
            reader.poll(min_bytes=poll_bytes)
            if progress is not None:
                progress(value, reader.count)
        proc.join()
        raise RuntimeError(f"the SUMO process ended without a result (exit code {proc.exitcode})")
    finally:
        recv.close()
        if proc.is_alive():
            proc.kill()
        proc.join()


def fork_session(session: _Session):
    """``(process, receiving end)`` of a forked child running ``session`` (:func:`_session_child`)."""
    import multiprocessing

    ctx = multiprocessing.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)
    sys.stdout.flush()
    sys.stderr.flush()  # the child flushes the buffers it inherits when it ends
    proc = ctx.Process(target=_session_child, args=(send, session, os.getpid()), daemon=True,
                       name="sbeh-yield-sumo")
    proc.start()
    send.close()
    return proc, recv


def fork_is_safe() -> bool:
    """True with the fork start method, this the only Python thread (a fork copies only the
    calling thread: another could hold a lock) and not a daemonic process (a worker, which may
    not start children)."""
    import multiprocessing
    import threading

    return (threading.active_count() == 1 and threading.current_thread() is threading.main_thread()
            and "fork" in multiprocessing.get_all_start_methods()
            and not multiprocessing.current_process().daemon)


def _session_child(conn, session: _Session, parent_pid: int | None = None) -> None:
    """The forked SUMO: run the session, send each chunk's time and the result (or the error)."""
    import signal


    lifeline.die_with_parent(os.getppid() if parent_pid is None else parent_pid)  # no orphan after a kill -9
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # the parent kills it; no Python handler
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the parent, which ends it
    try:
        result = session.run(lambda t, _types: conn.send(("chunk", t)))
    except BaseException as err:
        # the error alone: its chain holds libsumo's exception (SWIG pointers), which a pickler
        # that keeps chains and tracebacks (tblib's, installed by Dask) cannot take
        err.__context__ = err.__cause__ = err.__traceback__ = None
        try:
            conn.send(("error", err))
        except Exception:  # not picklable: its text
            conn.send(("error", RuntimeError(f"{type(err).__name__}: {err}")))
    else:
        conn.send(("done", result))
    finally:
        conn.close()


def _sumo_time(libsumo) -> float:
    """SUMO's clock [s] (NaN if SUMO cannot tell)."""
    try:
        return float(libsumo.simulation.getTime())
    except Exception:  # SUMO is in an error state
        return float("nan")


def _from_sumo(err: BaseException) -> bool:
    """An exception libsumo raised (its types hold SWIG pointers: not picklable)."""
    return type(err).__module__.split(".")[0] == "libsumo"


def _accounting(libsumo, bump_lanes: Iterable[tuple[str, str]] | None) -> dict:
    """Vehicles loaded, inserted, left over, teleported; vehicles on each bump's lanes now."""
    def stat(key: str) -> int:
        return int(float(libsumo.simulation.getParameter("", f"stats.{key}")))

    running, waiting = stat("vehicles.running"), stat("vehicles.waiting")
    # SUMO reads route files ahead (--route-steps): vehicles loaded that depart after the end
    ahead = len(libsumo.vehicle.getLoadedIDList()) - running - waiting
    out = {"vehicles_loaded": stat("vehicles.loaded") - ahead,
           "vehicles_loaded_ahead": ahead,
           "vehicles_inserted": stat("vehicles.inserted"),
           "vehicles_running_at_end": running, "vehicles_waiting_at_end": waiting,
           "teleports": stat("teleports.total"), "teleports_jam": stat("teleports.jam"),
           "teleports_yield": stat("teleports.yield"),
           "teleports_wrong_lane": stat("teleports.wrongLane"),
           "end_s_reached": float(libsumo.simulation.getTime())}
    out["vehicles_not_inserted"] = out["vehicles_loaded"] - out["vehicles_inserted"]
    out["vehicles_discarded"] = out["vehicles_not_inserted"] - out["vehicles_waiting_at_end"]
    on_bump: dict[str, int] = {}
    for bump_id, lane_id in bump_lanes or ():
        on_bump[bump_id] = on_bump.get(bump_id, 0) + int(
            libsumo.lane.getLastStepVehicleNumber(lane_id))
    out["vehicles_on_bump_lanes_at_end"] = on_bump
    return out


def _update_types(libsumo, type_info: dict) -> None:
    """Add vClass and length of vehicle types SUMO has loaded since the last call."""
    for tid in libsumo.vehicletype.getIDList():
        if tid not in type_info:
            type_info[tid] = (libsumo.vehicletype.getVehicleClass(tid),
                              libsumo.vehicletype.getLength(tid))


def _release_freed_memory() -> None:
    """Return the C heap's free pages to the system (glibc ``malloc_trim``; else nothing)."""
    try:
        ctypes.CDLL(None).malloc_trim(0)
    except (OSError, AttributeError):
        pass


def _read_log(path: Path) -> str:
    try:
        return Path(path).read_text(errors="replace")
    except OSError:
        return ""


class _Quiet:
    """Point the process's stderr (fd 2, where libsumo prints every message) at a file while
    libsumo runs; the messages are read from SUMO's ``--error-log`` instead."""

    def __init__(self, path: Path):
        self.path, self._saved = Path(path), None

    def __enter__(self):
        with contextlib.suppress(OSError, ValueError):
            sys.stderr.flush()
            self._saved = os.dup(2)
            fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
            os.dup2(fd, 2)
            os.close(fd)
        return self

    def __exit__(self, *exc):
        if self._saved is not None:
            os.dup2(self._saved, 2)
            os.close(self._saved)
            self._saved = None
        return False


# --- SUMO errors as input errors ---------------------------------------------------------------

_ITEM = re.compile(r"\b(vehicle|flow|trip|route|vType|vehicle type|type|edge|lane|stop|"
                   r"busStop|person|container|distribution|detector)\s+'([^']+)'", re.I)


def sumo_error(err: BaseException, log_text: str, sources: Sources, when: str) -> InputError:
    """One-line :class:`InputError` for an error SUMO raised: the file defining the failing
    item (searched by id in ``sources``), the item, SUMO's message (the exception's, with the
    log's last two messages beside it: SUMO often logs the cause, "No connection between
    edge...", and raises only "Vehicle 'x' has no valid route")."""
    message = " ".join(str(err.args[0] if getattr(err, "args", None) else err).split())
    logged = [m.rstrip(".") for m in SumoLog.parse(log_text).last_messages(2)]
    logged = [m for m in logged if m not in message]
    if logged and (not message or "loading" in message.lower() and len(message) < 60):
        message = "; ".join(logged)
    elif logged:  # SUMO logged the cause before raising
        message = f"{message.rstrip('.')} (SUMO's last messages: {'; '.join(logged)})"
    items = _ITEM.findall(message)
    where, item = None, None
    for mention in (False, True):  # an item some file defines first, then one it mentions
        for kind, ident in items:
            found = locate(ident, sources.sumo_files, mention=mention)
            if found is not None:
                where, item = found, f"{kind.lower()} {ident!r}"
                break
        if where is not None:
            break
    if item is None and items:
        item = f"{items[0][0].lower()} {items[0][1]!r}"
    what = ("SUMO could not start the scenario" if when == "loading"
            else f"SUMO failed running the scenario (at {when})")
    return InputError(f"{what}: {message}", file=where or sources.fallback, field=item)


def locate(ident: str, files: Iterable[Path], mention: bool = False) -> Path | None:
    """The first file defining ``id="ident"`` (or the flow ``ident`` minus a ``.N`` suffix);
    with ``mention``, the first naming it in an edge list or ``from``/``to``."""

    cands = [ident]
    if re.search(r"\.\d+$", ident):
        cands.append(ident.rsplit(".", 1)[0])
    if mention:
        pats = [re.compile(rb'(edges|from|to)="([^"]*\s)?' + re.escape(ident.encode())
                           + rb'(\s[^"]*)?"')]
    else:
        pats = [re.compile(rb'\bid="' + re.escape(c.encode()) + rb'"') for c in cands]
    texts = {}
    for f in files:
        try:
            with open_xml(f) as fh:
                texts[f] = fh.read()
        except OSError:
            continue
    for pat in pats:
        for f, data in texts.items():
            if pat.search(data):
                return Path(f)
    return None


__all__ = ["run_sumo", "fork_is_safe", "SumoRun", "SumoLog", "Sources", "sumo_error", "locate", "CHUNK_S"]
