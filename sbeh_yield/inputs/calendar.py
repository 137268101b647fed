"""The year's calendar: each date of the clock's year as a weekday or public holiday, and the day type it takes.

A day type stands for days of the week and public holidays: ``days = ["monday", ...,
"holiday"]`` in its ``[day_types.NAME]`` table, or, without it, what its name says
(:data:`NAMED_DAYS`: ``weekday`` Monday-Friday, ``saturday``, ``sunday``, ``weekend``,
``holiday``, ``day`` every date). A date takes the first day type (in file order) that lists a
public holiday when the date is one (the clock's ``country``, the ``holidays`` package), else
the first that lists its weekday; a date no day type stands for counts nothing.
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass, replace
from typing import Mapping, Sequence

import pandas as pd

from sbeh_yield.errors import InputError

WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")
HOLIDAY = "holiday"
TOKENS = (*WEEKDAYS, HOLIDAY)
#: Day type names that say which days they stand for.
NAMED_DAYS: dict[str, tuple[str, ...]] = {
    "day": TOKENS, "all": TOKENS, "everyday": TOKENS,
    "weekday": WEEKDAYS[:5], "weekdays": WEEKDAYS[:5], "workday": WEEKDAYS[:5], "workdays": WEEKDAYS[:5],
    "weekend": WEEKDAYS[5:], "saturday": ("saturday",), "sunday": ("sunday",),
    "holiday": (HOLIDAY,), "holidays": (HOLIDAY,), "sunday_holiday": ("sunday", HOLIDAY),
    **{d: (d,) for d in WEEKDAYS[:5]},
}


def parse_days(value, name: str, *, file, field: str) -> tuple[str, ...] | None:
    """A day type's ``days`` list (None: not given; the name's, if it has one, see :data:`NAMED_DAYS`)."""
    if value is None:
        return NAMED_DAYS.get(name.lower())
    ok = isinstance(value, list) and value and all(isinstance(v, str) and v.strip().lower() in TOKENS for v in value)
    if not ok:
        raise InputError(f"expected a list of {', '.join(TOKENS)}, got {value!r}", file=file, field=field)
    return tuple(dict.fromkeys(v.strip().lower() for v in value))


@dataclass(frozen=True)
class YearCalendar:
    """Every date of ``year``: ``table`` has ``date, weekday`` (0 = Monday), ``holiday`` (its name or
    ""), ``day_type`` ("" where no day type stands for it); ``counts``: dates per day type."""

    year: int
    country: str | None
    subdivision: str | None
    table: pd.DataFrame

    @property
    def counts(self) -> dict[str, int]:
        c = self.table.loc[self.table["day_type"] != "", "day_type"].value_counts()
        return {str(k): int(v) for k, v in c.items()}

    def first_date(self, day_type: str, on_or_after: dt.date) -> dt.date | None:
        """The first date of ``day_type`` on or after ``on_or_after`` in the year (else the year's first)."""
        rows = self.table[self.table["day_type"] == day_type]["date"]
        later = rows[rows >= on_or_after]
        return later.iloc[0] if len(later) else (rows.iloc[0] if len(rows) else None)

    def unassigned(self) -> pd.DataFrame:
        return self.table[self.table["day_type"] == ""]


def public_holidays(year: int, country: str | None, subdivision: str | None = None) -> dict[dt.date, str]:
    """The public holidays of ``country`` (and ``subdivision``) in ``year``: date -> name (none without a country)."""
    if not country:
        return {}
    import holidays

    days = holidays.country_holidays(country, subdiv=subdivision, years=year)
    return {d: str(n) for d, n in sorted(days.items())}


def year_calendar(year: int, day_days: Mapping[str, Sequence[str] | None], country: str | None = None,
                  subdivision: str | None = None) -> YearCalendar:
    """The calendar of ``year`` with each date's day type (``day_days``: name -> its days, in file order)."""
    dates = pd.date_range(f"{year}-01-01", f"{year}-12-31", freq="D")
    hol = public_holidays(year, country, subdivision)
    by_holiday = next((n for n, d in day_days.items() if d and HOLIDAY in d), "")
    by_weekday = {w: next((n for n, d in day_days.items() if d and WEEKDAYS[w] in d), "") for w in range(7)}
    rows = []
    for ts in dates:
        d = ts.date()
        name = hol.get(d, "")
        kind = by_holiday if name and by_holiday else by_weekday[d.weekday()]
        rows.append((d, d.weekday(), name, kind))
    table = pd.DataFrame(rows, columns=["date", "weekday", "holiday", "day_type"])
    return YearCalendar(year, country, subdivision, table)


def calendar_of(clock, day_types: Mapping) -> YearCalendar:
    """The calendar of the clock's year for the scenario's day types (:class:`~sbeh_yield.inputs.daytypes.DayType`)."""
    return year_calendar(clock.year, {n: d.days for n, d in day_types.items()}, clock.country, clock.subdivision)


def apply_calendar(day_types: Mapping, cal: YearCalendar) -> dict:
    """The day types with each unstated ``days_per_year`` (the default ``day``'s 365 too) replaced by
    its number of dates in the calendar; stated ones are kept."""
    counts = cal.counts
    return {n: d if d.days_stated else replace(d, days_per_year=float(counts.get(n, 0)))
            for n, d in day_types.items()}


def disagreements(day_types: Mapping, cal: YearCalendar) -> list[str]:
    """``"weekday: 251 stated, 254 in 2026"`` for each day type whose stated days a year are not the
    calendar's count (the year's hourly series then cannot be laid on the calendar)."""
    counts = cal.counts
    return [f"{n}: {d.days_per_year:g} stated, {counts.get(n, 0)} in {cal.year}" for n, d in day_types.items()
            if d.days_per_year != counts.get(n, 0)]


def describe(cal: YearCalendar) -> str:
    """One line: the year, its holiday calendar and the dates per day type."""
    where = f"public holidays of {cal.country}{'-' + cal.subdivision if cal.subdivision else ''}" if cal.country \
        else "no public holidays (no country)"
    counts = ", ".join(f"{v} {k}" for k, v in cal.counts.items())
    free = len(cal.unassigned())
    return f"{cal.year} with {where}: {counts}" + (f"; {free} dates no day type stands for" if free else "")


def check_day_types(day_types: Mapping, *, file) -> None:
    """Every day type must say which days it stands for (by its ``days`` or its name) once the
    scenario has a calendar; else one line naming the day type."""
    for name, d in day_types.items():
        if d.days is None:
            raise InputError(f"say which days the day type {name!r} stands for: days = [\"monday\", ..., "
                             f"\"holiday\"] (or name it one of {', '.join(sorted(set(NAMED_DAYS)))})",
                             file=file, field=f"day_types.{name}.days")


__all__ = ["YearCalendar", "year_calendar", "calendar_of", "apply_calendar", "disagreements", "describe", "public_holidays", "parse_days", "check_day_types",
           "NAMED_DAYS", "WEEKDAYS", "HOLIDAY"]
