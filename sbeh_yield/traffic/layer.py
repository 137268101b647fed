"""The traffic layer: SUMO (libsumo, in process) with bumps in, crossings and axles out.

Each (bump, lane) carries an ``instantInductionLoop`` at the bump's leading edge. SUMO writes
one record when a vehicle's front bumper enters it (interpolated within the step), one per
step while the vehicle is over it (``stay``, with that step's speed) and one when its rear
bumper leaves (interpolated). With SUMO's default Euler update the speed is constant within a
step, so these records give the front bumper's position past the bump as an exact piecewise
linear function of time between entry and leave (piecewise quadratic with
``--step-method.ballistic``, read from the scenario's SUMO configuration). An axle ``d``
metres behind the front bumper reaches the bump when that position equals ``d``; inverting it
gives every axle's arrival time and speed at sub-step precision with no Python call per
vehicle or per step. The crossing time of a vehicle is the arrival of its front axle.

SUMO itself runs through :func:`sbeh_yield.traffic.driver.run_sumo` (shared with the
traffic-cost runs): its log, its traffic accounting and its errors as input errors.

Time base: SUMO's instant loops and FCD; SUMO's E1 loops report the same entry one step later
(tested). Counts per (bump, lane) equal an E1 loop's ``nVehEntered`` at the same place.

The records are parsed incrementally while SUMO runs (:func:`parse_records`: vectorized over
the bytes, quote positions and Arrow casts rather than a regular expression, for speed:
benchmarks/README.md). Finished crossings go to a scratch file; the tables are built once,
after SUMO has closed and its freed heap has gone back to the system, so the peak memory does
not grow with the period. Where the caller asks for it (``fork_sumo``), libsumo steps in a
forked child and this process parses on the other core meanwhile
(:func:`sbeh_yield.traffic.driver.run_sumo`).

Speed: ``benchmarks/traffic.py`` measures the layer against the plain ``sumo`` binary; its figures
are in benchmarks/README.md.
"""

from __future__ import annotations

import html
import math
import pickle
import shutil
import time as _time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc

from sbeh_yield import lifeline
from sbeh_yield.traffic import netprep
from sbeh_yield.inputs.validate import check_period, check_seed
from sbeh_yield.inputs.vehicles import classify
from sbeh_yield.inputs import vehicles
from sbeh_yield.inputs.sumocfg import run_config
from sbeh_yield.traffic import driver

#: Simulated seconds between progress reports.
CHUNK_S = 600.0
#: New output [bytes] that makes a parsing round (about 1,800 records; the rest at the end).
POLL_BYTES = 1 << 18
#: Axles beyond the last record (vehicle left the network on the bump) move at least this [m/s].
MIN_EXTRAPOLATION_SPEED_MPS = 0.1


@dataclass
class TrafficResult:
    """Crossings and axles of one run, plus run statistics."""

    crossings: pd.DataFrame
    axles: pd.DataFrame
    seed: int
    begin_s: float
    end_s: float
    vehicles_inserted: int
    teleports: int
    wall_s: float
    prepared_key: str
    stats: dict = field(default_factory=dict)
    #: SUMO's warnings and errors of the run (:class:`sbeh_yield.traffic.driver.SumoLog`:
    #: ``text`` is what a run writes as ``sumo.log``, ``summary()`` the counts by kind).
    sumo_log: object = None


# --- the SUMO run ----------------------------------------------------------------------------

def write_detectors(detectors: pd.DataFrame, path: Path, out_file: Path,
                    e1_file: Path | None = None) -> Path:
    """Additional file with one instantInductionLoop per (bump, lane) (and E1 loops if asked)."""
    root = ET.Element("additional")
    for d in detectors.itertuples():
        ET.SubElement(root, "instantInductionLoop", id=d.det_id, lane=d.lane_id,
                      pos=f"{d.pos_m:.6f}", file=str(out_file))
        if e1_file is not None:
            ET.SubElement(root, "inductionLoop", id=f"e1_{d.det_id}", lane=d.lane_id,
                          pos=f"{d.pos_m:.6f}", period="1000000", file=str(e1_file))
    ET.ElementTree(root).write(path)
    return path


def sumo_args(scenario, prepared, seed: int, begin_s: float, end_s: float,
              extra_additionals: tuple[Path, ...] = ()) -> list[str]:
    """Command line for ``sumo`` (binary or libsumo) on the prepared network."""

    args = ["sumo"]
    config = run_config(getattr(scenario, "sumo_options", {}))  # the configuration, cleaned
    if config is not None:
        args += ["-c", str(config)]
    adds = [str(p) for p in (*prepared.additional_files, *extra_additionals)]
    args += ["--net-file", str(prepared.net_file),
             "--route-files", ",".join(str(p) for p in prepared.route_files),
             "--additional-files", ",".join(adds),
             "--begin", repr(float(begin_s)), "--end", repr(float(end_s)),
             "--seed", str(int(seed)), "--precision", "6",
             "--no-step-log", "true", "--verbose", "false", "--duration-log.disable", "true"]
    return args


