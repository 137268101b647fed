"""The clock: when a scenario's simulation time 0 is, on a calendar and in a time zone.

A scenario states it in ``scenario.toml``::

    [clock]
    start = "2026-03-10T08:00"     # ISO 8601 local date and time of simulation time 0 s
    timezone = "Europe/Rome"       # an IANA time zone (default UTC)
    country = "IT"                 # optional: public holidays of this country (ISO 3166-1 alpha-2,
    subdivision = ""               #           as the `holidays` package names them; default: the
                                   #           zone's country from the IANA zone table)

or ``sbeh-yield run --start ... --timezone ...`` overrides it. ``start`` is the wall-clock time
of SUMO's time 0 (not of ``begin_s``): a one-hour peak simulated as 0-3600 s with ``start =
"...T08:00"`` is 08:00-09:00; a whole-day scenario simulated as 0-86400 s starts at midnight.

Without a stated start, station counts with timestamps (a scenario's ``[demand] counts``,
:func:`sbeh_yield.inputs.stations.counts_clock`) give it: midnight of their date, in the stated
zone or at the timestamps' UTC offset (:func:`dated_clock`; its ``origin`` says which).
Else a scenario whose own period is whole days from 0 s is taken to start
at midnight of :data:`REFERENCE_DATE` in UTC (``Clock.assumed``; the report says so): a day of
traffic that starts at 0 s is a day from midnight. A scenario of a shorter window has no clock:
its window is reported as simulated and not expanded to a day
(:mod:`sbeh_yield.budgets.profiles`), never placed at 00:00 by assumption.
"""

from __future__ import annotations

import datetime as dt
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING
from zoneinfo import ZoneInfo, ZoneInfoNotFoundError

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.tomlio import check_keys

if TYPE_CHECKING:  # pandas loads where a clock makes timestamps, not where one is parsed
    import pandas as pd

#: The date a whole-day scenario without a stated start is placed on: Monday 5 January 2026, the
#: first Monday of the year the product was written in that is no public holiday in the
#: calendars of the `holidays` package for Europe and North America (6 January, Epiphany, is one
#: in several): the "weekday" day type's reference day falls on it.
REFERENCE_DATE = dt.date(2026, 1, 5)
#: Time zone of the assumed clock: UTC (no zone is known; a stated one replaces it).
REFERENCE_TIMEZONE = "UTC"
#: How to state a clock, in the one-line notes that ask for it.
HOW_TO_STATE = ('state when the simulation clock starts: [clock] start = "2026-03-10T08:00" and '
                'timezone = "Europe/Rome" in scenario.toml, or run --start 2026-03-10T08:00 --timezone Europe/Rome')
_KEYS = {"start", "timezone", "country", "subdivision"}


@dataclass(frozen=True)
class Clock:
    """The wall-clock time of simulation time 0 and where it comes from.

    ``start`` is tz-aware (``timezone``); ``country``/``subdivision`` name the public-holiday
    calendar (None: none); ``origin`` says where the clock was stated (a file and table, an
    option, or the assumption); ``assumed`` is True for the reference-date default.
    """

    start: "pd.Timestamp"
    timezone: str
    country: str | None = None
    subdivision: str | None = None
    origin: str = ""
    assumed: bool = False

    @property
    def year(self) -> int:
        return int(self.start.year)

    @property
    def offset_s(self) -> float:
        """Seconds from local midnight of the start's date to the start [s]."""
        s = self.start
        return float(s.hour * 3600 + s.minute * 60 + s.second + s.microsecond * 1e-6)

    def shifted_to(self, date: dt.date) -> "Clock":
        """The same clock started on ``date`` at the same local time (a day type's own date)."""
        naive = dt.datetime.combine(date, self.start.tz_localize(None).time())
        return replace(self, start=_localize(naive, self.timezone, None, "start"))

    def timestamps(self, time_s) -> "pd.DatetimeIndex":
        """Tz-aware local times of simulation times ``time_s`` [s] (elapsed time: a DST change
        inside the period shifts the wall clock, not the instants)."""
        import numpy as np
        import pandas as pd

        t = np.asarray(time_s, dtype=float)
        utc = self.start.tz_convert("UTC")
        return pd.DatetimeIndex(utc + pd.to_timedelta(t, unit="s")).tz_convert(self.timezone)

    def describe(self) -> str:
        """One line: the start, the zone, the holiday calendar and where it comes from."""
        cal = f", public holidays of {self.country}{'-' + self.subdivision if self.subdivision else ''}" \
            if self.country else ", no public-holiday calendar"
        return f"simulation time 0 s = {self.start.isoformat()} ({self.timezone}{cal}; {self.origin})"

    def to_dict(self) -> dict:
        """For the provenance."""
        return {"start": self.start.isoformat(), "timezone": self.timezone, "country": self.country,
                "subdivision": self.subdivision, "origin": self.origin, "assumed": self.assumed}


