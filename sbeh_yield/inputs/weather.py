"""Weather files for the solar comparison: PVGIS TMY, EPW and SAM/NSRDB CSV, read offline by ``pvlib.iotools``.

:func:`read_irradiation` takes one of

- a PVGIS typical meteorological year (CSV as PVGIS writes it, ``Latitude (decimal degrees): ...``
  first; or its JSON), read by ``pvlib.iotools.read_pvgis_tmy``;
- an EnergyPlus weather file (``.epw``), ``pvlib.iotools.read_epw``;
- a SAM CSV weather file (the NSRDB's format: a line of metadata names, a line of values, then
  ``Year,Month,Day,Hour,Minute,...,GHI,DNI,DHI,...``), ``pvlib.iotools.read_nsrdb_psm4``;
- the monthly table ``month,irradiation_kwh_per_m2_day`` (:func:`read_monthly_irradiation`);

any of them gzipped (``.gz``). An hourly file must hold every hour of one year (8760, or 8784
in a leap year) with finite GHI, DNI and DHI in W/m^2 (:data:`GHI_MAX_RANGE_W_PER_M2`: a year
whose largest GHI is outside it is in another unit). Its hours are transposed to the plane of a
panel tilted at the file's latitude facing the equator (isotropic sky, ground albedo 0.25, as the
clear-sky default), and summed per month into the table the PV sizing takes: ``month,
irradiation_kwh_per_m2_day, source``, the source naming the file, its kind and its location.
"""

from __future__ import annotations

import gzip
import io
import math
from pathlib import Path

import numpy as np
import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.csvtable import read_text

#: The largest GHI of a year must lie in this range [W/m^2]: clear-sky noon irradiance reaches
#: ~1,000-1,100 W/m^2 at sea level and cloud enhancement briefly ~1,400 (the solar constant is
#: 1,361 W/m^2, Kopp & Lean 2011; hourly means stay below it); a year peaking under 100 W/m^2 is
#: in kW/m^2 or kWh/m^2 per hour, one above 1,500 is not hourly W/m^2 (Wh/m^2 per day, J/cm^2).
GHI_MAX_RANGE_W_PER_M2 = (100.0, 1500.0)
ALBEDO = 0.25
KINDS = ("pvgis", "epw", "sam", "monthly")


def read_irradiation(path: str | Path, kind: str | None = None) -> pd.DataFrame:
    """The monthly plane-of-array irradiation of a weather file (kinds in the module docstring;
    ``kind`` None: told from the name and the first line). Bad input: one line naming the file."""
    path = Path(path)
    if not path.is_file():
        raise InputError("weather file not found", file=path)
    kind = kind or detect(path)
    if kind == "monthly":
        return read_monthly_irradiation(path)
    hourly, lat, lon, what = read_hourly(path, kind)
    return monthly_plane_of_array(hourly, lat, lon, f"{what} {path.name}")


def read_monthly_irradiation(path: str | Path) -> pd.DataFrame:
    """A user's monthly irradiation table: CSV ``month,irradiation_kwh_per_m2_day``.

    ``month`` 1-12, each once; ``irradiation_kwh_per_m2_day`` the mean daily irradiation in the
    panel's plane [kWh/m^2/d], > 0 (e.g. from PVGIS or a local met service).
    """
    path = Path(path)
    text = read_text(path)  # missing, not UTF-8, a control character: one line naming the line
    try:
        df = pd.read_csv(io.StringIO(text), comment="#")
    except (pd.errors.ParserError, pd.errors.EmptyDataError) as err:
        raise InputError(f"not a CSV table ({err})", file=path) from None
    for col in ("month", "irradiation_kwh_per_m2_day"):
        if col not in df.columns:
            raise InputError("missing column", file=path, field=col)
    for i, row in enumerate(df.itertuples(), start=2):
        m, h = row.month, row.irradiation_kwh_per_m2_day
        if not (isinstance(m, (int, np.integer)) and 1 <= m <= 12):
            raise InputError(f"line {i}, month: expected 1-12, got {m!r}", file=path)
        if not (isinstance(h, (int, float, np.number)) and math.isfinite(h) and 0 < h < 15):
            raise InputError(f"line {i}, irradiation_kwh_per_m2_day: expected a number in (0, 15), got {h!r}",
                             file=path)
    if sorted(df["month"].tolist()) != list(range(1, 13)):
        raise InputError("need each month 1-12 exactly once", file=path, field="month")
    out = df[["month", "irradiation_kwh_per_m2_day"]].sort_values("month").reset_index(drop=True)
    out["month"] = out["month"].astype(np.int64)
    out["irradiation_kwh_per_m2_day"] = out["irradiation_kwh_per_m2_day"].astype(float)
    out["source"] = f"user table {path.name}"
    return out