def run_traffic(scenario, seed: int, *, progress: Callable[[float, int], None] | None = None,
                begin_s: float | None = None, end_s: float | None = None, classes=None,
                e1_file: Path | None = None, cache_dir: Path | None = None,
                fork_sumo: bool = False, while_waiting: Callable[[], None] | None = None
                ) -> TrafficResult:
    """Simulate ``scenario`` with ``seed`` and return every crossing and axle.

    Parameters
    ----------
    scenario : Scenario
        From :func:`sbeh_yield.inputs.scenario.load_scenario`.
    seed : int
        SUMO's ``--seed`` and the seed of the per-vehicle mass draws.
    progress : callable, optional
        Called as ``progress(sim_time_s, crossings_so_far)`` every ``CHUNK_S`` simulated seconds.
    begin_s, end_s : float, optional
        Override the scenario's simulated period [s].
    classes : dict, optional
        Vehicle classes (default: :func:`sbeh_yield.inputs.vehicles.load_vehicle_classes`).
    e1_file : Path, optional
        Also put an E1 induction loop at every detector and write its output here (for tests).
    fork_sumo : bool
        libsumo steps in a forked copy of this process while this one parses its output (the
        batch chooses it once, :func:`sbeh_yield.batch.run.fork_sumo`; the caller makes sure a
        fork is safe, :func:`sbeh_yield.traffic.driver.fork_is_safe`). False: SUMO steps here.
    while_waiting : callable, optional
        With ``fork_sumo``: work done once while SUMO runs (the batch loads the harvest's
        kernels there); its errors are ignored.

    Notes
    -----
    SUMO starts from an empty network at ``begin_s`` (vehicles that departed earlier are not
    loaded). The period's end: a crossing belongs to the run when its first axle reached the
    bump before ``end_s``; it is harvested whole, its later axles included even when they
    arrive after ``end_s`` (those of a vehicle still on the bump at the end are extrapolated
    at its last speed); crossings whose front bumper but not yet first axle passed the bump
    before ``end_s`` are dropped and counted (``stats["crossings_after_end"]``).
    ``stats`` also holds SUMO's traffic accounting (:mod:`sbeh_yield.traffic.driver`) and
    ``depart_speed_capped`` (fixed depart speeds lowered by the network preparation).
    """

    seed = check_seed(seed)
    begin, end = check_period(scenario.begin_s if begin_s is None else begin_s,
                              scenario.end_s if end_s is None else end_s)
    classes = vehicles.load_vehicle_classes() if classes is None else classes
    t0 = _time.perf_counter()
    prepared = netprep.prepare(scenario, cache_dir)
    work = lifeline.mkdtemp("traffic")
    try:
        out_file = work / "instant.xml"
        det_file = write_detectors(prepared.detectors, work / "detectors.add.xml", out_file,
                                   e1_file)
        stations = station_meandata(scenario, work, classes, prepared.pieces)
        args = sumo_args(scenario, prepared, seed, begin, end, (det_file,) + stations)
        reader = InstantReader(out_file, prepared.detectors, spill=work / "crossings.pkl")
        run = driver.run_sumo(args, begin, end, reader=reader, work=work,
                              sources=driver.Sources.of(scenario), detectors=prepared.detectors,
                              poll_bytes=POLL_BYTES, chunk_s=CHUNK_S, progress=progress,
                              fork=fork_sumo, while_waiting=while_waiting)
        station_counts = read_station_meandata(work, prepared.pieces) if stations else []
    finally:
        shutil.rmtree(work, ignore_errors=True)
    tables = build_tables(run.records, scenario, classes, seed, run.type_info)
    run.records = None
    crossings, axles, after_end = drop_after_end(*tables, end)
    stats = {"crossings": len(crossings), "axles": len(axles),
             "dropped_unclassified": crossings.attrs.get("dropped_unclassified", 0),
             "crossings_after_end": after_end,
             "depart_speed_capped": prepared.stats.get("depart_speed_capped", 0),
             "config_options_dropped": prepared.stats.get("config_options_dropped", []),
             "prepared_digest": prepared.digest, **run.stats}
    if station_counts:
        stats["station_counts"] = station_counts
    return TrafficResult(crossings=crossings, axles=axles, seed=int(seed), begin_s=begin,
                         end_s=end, vehicles_inserted=run.stats["vehicles_inserted"],
                         teleports=run.stats["teleports"],
                         wall_s=_time.perf_counter() - t0, prepared_key=prepared.key,
                         stats=stats, sumo_log=run.log)