def parse_clock(table, *, file: str | Path) -> Clock | None:
    """A scenario's ``[clock]`` table (None: not stated). Bad input is one line naming the field."""
    if table is None:
        return None
    if not isinstance(table, dict):
        raise InputError("expected a table (start, timezone, country, subdivision)", file=file, field="clock")
    check_keys(table, _KEYS, file=file, where="clock")
    if "start" not in table:
        raise InputError("missing value (ISO 8601 date and time like 2026-03-10T08:00)", file=file,
                         field="clock.start")
    return make_clock(table["start"], table.get("timezone"), table.get("country"), table.get("subdivision"),
                      origin=f"stated in {Path(file).name} [clock]", file=file, where="clock.")


def make_clock(start, timezone=None, country=None, subdivision=None, *, origin: str,
               file: str | Path | None = None, where: str = "") -> Clock:
    """A :class:`Clock` from its parts (text or TOML datetime ``start``, IANA ``timezone``,
    default UTC); ``where`` prefixes the field names in errors (``"clock."`` or ``"--"``)."""
    tz = _zone(timezone, file, f"{where}timezone")
    naive, offset = _start(start, file, f"{where}start")
    stamp = _localize(naive, tz, offset, f"{where}start", file)
    country, subdivision = _calendar(country, subdivision, tz, file, where)
    return Clock(stamp, tz, country, subdivision, origin)


def override(clock: Clock | None, start=None, timezone=None, country=None, *, scenario_file=None) -> Clock | None:
    """The scenario's clock with the command line's ``--start``/``--timezone``/``--country``.

    ``--timezone`` or ``--country`` alone re-zone the scenario's stated start (its local time
    kept); without any stated start they are an error (there is nothing to place).
    """
    if start is None and timezone is None and country is None:
        return clock
    rezoned = start is None
    if start is None:
        if clock is None or clock.assumed:
            raise InputError(f"--timezone/--country need a start: {HOW_TO_STATE}", field="--start")
        start = clock.start.tz_localize(None).isoformat()
    tz = timezone if timezone is not None else (clock.timezone if clock is not None and not clock.assumed else None)
    if country is None and clock is not None and not clock.assumed and tz == clock.timezone:
        country, sub = clock.country, clock.subdivision
    else:
        sub = None
    if rezoned:  # a re-zoned clock keeps saying where it is from
        return make_clock(clock.start.tz_localize(None).isoformat(), tz, country, sub, where="--",
                          origin=f"{clock.origin}; its local time placed in {tz} by --timezone/--country")
    return make_clock(start, tz, country, sub, origin="given on the command line (--start/--timezone)", where="--")


def offset_zone(offset: str) -> str | None:
    """The IANA fixed-offset zone of a UTC offset ``+HH:MM`` (``+02:00`` -> ``Etc/GMT-2``: POSIX
    signs, inverted), None for an offset of no whole hour (no such zone)."""
    sign, hh, mm = offset[0], int(offset[1:3]), int(offset[4:6])
    if mm or hh > 14:
        return None
    if hh == 0:
        return "UTC"
    return f"Etc/GMT{'-' if sign == '+' else '+'}{hh}"


