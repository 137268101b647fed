"""Hourly traffic profiles: the share of a day's traffic in each hour, with its source.

``data/hourly_profiles.toml`` holds the bundled profiles; a scenario's ``[hourly_profile]`` names
one or gives its own shares (parsed when the scenario loads).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.tomlio import check_keys, load_toml
from sbeh_yield.paths import data_dir

#: Allowed deviation of a profile's 24 shares from 100 % [percentage points].
SHARE_SUM_TOLERANCE_PCT = 0.5


@dataclass(frozen=True)
class HourlyProfile:
    """Share of daily traffic in each hour 0..23 (normalised to add up to 1) and where it came from."""

    name: str
    shares: tuple[float, ...]
    source: str = ""


def _shares(value, file, field) -> tuple[float, ...]:
    ok = isinstance(value, list) and len(value) == 24 and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and x >= 0 for x in value)
    if not ok:
        raise InputError(f"expected 24 numbers >= 0 (percent of the day per hour), got {value!r}",
                         file=file, field=field)
    total = float(sum(value))
    if abs(total - 100.0) > SHARE_SUM_TOLERANCE_PCT:
        raise InputError(f"the 24 shares must add up to 100 % (within {SHARE_SUM_TOLERANCE_PCT:g}), "
                         f"they add up to {total:.3f}", file=file, field=field)
    return tuple(float(x) / total for x in value)


def load_hourly_profiles(path: str | Path | None = None) -> dict[str, HourlyProfile]:
    """Profiles of ``data/hourly_profiles.toml`` (or ``path``) in file order; each needs a source."""
    path = Path(path) if path is not None else data_dir() / "hourly_profiles.toml"
    doc = load_toml(path)
    check_keys(doc, ["profiles", "sources"], file=path)
    table = doc.get("profiles")
    if not isinstance(table, dict) or not table:
        raise InputError("expected profiles like [profiles.urban-weekday]", file=path, field="profiles")
    sources = doc.get("sources", {})
    out = {}
    for name, spec in table.items():
        where = f"profiles.{name}"
        if not isinstance(spec, dict):
            raise InputError("expected a table", file=path, field=where)
        check_keys(spec, ["description", "shares_pct"], file=path, where=where)
        src = str(sources.get(where, "")).strip()
        if not src:
            raise InputError("profile has no source (add it to [sources])", file=path, field=f"sources.{where}")
        out[name] = HourlyProfile(name, _shares(spec.get("shares_pct"), path, f"{where}.shares_pct"), src)
    return out


def parse_hourly_profile(table, *, file: str | Path, scenario_name: str,
                         profiles: Mapping[str, HourlyProfile] | None = None) -> HourlyProfile:
    """A scenario's ``[hourly_profile]`` table (``file``): a named bundled profile or its own
    ``shares_pct`` (named ``name``, else ``<scenario_name>-own``).

    Without the table (None): the first bundled profile (``urban-weekday``).
    """
    profiles = load_hourly_profiles() if profiles is None else profiles
    if table is None:
        return next(iter(profiles.values()))
    if not isinstance(table, dict):
        raise InputError("expected a table (name, shares_pct, source)", file=file, field="hourly_profile")
    check_keys(table, ["name", "shares_pct", "source"], file=file, where="hourly_profile")
    name = table.get("name")
    if "shares_pct" in table:
        label = str(name or f"{scenario_name}-own")
        return HourlyProfile(label, _shares(table["shares_pct"], file, "hourly_profile.shares_pct"),
                             str(table.get("source", f"{file} [hourly_profile]")))
    if name not in profiles:
        raise InputError(f"unknown profile {name!r} (known: {', '.join(profiles)})", file=file,
                         field="hourly_profile.name")
    return profiles[name]