def station_meandata(scenario, work: Path, classes, pieces: dict | None = None) -> tuple[Path, ...]:
    """An additional file of SUMO edgeData (hourly, one per vehicle class) on the counting
    stations of the scenario's ``[demand]`` that are not at a bump (the fit compares them with
    the counts, :mod:`sbeh_yield.budgets.demand_fit`); none without such stations. An edge the
    bumps split is counted on its first piece (``pieces``), under its own id."""
    spec = getattr(scenario, "demand", None)
    if spec is None or spec.stations is None:
        return ()
    edges = sorted(set(spec.stations.loc[spec.stations["bump_id"] == "", "edge"]))
    if not edges:
        return ()
    by_class: dict[str, list[str]] = {}
    for r in scenario.vtypes.itertuples():
        try:
            key = classify(r.vclass or "passenger", r.length_m, r.params, classes=classes)
        except Exception:  # a vType no class maps (bicycles...): the traffic layer drops them too
            continue
        by_class.setdefault(key, []).append(r.vtype_id)
    root = ET.Element("additional")
    for key, ids in sorted(by_class.items()):
        ET.SubElement(root, "edgeData", id=f"sbeh_station_{key}", period="3600", excludeEmpty="true",
                      file=str(work / f"stations.{key}.xml"),
                      edges=" ".join((pieces or {}).get(e, [e])[0] for e in edges), vTypes=" ".join(sorted(ids)))
    path = work / "stations.add.xml"
    ET.ElementTree(root).write(path)
    return (path,)


def read_station_meandata(work: Path, pieces: dict | None = None) -> list[dict]:
    """``{"edge", "begin_s", "class_key", "entered"}`` of the station edgeData files of a run
    (a split edge's first piece under the edge's own id)."""
    first = {v[0]: k for k, v in (pieces or {}).items() if v}
    out = []
    for f in sorted(work.glob("stations.*.xml")):
        if f.name == "stations.add.xml":
            continue
        key = f.name[len("stations."):-len(".xml")]
        for _, el in ET.iterparse(f, events=("start",)):
            if el.tag == "interval":
                begin = float(el.get("begin"))
            elif el.tag == "edge":
                out.append({"edge": first.get(el.get("id"), el.get("id")), "begin_s": begin, "class_key": key,
                            "entered": int(float(el.get("entered", 0)))})
    return out


def drop_after_end(crossings: pd.DataFrame, axles: pd.DataFrame, end_s: float
                   ) -> tuple[pd.DataFrame, pd.DataFrame, int]:
    """Crossings whose first axle arrived before ``end_s`` [s] (all their axles kept), their
    axles, and how many crossings were dropped (front bumper, not first axle, in the period)."""
    late = crossings["time_s"].to_numpy(dtype=float) >= end_s
    if not late.any():
        return crossings, axles, 0
    attrs = dict(crossings.attrs)
    keep_idx = crossings["crossing_index"].to_numpy()[~late]
    renum = np.full(len(crossings), -1, dtype=np.int64)
    renum[keep_idx] = np.arange(len(keep_idx), dtype=np.int64)
    cr = crossings[~late].reset_index(drop=True)
    cr["crossing_index"] = renum[cr["crossing_index"].to_numpy()]
    ax = axles[renum[axles["crossing_index"].to_numpy()] >= 0].reset_index(drop=True)
    ax["crossing_index"] = renum[ax["crossing_index"].to_numpy()]
    cr.attrs = attrs
    return cr, ax, int(late.sum())


# --- reading the instant loop records --------------------------------------------------------

#: The text around the quoted attribute values of an ``instantOut`` record, in SUMO's fixed
#: order (``occupancy`` and ``gap`` may follow and are not needed).
_TOKENS = (b"<instantOut id=", b" time=", b" state=", b" vehID=", b" speed=", b" length=",
           b" type=")
_STATES = pa.array(["enter", "stay", "leave"], type=pa.large_string())