def dated_clock(date: str, timezone: str | None, utc_offset: str | None, *, what: str, file=None,
                field: str = "timezone") -> Clock:
    """Midnight of ``date`` (ISO) as a clock: in ``timezone`` when given (a ``utc_offset`` must
    then be the zone's that day), else at ``utc_offset`` (its fixed-offset zone), else UTC.
    ``what`` names where the date comes from (the clock's ``origin`` says it, and which zone)."""
    start = f"{date}T00:00"
    if timezone is not None:
        clock = make_clock(start, timezone, origin=f"{what}: midnight of {date} in {timezone}", file=file,
                           where="")
        if utc_offset is not None and offset_text(clock.start.utcoffset()) != utc_offset:
            raise InputError(f"{what} carry the UTC offset {utc_offset}, {timezone} has "
                             f"{offset_text(clock.start.utcoffset())} on {date}: give the zone of the counts", file=file,
                             field=field)
        return clock
    if utc_offset is not None:
        zone = offset_zone(utc_offset)
        if zone is None:
            raise InputError(f"{what} carry the UTC offset {utc_offset}, which no IANA fixed-offset zone has: state "
                             "the zone ([clock] timezone, --timezone)", file=file, field=field)
        return make_clock(start, zone, origin=f"{what}: midnight of {date} at their UTC offset {utc_offset} "
                                              f"({zone}: no daylight saving)", where="")
    return make_clock(start, REFERENCE_TIMEZONE, where="",
                      origin=f"{what}: midnight of {date}; they carry no UTC offset and no zone is stated, so UTC "
                             "(state [clock] timezone or give --timezone)")


