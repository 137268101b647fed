"""Write the SYNTHETIC weather files of this folder (not measured: for tests only).

    python tests/data/weather/make_weather.py

One typical year at a made-up site near Turin (latitude 45.07, longitude 7.69, 240 m): pvlib's
Ineichen clear sky (its bundled Linke turbidity, offline) times a deterministic cloudiness that
repeats every 5 days (clear, thin cloud, overcast, broken, clear), written in the three formats
``sbeh_yield.inputs.weather`` reads, gzipped:

- ``synthetic_pvgis_tmy.csv.gz``: PVGIS TMY CSV (hours in UTC, months from several years);
- ``synthetic.epw.gz``: EnergyPlus weather (hour-ending local standard time, UTC+1);
- ``synthetic_sam.csv.gz``: SAM CSV / NSRDB format (local standard time, UTC+1, values at :30).

Deterministic: the same files byte for byte on every run.
"""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pandas as pd
import pvlib

HERE = Path(__file__).resolve().parent
LAT, LON, ALT = 45.07, 7.69, 240.0
YEAR = 2019  # a common year
#: The TMY's month -> source year (as PVGIS picks one year per month).
MONTH_YEARS = {1: 2012, 2: 2015, 3: 2009, 4: 2016, 5: 2011, 6: 2019, 7: 2014, 8: 2010, 9: 2018, 10: 2013,
               11: 2017, 12: 2008}
CLOUD = np.array([1.0, 0.8, 0.25, 0.55, 0.95])  # kept share of clear-sky irradiance per day, repeating


def hours_utc() -> pd.DataFrame:
    """GHI, DNI, DHI [W/m^2] for every hour of YEAR (UTC, hour start), temperature [C]."""
    times = pd.date_range(f"{YEAR}-01-01", periods=8760, freq="h", tz="UTC")
    loc = pvlib.location.Location(LAT, LON, tz="UTC", altitude=ALT)
    sky = loc.get_clearsky(times + pd.Timedelta(minutes=30), model="ineichen")
    k = CLOUD[(np.arange(8760) // 24) % len(CLOUD)]
    ghi = sky["ghi"].to_numpy() * k
    dni = sky["dni"].to_numpy() * k ** 2
    dhi = np.clip(ghi - dni * np.cos(np.radians(loc.get_solarposition(times + pd.Timedelta(minutes=30))["zenith"]
                                                 .to_numpy().clip(0, 90))), 0, None)
    temp = 12.0 - 10.0 * np.cos(2 * np.pi * (np.arange(8760) / 8760.0 - 0.04)) + 5 * np.sin(
        2 * np.pi * ((np.arange(8760) % 24) - 9) / 24)
    return pd.DataFrame({"ghi": ghi.round(1), "dni": dni.round(1), "dhi": dhi.round(1), "temp": temp.round(1)},
                        index=times)


def pvgis_csv(h: pd.DataFrame) -> str:
    lines = ["Latitude (decimal degrees): 45.070", "Longitude (decimal degrees): 7.690", "Elevation (m): 240",
             "month,year"] + [f"{m},{y}" for m, y in MONTH_YEARS.items()]
    lines.append("time(UTC),T2m,RH,G(h),Gb(n),Gd(h),IR(h),WS10m,WD10m,SP")
    for t, r in h.iterrows():
        y = MONTH_YEARS[t.month]
        lines.append(f"{y}{t:%m%d:%H%M},{r.temp:.2f},60.0,{r.ghi:.1f},{r.dni:.1f},{r.dhi:.1f},300.0,2.0,180.0,98500.0")
    lines += ["T2m: 2-m air temperature (degree Celsius)", "G(h): Global irradiance on the horizontal plane (W/m2)",
              "Gb(n): Beam/direct irradiance on a plane always normal to sun rays (W/m2)",
              "Gd(h): Diffuse irradiance on the horizontal plane (W/m2)",
              "PVGIS (c) European Union, 2001-2024 -- SYNTHETIC file for sbeh-yield tests, not PVGIS data"]
    return "\r\n".join(lines) + "\r\n"


def epw(h: pd.DataFrame) -> str:
    local = h.copy()
    local.index = h.index.tz_convert("Etc/GMT-1")  # UTC+1 standard time
    local = local.sort_index()
    # EPW hours end at 1..24 local standard time: roll the UTC year into local order
    head = ["LOCATION,Synthetic Turin,TO,ITA,SYNTHETIC for sbeh-yield tests,160590,45.07,7.69,1.0,240.0",
            "DESIGN CONDITIONS,0", "TYPICAL/EXTREME PERIODS,0", "GROUND TEMPERATURES,0",
            "HOLIDAYS/DAYLIGHT SAVINGS,No,0,0,0", "COMMENTS 1,SYNTHETIC: pvlib clear sky x a repeating cloudiness",
            "COMMENTS 2,made by tests/data/weather/make_weather.py", "DATA PERIODS,1,1,Data,Sunday, 1/ 1,12/31"]
    rows = []
    vals = h.to_numpy()
    for i in range(8760):  # local standard hour i of the year: UTC hour i - 1 (wrapping)
        g, n, d, tmp = vals[(i - 1) % 8760]
        t = pd.Timestamp(f"{YEAR}-01-01") + pd.Timedelta(hours=i)
        rows.append(f"{YEAR},{t.month},{t.day},{t.hour + 1},60,A7A7A7A7*0?9?9?9?9?9?9?9A7A7A7A7A7A7*0E8*0*0,"
                    f"{tmp:.1f},5.0,60,98500,0,1415,300,{g:.0f},{n:.0f},{d:.0f},999999,999999,999999,9999,180,2.0,"
                    "5,5,20.0,77777,9,999999999,10,0.1,0,88,0.2,0.0,1.0")
    return "\n".join(head + rows) + "\n"


def sam_csv(h: pd.DataFrame) -> str:
    meta_names = ("Source,Location ID,City,State,Country,Latitude,Longitude,Time Zone,Elevation,Local Time Zone,"
                  "DHI Units,DNI Units,GHI Units,Temperature Units,Version")
    meta_vals = "SYNTHETIC for sbeh-yield tests,0,Synthetic Turin,-,Italy,45.07,7.69,1,240,1,w/m2,w/m2,w/m2,c,synthetic"
    lines = [meta_names, meta_vals, "Year,Month,Day,Hour,Minute,GHI,DNI,DHI,Temperature"]
    vals = h.to_numpy()
    for i in range(8760):
        g, n, d, tmp = vals[(i - 1) % 8760]
        t = pd.Timestamp(f"{YEAR}-01-01") + pd.Timedelta(hours=i)
        lines.append(f"{YEAR},{t.month},{t.day},{t.hour},30,{g:.0f},{n:.0f},{d:.0f},{tmp:.1f}")
    return "\n".join(lines) + "\n"


def write(name: str, text: str) -> Path:
    path = HERE / name
    path.write_bytes(gzip.compress(text.encode(), mtime=0))
    return path


def main() -> None:
    h = hours_utc()
    for name, text in (("synthetic_pvgis_tmy.csv.gz", pvgis_csv(h)), ("synthetic.epw.gz", epw(h)),
                       ("synthetic_sam.csv.gz", sam_csv(h))):
        print(write(name, text))


if __name__ == "__main__":
    main()