def _spans(buf: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The bytes ``buf[a[i]:b[i]]`` of all ``i`` concatenated, and their offsets."""
    n = b - a
    off = np.zeros(len(n) + 1, dtype=np.int64)
    np.cumsum(n, out=off[1:])
    return buf[np.repeat(a - off[:-1], n) + np.arange(off[-1])], off


def _strings(buf: np.ndarray, a: np.ndarray, b: np.ndarray) -> pa.Array:
    """``buf[a[i]:b[i]]`` as an Arrow string array (XML escapes resolved)."""
    data, off = _spans(buf, a, b)
    arr = pa.LargeStringArray.from_buffers(len(a), pa.py_buffer(off), pa.py_buffer(data))
    if (data == ord("&")).any():  # ids with XML escapes: rare, so done in Python
        arr = pa.array([html.unescape(x) for x in arr.to_pylist()], type=pa.large_string())
    return arr


def parse_records(data: bytes, where: Path | str = "instantInductionLoop output"
                  ) -> dict[str, np.ndarray] | None:
    """The ``instantOut`` records in complete lines of instantInductionLoop XML output.

    Vectorized over the bytes: the attribute values lie between consecutive double quotes
    (SUMO escapes quotes inside values), so the quote positions after each ``<instantOut``
    delimit them; the text between the values must be SUMO's fixed attribute order, else a
    RuntimeError. Numbers are converted by Arrow (correctly rounded, as ``float()``).

    Returns
    -------
    dict with ``det`` (Arrow string), ``time`` [s], ``state`` (``enter``/``stay``/``leave``
    -> 0/1/2), ``veh`` and ``type`` (object arrays of str), ``speed`` [m/s], ``length`` [m];
    None if there is no record.
    """
    buf = np.frombuffer(data, dtype=np.uint8)
    width = len(_TOKENS[0])
    lt = np.flatnonzero(buf[:max(len(buf) - width, 0)] == ord("<"))
    head, _ = _spans(buf, lt, lt + width)
    is_rec = (head.reshape(-1, width) == np.frombuffer(_TOKENS[0], np.uint8)).all(axis=1) \
        if len(lt) else np.zeros(0, dtype=bool)
    at = lt[is_rec]
    if not len(at):
        return None
    quotes = np.flatnonzero(buf == ord('"'))
    qi = np.searchsorted(quotes, at)
    nv = len(_TOKENS)
    if qi[-1] + 2 * nv - 1 >= len(quotes) or (quotes[qi] != at + width).any():
        raise RuntimeError(f"unexpected instantInductionLoop record format in {where}")
    # the text between the values must be _TOKENS[1:]: its length in every record, its
    # bytes in the first (SUMO writes every record with the same code)
    k = np.arange(1, nv)
    a = quotes[qi[:, None] + 2 * k - 1] + 1
    b = quotes[qi[:, None] + 2 * k]
    if not ((b - a == [len(t) for t in _TOKENS[1:]]).all() and all(
            data[i:j] == t for i, j, t in zip(a[0], b[0], _TOKENS[1:]))):
        raise RuntimeError(f"unexpected instantInductionLoop record format in {where}")

    def value(*ks):  # values k of all records, for each k in turn
        q = np.concatenate([qi + 2 * k for k in ks])
        return _strings(buf, quotes[q] + 1, quotes[q + 1])

    def objects(k):  # one str object per distinct value
        enc = pc.dictionary_encode(value(k))
        return enc.dictionary.to_numpy(zero_copy_only=False)[enc.indices.to_numpy()]

    n = len(at)
    time_s, speed, length = pc.cast(value(1, 4, 5), pa.float64()).to_numpy().reshape(3, n)
    state = pc.index_in(value(2), value_set=_STATES).fill_null(1)
    return {"det": value(0), "time": time_s, "state": state.to_numpy().astype(np.int8),
            "veh": objects(3), "speed": speed, "length": length, "type": objects(6)}


class InstantReader:
    """Incremental reader of instantInductionLoop XML output into finished crossings.

    A crossing is one vehicle's passage over one bump: its entry, the per-step records, its
    leave. A leave followed at the same instant by an entry on another lane of the same bump
    (a lane change over the bump) continues the crossing. Records of a vehicle that appears on
    a detector without entering it (inserted there) are dropped. Each :meth:`poll` reads the
    complete lines SUMO has flushed since the last one (:func:`parse_records`) and keeps only
    unfinished crossings' records, so memory holds the finished crossings (numbers, and one
    shared str per vehicle and type) and little else.
    """

    def __init__(self, path: Path, detectors: pd.DataFrame, spill: Path | None = None):
        self.path = Path(path)
        self.spill = None if spill is None else Path(spill)  # finished crossings go here
        self.offset = 0
        self.det_ids = pa.array(list(detectors["det_id"]), type=pa.large_string())
        bumps = list(dict.fromkeys(detectors["bump_id"]))
        self.bump_ids = np.array(bumps, dtype=object)
        self.det_bump = np.array([bumps.index(b) for b in detectors["bump_id"]], dtype=np.int64)
        self.det_lane = detectors["lane_index"].to_numpy(dtype=np.int64)
        self.carry: dict | None = None
        self.parts: list[dict] = []
        self.count = 0
        self.seq = 0

    def _read(self) -> dict | None:
        if not self.path.exists():
            return None
        with open(self.path, "rb") as fh:
            fh.seek(self.offset)
            data = fh.read()
        cut = data.rfind(b"\n") + 1
        self.offset += cut
        rec = parse_records(data[:cut], self.path)
        if rec is None:
            return None
        det = pc.index_in(rec["det"], value_set=self.det_ids)
        if det.null_count:
            raise RuntimeError(f"unknown detector in {self.path}: "
                               f"{rec['det'].filter(det.is_null())[0]}")
        rec["det"] = det.to_numpy().astype(np.int64)
        n = len(rec["time"])
        rec["seq"] = np.arange(self.seq, self.seq + n, dtype=np.int64)
        self.seq += n
        return rec

    def poll(self, final: bool = False, min_bytes: int = 0) -> None:
        """Parse new complete lines; finish crossings that ended over 5 s ago (all if final).

        Unless ``final``, nothing is done while fewer than ``min_bytes`` are new (fewer,
        larger parses cost less).
        """
        if not final and min_bytes > 0 and (
                not self.path.exists() or self.path.stat().st_size - self.offset < min_bytes):
            return
        new = self._read()
        frames = [f for f in (self.carry, new) if f is not None]
        if not frames:
            return
        rec = frames[0] if len(frames) == 1 else {k: np.concatenate([f[k] for f in frames])
                                                  for k in frames[0]}
        horizon = math.inf if final else float(rec["time"].max()) - 5.0
        done, self.carry = self._assemble(rec, horizon)
        if done is not None:
            if self.spill is None:
                self.parts.append(done)
            else:
                with open(self.spill, "ab") as fh:
                    pickle.dump(done, fh, protocol=pickle.HIGHEST_PROTOCOL)
            self.count += len(done["vehicle_id"])

    def _finished(self) -> list[dict]:
        """The finished crossings' parts, from memory and from the spill file."""
        parts = []
        if self.spill is not None and self.spill.exists():
            with open(self.spill, "rb") as fh:
                while True:
                    try:
                        parts.append(pickle.load(fh))
                    except EOFError:
                        break
        return parts + self.parts

    def _assemble(self, rec: dict, horizon: float):
        """Split records into finished crossings (columnar) and the records still open."""
        bump = self.det_bump[rec["det"]]
        veh_code = pd.factorize(rec["veh"])[0]
        order = np.lexsort((rec["seq"], veh_code, bump))
        rec = {k: v[order] for k, v in rec.items()}
        bump, veh_code = bump[order], veh_code[order]
        state, t = rec["state"], rec["time"]
        n = len(t)
        new_group = np.ones(n, dtype=bool)
        new_group[1:] = (bump[1:] != bump[:-1]) | (veh_code[1:] != veh_code[:-1])
        enter = state == 0
        cont = np.zeros(n, dtype=bool)
        cont[1:] = enter[1:] & ~new_group[1:] & (state[:-1] == 2) & (np.abs(np.diff(t)) < 1e-6)
        start = enter & ~cont
        group = np.cumsum(new_group) - 1
        cs = np.cumsum(start)
        gfirst = np.flatnonzero(new_group)
        started = cs > (cs[gfirst] - start[gfirst])[group]
        if not started.any():
            return None, None
        rec = {k: v[started] for k, v in rec.items()}
        cid, group = cs[started], group[started]
        last = np.ones(len(cid), dtype=bool)
        last[:-1] = cid[1:] != cid[:-1]
        ended = (rec["state"][last] == 2) & (rec["time"][last] < horizon)
        grp = group[last]
        followed = np.zeros(len(grp), dtype=bool)  # another crossing of the vehicle follows
        followed[:-1] = grp[1:] == grp[:-1]
        fin_c = ended | followed | (horizon == math.inf)
        fin = np.repeat(fin_c, np.diff(np.flatnonzero(np.concatenate([[True], last[:-1], [True]]))))
        carry = {k: v[~fin] for k, v in rec.items()} if (~fin).any() else None
        if not fin.any():
            return None, carry
        d = {k: v[fin] for k, v in rec.items()}
        c = cid[fin]
        first = np.ones(len(c), dtype=bool)
        first[1:] = c[1:] != c[:-1]
        counts = np.diff(np.flatnonzero(np.concatenate([first, [True]])))
        det0 = d["det"][first]
        done = {"bump_id": self.bump_ids[self.det_bump[det0]],
                "lane_index": self.det_lane[det0], "vehicle_id": d["veh"][first],
                "vtype_id": d["type"][first], "length_m": d["length"][first],
                "bp_time": d["time"], "bp_speed": d["speed"], "bp_count": counts.astype(np.int64)}
        return done, carry

    def result(self) -> dict[str, np.ndarray]:
        """Columnar crossings: header columns and CSR breakpoints (``bp_start``, times, speeds)."""
        keys = ("bump_id", "lane_index", "vehicle_id", "vtype_id", "length_m", "bp_time",
                "bp_speed")
        parts = self._finished()
        if not parts:
            out = {k: np.zeros(0, dtype=object if k in ("bump_id", "vehicle_id", "vtype_id")
                                else (np.int64 if k == "lane_index" else float)) for k in keys}
            out["bp_start"] = np.zeros(1, dtype=np.int64)
            return out
        out = {k: np.concatenate([p[k] for p in parts]) for k in keys}
        counts = np.concatenate([p["bp_count"] for p in parts])
        del parts
        start = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        # canonical order (bump, lane, entry time, vehicle), whatever the flush points were,
        # so that sums over breakpoints are bit-identical from run to run
        order = np.lexsort((out["vehicle_id"].astype(str), out["bp_time"][start[:-1]],
                            out["lane_index"], out["bump_id"].astype(str)))
        c = counts[order]
        bp = np.repeat(start[:-1][order] - (np.cumsum(c) - c), c) + np.arange(c.sum())
        for k in keys:
            out[k] = out[k][bp] if k.startswith("bp_") else out[k][order]
        out["bp_start"] = np.concatenate([[0], np.cumsum(counts[order])]).astype(np.int64)
        return out