def offset_text(off) -> str:
    """A UTC offset (timedelta) as ``+HH:MM``."""
    minutes = int(off.total_seconds() // 60)
    return f"{'-' if minutes < 0 else '+'}{abs(minutes) // 60:02d}:{abs(minutes) % 60:02d}"


def assumed_clock(begin_s: float, end_s: float) -> Clock | None:
    """The clock of a scenario that states none: midnight of :data:`REFERENCE_DATE` (UTC) for a
    period of whole days from 0 s; None for a shorter window (it has no clock)."""
    import pandas as pd

    if not (begin_s % 86400.0 == 0.0 and (end_s - begin_s) % 86400.0 == 0.0 and end_s > begin_s):
        return None
    start = pd.Timestamp(dt.datetime.combine(REFERENCE_DATE, dt.time())).tz_localize(REFERENCE_TIMEZONE)
    return Clock(start, REFERENCE_TIMEZONE, None, None,
                 origin=f"assumed: the scenario states no [clock]; its whole-day period is taken to start at "
                        f"midnight of the reference date {REFERENCE_DATE.isoformat()} (UTC)", assumed=True)


# --- the parts -------------------------------------------------------------------------------------

def _zone(value, file, field) -> str:
    if value is None:
        return REFERENCE_TIMEZONE
    if not isinstance(value, str) or not value.strip():
        raise InputError(f"expected an IANA time zone name like Europe/Rome, got {value!r}", file=file, field=field)
    try:
        ZoneInfo(value.strip())
    except (ZoneInfoNotFoundError, ValueError, OSError):
        raise InputError(f"unknown time zone {value!r} (IANA names like Europe/Rome, America/New_York, UTC)",
                         file=file, field=field) from None
    return value.strip()


def _start(value, file, field) -> tuple[dt.datetime, dt.timedelta | None]:
    """The naive local date and time, and the UTC offset the text carries (None: none)."""
    if isinstance(value, dt.datetime):
        moment = value
    elif isinstance(value, dt.date):
        moment = dt.datetime.combine(value, dt.time())
    elif isinstance(value, str) and value.strip():
        text = value.strip()
        try:
            moment = dt.datetime.fromisoformat(text[:-1] + "+00:00" if text.endswith("Z") else text)
        except ValueError:
            moment = None
        if moment is None:
            raise InputError(f"not an ISO 8601 date and time: {value!r} (like 2026-03-10T08:00)", file=file,
                             field=field)
    else:
        raise InputError(f"not an ISO 8601 date and time: {value!r} (like 2026-03-10T08:00)", file=file, field=field)
    offset = moment.utcoffset() if moment.tzinfo is not None else None
    return moment.replace(tzinfo=None), offset


def _localize(naive: dt.datetime, tz: str, offset, field: str, file=None) -> "pd.Timestamp":
    """``naive`` local time in ``tz``; a time the zone skips or repeats (a DST change) is refused,
    and an offset in the text must be the zone's at that time."""
    import pandas as pd  # the clock's module stays light: the CLI parser imports it (osm)

    try:
        stamp = pd.Timestamp(naive).tz_localize(tz, ambiguous="raise", nonexistent="raise")
    except Exception as err:  # pytz/zoneinfo: NonExistentTimeError, AmbiguousTimeError
        raise InputError(f"{naive.isoformat()} does not exist once in {tz} (a daylight-saving change: "
                         f"{type(err).__name__}); give another time", file=file, field=field) from None
    if offset is not None and stamp.utcoffset() != offset:
        raise InputError(f"the offset {offset} of the start is not {tz}'s at that time ({stamp.utcoffset()}); "
                         "give the local time without an offset", file=file, field=field)
    return stamp


def _calendar(country, subdivision, tz: str, file, where: str) -> tuple[str | None, str | None]:
    """The public-holiday calendar: the stated country (checked against the `holidays` package),
    else the zone's country in the IANA zone table (None for UTC and zones of no country)."""
    import holidays

    stated = country is not None
    if not stated:
        country = zone_country(tz)
        if country is None:
            return None, None
    if not isinstance(country, str) or not country.strip():
        raise InputError(f"expected an ISO 3166-1 country code like IT, got {country!r}", file=file,
                         field=f"{where}country")
    country = country.strip().upper()
    supported = holidays.list_supported_countries()
    if country not in supported:
        if not stated:
            return None, None  # a zone's country the package has no calendar for
        raise InputError(f"no public-holiday calendar for {country!r} in the holidays package "
                         f"{holidays.__version__}", file=file, field=f"{where}country")
    if subdivision in (None, ""):
        return country, None
    if not isinstance(subdivision, str) or subdivision.strip() not in supported[country]:
        raise InputError(f"unknown subdivision {subdivision!r} of {country} (known: "
                         f"{', '.join(supported[country]) or 'none'})", file=file, field=f"{where}subdivision")
    return country, subdivision.strip()


def zone_country(tz: str) -> str | None:
    """The country of an IANA zone from the zone table (``zone1970.tab``/``zone.tab`` of the
    tzdata package or the system), or None (UTC, Etc/*, a zone of several countries)."""
    for text in _zone_tables():
        for line in text.splitlines():
            if line.startswith("#") or not line.strip():
                continue
            parts = line.split("\t")
            if len(parts) >= 3 and parts[2] == tz:
                return parts[0].split(",")[0]
    return None


def _zone_tables() -> list[str]:
    out = []
    try:
        from importlib.resources import files

        root = files("tzdata") / "zoneinfo"
        for name in ("zone.tab", "zone1970.tab"):
            f = root / name
            if f.is_file():
                out.append(f.read_text(encoding="utf-8"))
    except (ImportError, ModuleNotFoundError, OSError):
        pass
    for name in ("zone.tab", "zone1970.tab"):
        p = Path("/usr/share/zoneinfo") / name
        if p.is_file():
            out.append(p.read_text(encoding="utf-8"))
    return out


def whole_hours(clock: Clock) -> bool:
    """The clock starts on a full hour (its hour bins are the wall clock's hours)."""
    return math.isclose(clock.offset_s % 3600.0, 0.0, abs_tol=1e-6)


__all__ = ["Clock", "parse_clock", "make_clock", "override", "assumed_clock", "dated_clock", "offset_zone", "offset_text", "zone_country", "whole_hours",
           "REFERENCE_DATE", "HOW_TO_STATE"]