def detect(path: Path) -> str:
    """The kind of a weather file from its name and first line."""
    name = path.name.lower().removesuffix(".gz")
    if name.endswith(".epw"):
        return "epw"
    if name.endswith(".json"):
        return "pvgis"
    first = _text(path).split("\n", 1)[0].strip().lower()
    if first.startswith("latitude"):
        return "pvgis"
    if first.startswith("location,"):
        return "epw"
    cells = [c.strip() for c in first.split(",")]
    if "month" in cells and "irradiation_kwh_per_m2_day" in cells:
        return "monthly"
    if "latitude" in cells and "longitude" in cells:
        return "sam"
    raise InputError("not a weather file this product reads: give a PVGIS TMY (CSV or JSON), an EPW, a SAM/NSRDB "
                     "CSV or a monthly table month,irradiation_kwh_per_m2_day", file=path)


def _text(path: Path) -> str:
    try:
        raw = gzip.decompress(path.read_bytes()) if path.name.lower().endswith(".gz") else path.read_bytes()
        return raw.decode("utf-8-sig", errors="replace")
    except (OSError, EOFError, gzip.BadGzipFile) as err:
        raise InputError(f"cannot read ({err})", file=path) from None


def read_hourly(path: Path, kind: str) -> tuple[pd.DataFrame, float, float, str]:
    """``(hours with ghi, dni, dhi [W/m^2] on a tz-aware index, latitude, longitude, what)`` of a file,
    checked: one whole year of hours, finite, in W/m^2."""
    try:
        from pvlib import iotools
    except ImportError:
        raise InputError("reading a weather file needs pvlib (pip install 'sbeh-yield[assessment]')",
                         file=path) from None
    text = _text(path)
    try:
        if kind == "pvgis":
            fmt = "json" if path.name.lower().removesuffix(".gz").endswith(".json") else "csv"
            buf = io.StringIO(text) if fmt == "json" else io.BytesIO(text.replace("\r\n", "\n").encode())
            data, meta = iotools.read_pvgis_tmy(buf, pvgis_format=fmt)
            lat, lon = meta["inputs"]["latitude"], meta["inputs"]["longitude"]
            what = "PVGIS TMY (pvlib.iotools.read_pvgis_tmy)"
        elif kind == "epw":
            data, meta = iotools.read_epw(io.StringIO(text))
            lat, lon = meta["latitude"], meta["longitude"]
            what = "EPW (pvlib.iotools.read_epw)"
        elif kind == "sam":
            _check_sam_units(text, path)
            data, meta = iotools.read_nsrdb_psm4(io.StringIO(text))
            lat, lon = meta["latitude"], meta["longitude"]
            what = "SAM/NSRDB CSV (pvlib.iotools.read_nsrdb_psm4)"
        else:
            raise InputError(f"unknown weather file kind {kind!r} (known: {', '.join(KINDS)})", file=path)
    except InputError:
        raise
    except Exception as err:  # pvlib raises assorted errors on a damaged or short file
        raise InputError(f"not a readable {kind} weather file ({type(err).__name__}: {str(err)[:120]}); "
                         "a file with missing hours is one", file=path) from None
    return _checked(data, path), float(lat), float(lon), what


def _check_sam_units(text: str, path: Path) -> None:
    """A SAM/NSRDB file's ``GHI Units``/``DNI Units``/``DHI Units`` metadata, where given, must be W/m^2."""
    lines = text.split("\n", 2)
    if len(lines) < 2:
        return
    names = [c.strip() for c in lines[0].split(",")]
    values = [c.strip() for c in lines[1].split(",")]
    for name, value in zip(names, values):
        if name in ("GHI Units", "DNI Units", "DHI Units") and value.lower().replace(" ", "") not in ("w/m2", "w/m^2"):
            raise InputError(f"irradiance in {value!r}, expected w/m2", file=path, field=name)