# --- axle arrival times ----------------------------------------------------------------------

def _segments(bp_start: np.ndarray, bp_time: np.ndarray, bp_speed: np.ndarray,
              step_s: float | None = None):
    """Speed over each segment between breakpoints and the front bumper's distance past the bump.

    Segment ``k`` runs from breakpoint ``k-1`` to ``k`` (of one crossing). With SUMO's default
    Euler update the speed is constant over it, ``bp_speed[k]`` (each step's speed, carried by
    the per-step records). With the ballistic update (``step_s`` given: the step length [s])
    speed is linear in time within a step; the entry record carries the speed at the entry
    instant, per-step records and the leave record the speed at the end of their step, so the
    speed at a mid-step leave is interpolated. Returns the crossing of each breakpoint, the
    segment's start and end speeds [m/s] and the distance [m] at each breakpoint (0 at entry).
    """
    counts = np.diff(bp_start)
    owner = np.repeat(np.arange(len(counts), dtype=np.int64), counts)
    first = bp_start[:-1][counts > 0]
    dt = np.zeros_like(bp_time)
    dt[1:] = np.diff(bp_time)
    dt[first] = 0.0
    if step_s is None:
        s0 = s1 = bp_speed
    else:
        s0 = np.empty_like(bp_speed)
        s0[1:] = bp_speed[:-1]
        s0[first] = bp_speed[first]
        t_prev = bp_time - dt
        t_end = np.ceil(bp_time / step_s - 1e-9) * step_s
        span = t_end - t_prev
        frac = np.where(span > 1e-12, dt / np.where(span > 1e-12, span, 1.0), 1.0)
        s1 = s0 + (bp_speed - s0) * np.clip(frac, 0.0, 1.0)
        s1[first] = bp_speed[first]
    dx = 0.5 * (s0 + s1) * dt
    # a cumulative sum per crossing: bit-identical whatever other crossings share the arrays
    x = pd.Series(dx).groupby(owner, sort=False).cumsum().to_numpy() if len(dx) else dx
    return owner, s0, s1, x


def axle_arrivals(bp_start, bp_time, bp_speed, crossing, offset, min_speed, step_s=None):
    """Arrival time [s] and speed [m/s] of each axle at the bump.

    The front bumper's distance past the bump is piecewise linear (Euler) or piecewise
    quadratic (ballistic, ``step_s`` = step length [s]) in time between the breakpoints of its
    crossing (``bp_start[c]:bp_start[c+1]``, see :func:`_segments`); an axle ``offset[i]``
    metres behind the front bumper of crossing ``crossing[i]`` arrives when that distance
    equals the offset. Past the last breakpoint (the vehicle left the network or the run ended
    on the bump) the last speed, at least ``min_speed``, is extrapolated. Exact and
    vectorized: a merge of the axles into the sorted breakpoints finds each axle's segment.
    """
    bp_start = np.asarray(bp_start, dtype=np.int64)
    crossing = np.asarray(crossing, dtype=np.int64)
    offset = np.asarray(offset, dtype=float)
    owner, s0, s1, x = _segments(bp_start, bp_time, bp_speed, step_s)
    nb, na = len(x), len(offset)
    # sort breakpoints and axles together by (crossing, distance); on ties the axle first
    key_c = np.concatenate([owner, crossing])
    key_x = np.concatenate([x, offset])
    kind = np.concatenate([np.ones(nb, dtype=np.int8), np.zeros(na, dtype=np.int8)])
    order = np.lexsort((kind, key_x, key_c))
    is_bp = order < nb
    pos = np.where(is_bp, np.arange(nb + na), nb + na)
    nxt = np.minimum.accumulate(pos[::-1])[::-1]  # next breakpoint at or after each slot
    slot = np.empty(nb + na, dtype=np.int64)
    slot[order] = np.arange(nb + na)
    nxt_slot = nxt[slot[nb:]]
    k = np.where(nxt_slot < nb + na, order[np.minimum(nxt_slot, nb + na - 1)], -1)
    inside = (k >= 0) & (owner[np.maximum(k, 0)] == crossing) & (offset > 0)
    k = np.where(inside, k, 0)  # (masked out below; k - 1 = -1 stays a valid index)
    # within segment k: distance r past breakpoint k-1 after time s solves
    # u s + a s^2 / 2 = r with u = s0[k], a = (s1[k] - s0[k]) / h (stable root form)
    h = bp_time[k] - bp_time[k - 1]
    u = s0[k]
    acc = np.where(h > 0, (s1[k] - u) / np.where(h > 0, h, 1.0), 0.0)
    r = offset - x[k - 1]
    root = np.sqrt(np.maximum(u * u + 2.0 * acc * r, 0.0))
    den = u + root
    s = np.where(den > 0, 2.0 * r / np.where(den > 0, den, 1.0), 0.0)
    t_out = np.where(inside, bp_time[k - 1] + s, 0.0)
    v_out = np.where(inside, u + acc * s, 0.0)
    lastk = bp_start[crossing + 1] - 1
    firstk = bp_start[crossing]
    v_last = s1[lastk]
    beyond = ~inside & (offset > 0)
    t_out[beyond] = (bp_time[lastk] + (offset - x[lastk]) / np.maximum(v_last, min_speed))[beyond]
    v_out[beyond] = v_last[beyond]
    at_front = offset <= 0
    t_out[at_front] = bp_time[firstk][at_front]
    v_out[at_front] = bp_speed[firstk][at_front]
    return t_out, v_out