def _checked(data: pd.DataFrame, path: Path) -> pd.DataFrame:
    for col in ("ghi", "dni", "dhi"):
        if col not in data.columns:
            raise InputError("missing irradiance column", file=path, field=col)
    df = data[["ghi", "dni", "dhi"]].apply(pd.to_numeric, errors="coerce")
    n = len(df)
    if n not in (8760, 8784):
        raise InputError(f"missing hours: {n} hourly rows, a year has 8760 (8784 in a leap year)", file=path)
    if not isinstance(df.index, pd.DatetimeIndex):
        raise InputError("no time stamps", file=path)
    expected = pd.date_range(df.index[0], periods=n, freq="h")
    off = np.flatnonzero(df.index != expected)
    if len(off) and not _tmy_months(df.index):
        raise InputError(f"missing hours: the hours are not consecutive (a gap or a repeat at {df.index[off[0]]})",
                         file=path)
    for col in ("ghi", "dni", "dhi"):
        v = df[col].to_numpy(dtype=float)
        if not np.all(np.isfinite(v)):
            first = df.index[~np.isfinite(v)][0]
            raise InputError(f"missing hours: no {col.upper()} value at {first}", file=path, field=col)
        if v.min() < 0:
            raise InputError(f"negative irradiance {v.min():g} W/m^2", file=path, field=col)
    peak = float(df["ghi"].max())
    lo, hi = GHI_MAX_RANGE_W_PER_M2
    if not lo <= peak <= hi:
        raise InputError(f"irradiance in the wrong unit: the year's largest GHI is {peak:g}, hourly W/m^2 peaks "
                         f"between {lo:g} and {hi:g}", file=path, field="ghi")
    return df


def _tmy_months(index: pd.DatetimeIndex) -> bool:
    """A typical year: the months in order, each from one year and its hours consecutive (the year
    changes only where a month starts, as PVGIS and EPW typical years are made)."""
    months = index.month.to_numpy()
    if np.any(np.diff(months) < 0) or sorted(set(months)) != list(range(1, 13)):
        return False
    for m in range(1, 13):
        g = index[months == m]
        if len(set(g.year)) != 1 or np.any(np.diff(g.asi8) != np.diff(g.asi8)[0]):
            return False
    return True


def monthly_plane_of_array(hourly: pd.DataFrame, latitude_deg: float, longitude_deg: float, what: str,
                           tilt_deg: float | None = None) -> pd.DataFrame:
    """``month, irradiation_kwh_per_m2_day, source``: the hours (ghi, dni, dhi [W/m^2], hour-start index)
    on a panel tilted at ``tilt_deg`` (default ``|latitude|``) facing the equator, mean per day of each month."""
    import pvlib

    tilt = abs(latitude_deg) if tilt_deg is None else float(tilt_deg)
    azimuth = 180.0 if latitude_deg >= 0 else 0.0
    mid = hourly.index + pd.Timedelta(minutes=30)  # the sun at the middle of each hour's mean
    if (hourly.index.minute == 30).all():
        mid = hourly.index  # SAM/NSRDB TMY: values at the half hour already
    sun = pvlib.solarposition.get_solarposition(mid, latitude_deg, longitude_deg)
    poa = pvlib.irradiance.get_total_irradiance(tilt, azimuth, sun["apparent_zenith"].to_numpy(),
                                                sun["azimuth"].to_numpy(), hourly["dni"].to_numpy(),
                                                hourly["ghi"].to_numpy(), hourly["dhi"].to_numpy(), albedo=ALBEDO,
                                                model="isotropic")["poa_global"]
    poa = pd.Series(np.clip(np.nan_to_num(np.asarray(poa, dtype=float)), 0.0, None), index=hourly.index)
    by_month = poa.groupby(poa.index.month)
    daily = by_month.sum() / 1000.0 / (by_month.size() / 24.0)  # Wh/m^2 in 1 h -> kWh/m^2/d
    source = (f"{what} at latitude {latitude_deg:.3f}, longitude {longitude_deg:.3f}, hourly GHI/DNI/DHI transposed "
              f"to a panel tilted {tilt:.0f} deg facing the equator (isotropic sky, albedo {ALBEDO:g})")
    return pd.DataFrame({"month": daily.index.astype(np.int64), "irradiation_kwh_per_m2_day": daily.to_numpy(),
                         "source": source})


__all__ = ["read_irradiation", "read_monthly_irradiation", "read_hourly", "detect", "monthly_plane_of_array", "GHI_MAX_RANGE_W_PER_M2", "KINDS"]