def front_travel(records: dict, step_s: float | None = None) -> np.ndarray:
    """Distance [m] the front bumper travelled past the bump at each crossing's last record."""
    start = records["bp_start"]
    x = _segments(start, records["bp_time"], records["bp_speed"], step_s)[3]
    return x[start[1:] - 1]


# --- tables ----------------------------------------------------------------------------------

def base_type(tid: str, known) -> str:
    """The vType a SUMO type id stands for: ``tid`` itself if ``known``, else the longest known
    prefix before an ``@`` (SUMO names a per-vehicle copy ``type@vehicle``; either id may hold
    ``@`` itself), else the part before the first ``@``."""
    if tid in known:
        return tid
    cuts = [i for i, ch in enumerate(tid) if ch == "@"]
    for i in reversed(cuts):
        if tid[:i] in known:
            return tid[:i]
    return tid[:cuts[0]] if cuts else tid


def _vtype_lookup(scenario, type_info: dict) -> dict[str, dict]:
    """Per SUMO type id: vClass, explicit mass (NaN if unset), params (``type@veh`` -> base)."""
    xml = {r.vtype_id: r for r in scenario.vtypes.itertuples()}
    out = {}
    for tid, (vclass, length) in type_info.items():
        r = xml.get(base_type(tid, xml))
        out[tid] = {"vclass": vclass, "length_m": length,
                    "mass_kg": float(r.mass_kg) if r is not None else math.nan,
                    "params": dict(r.params) if r is not None else {}}
    return out


def build_tables(records: dict, scenario, classes, seed: int, type_info: dict
                 ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Crossings and axles tables from the parsed records (masses and axles from vehicles.py)."""
    return finish_tables([chunk_tables(records, scenario, classes, seed, type_info)])


def chunk_tables(records: dict, scenario, classes, seed: int, type_info: dict
                 ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Unsorted crossings and axles of some finished crossings; ``axles.crossing`` indexes rows
    of the crossings; ``crossings.attrs["dropped_unclassified"]`` counts vehicles without axle
    data (bicycles...)."""

    n = len(records["vehicle_id"])
    types = _vtype_lookup(scenario, type_info)
    vt = records["vtype_id"]
    for t in set(vt) - set(types):  # cannot happen with libsumo's type list; be safe
        types[t] = {"vclass": "passenger", "length_m": math.nan, "mass_kg": math.nan,
                    "params": {}}
    start = records["bp_start"][:-1]
    cr = pd.DataFrame({"bump_id": records["bump_id"], "lane_index": records["lane_index"],
                       "vehicle_id": records["vehicle_id"], "vtype_id": vt,
                       "length_m": records["length_m"],
                       "front_bumper_time_s": records["bp_time"][start] if n else np.zeros(0),
                       "front_bumper_speed_mps": records["bp_speed"][start] if n else np.zeros(0)})
    sources = dict(zip(scenario.vtypes["vtype_id"], scenario.vtypes["file"]))
    # bicycles, pedestrians' and rail types have no axle data: not harvester traffic
    mapped = vehicles.vclass_map(classes)
    keep = np.array([types[t]["vclass"] in mapped or "sbeh.class" in types[t]["params"]
                     for t in vt], dtype=bool)
    dropped = int((~keep).sum())
    if dropped:
        records = _select_crossings(records, keep)
        n = len(records["vehicle_id"])
        vt = records["vtype_id"]
        start = records["bp_start"][:-1]
        cr = cr[keep].reset_index(drop=True)
    class_of = {}
    for t in set(vt):
        info = types[t]
        base = base_type(t, sources)
        length = info["length_m"] if math.isfinite(info["length_m"]) else float(
            cr.loc[cr["vtype_id"] == t, "length_m"].iloc[0])
        class_of[t] = vehicles.classify(info["vclass"], length, info["params"], classes=classes,
                                        vtype_id=base, source=sources.get(base))
    cr["vclass"] = [types[t]["vclass"] for t in vt]
    cr["class_key"] = [class_of[t] for t in vt]
    cr["vtype_mass_kg"] = [types[t]["mass_kg"] for t in vt]
    cr["time_s"] = cr["front_bumper_time_s"]
    cr["speed_mps"] = cr["front_bumper_speed_mps"]
    cr, ax = vehicles.axles_table(cr, classes, seed,
                                  vtype_params={t: types[t]["params"] for t in set(vt)})
    counts = cr["axle_count"].to_numpy(dtype=np.int64)
    crossing = np.repeat(np.arange(n, dtype=np.int64), counts)  # axles_table: crossing order
    offsets = ax["offset_m"].to_numpy(dtype=float)
    t_ax, v_ax = axle_arrivals(records["bp_start"], records["bp_time"], records["bp_speed"],
                               crossing, offsets, MIN_EXTRAPOLATION_SPEED_MPS,
                               scenario.step_length_s if scenario.ballistic else None)
    first = np.cumsum(counts) - counts
    cr["time_s"] = t_ax[first] if n else np.zeros(0)
    cr["speed_mps"] = v_ax[first] if n else np.zeros(0)
    axles = pd.DataFrame({
        "bump_id": ax["bump_id"].to_numpy(), "lane_index": cr["lane_index"].to_numpy()[crossing],
        "vehicle_id": ax["vehicle_id"].to_numpy(),
        "axle_index": ax["axle_index"].to_numpy(dtype=np.int64), "offset_m": offsets,
        "time_s": t_ax, "speed_mps": v_ax,
        "axle_load_kg": ax["axle_load_kg"].to_numpy(dtype=float),
        "axle_model": ax["axle_model"].to_numpy()})
    axles["crossing"] = crossing
    cr = cr[CROSSING_COLUMNS].reset_index(drop=True)
    cr.attrs["dropped_unclassified"] = dropped
    return cr, axles


CROSSING_COLUMNS = ["bump_id", "lane_index", "vehicle_id", "vtype_id", "vclass", "class_key",
                    "time_s", "speed_mps", "length_m", "mass_kg", "axle_count", "vtype_mass_kg",
                    "front_bumper_time_s", "front_bumper_speed_mps"]


def finish_tables(chunks: list[tuple[pd.DataFrame, pd.DataFrame]]
                  ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Concatenate chunk tables; sort crossings by (bump, lane, time, vehicle) and axles by
    (bump, lane, time); ``crossing_index`` links each axle to its crossing's row."""
    dropped = sum(c.attrs.get("dropped_unclassified", 0) for c, _ in chunks)
    offsets = np.cumsum([0] + [len(c) for c, _ in chunks])
    cr = pd.concat([c for c, _ in chunks], ignore_index=True)
    ax = pd.concat([a.assign(crossing=a["crossing"] + o) for (_, a), o in zip(chunks, offsets)],
                   ignore_index=True)
    n = len(cr)
    order = np.lexsort((cr["vehicle_id"].to_numpy().astype(str), cr["time_s"].to_numpy(),
                        cr["lane_index"].to_numpy(), cr["bump_id"].to_numpy().astype(str))
                       ) if n else np.zeros(0, dtype=np.int64)
    rank = np.empty(n, dtype=np.int64)
    rank[order] = np.arange(n)
    cr = cr.iloc[order].reset_index(drop=True)
    cr["crossing_index"] = np.arange(n, dtype=np.int64)
    ax["crossing_index"] = rank[ax["crossing"].to_numpy(dtype=np.int64)]
    ax = ax.drop(columns="crossing").sort_values(["bump_id", "lane_index", "time_s",
                                                  "crossing_index"], kind="stable")
    cr.attrs["dropped_unclassified"] = dropped
    return cr, ax.reset_index(drop=True)


def _select_crossings(records: dict, keep: np.ndarray) -> dict:
    """The crossings ``keep`` of columnar records, breakpoints included."""
    start = records["bp_start"]
    counts = np.diff(start)
    bp_keep = np.repeat(keep, counts)
    out = {k: (v[bp_keep] if k.startswith("bp_") else v[keep]) for k, v in records.items()
           if k != "bp_start"}
    out["bp_start"] = np.concatenate([[0], np.cumsum(counts[keep])]).astype(np.int64)
    return out


def count_e1(path: Path) -> dict[str, int]:
    """``nVehEntered`` per E1 detector id summed over intervals (for the counting test)."""
    out: dict[str, int] = {}
    for _, el in ET.iterparse(path):
        if el.tag == "interval":
            out[el.get("id")] = out.get(el.get("id"), 0) + int(el.get("nVehEntered"))
    return out

