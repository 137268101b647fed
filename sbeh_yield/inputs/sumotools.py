"""SUMO's tools as subprocesses with the eclipse-sumo wheel's environment, and OSM files read
plain or gzipped (shared by :mod:`sbeh_yield.inputs.osm` and the demand it builds)."""

from __future__ import annotations

import gzip
import os
import subprocess
from pathlib import Path

from sbeh_yield.errors import InputError
from sbeh_yield import sumo as installed


def open_maybe_gz(path: Path):
    """A binary file object of ``path``, gunzipped if it starts with the gzip magic bytes."""
    with open(path, "rb") as fh:
        gz = fh.read(2) == b"\x1f\x8b"
    return gzip.open(path, "rb") if gz else open(path, "rb")


def tool_env() -> dict[str, str]:
    """The environment of a SUMO tool: SUMO_HOME and the wheel's PROJ database."""
    home = installed.sumo_home()
    env = dict(os.environ, SUMO_HOME=str(home))
    proj = home / "data" / "proj"
    if (proj / "proj.db").is_file():  # the wheel's PROJ database (netconvert's projection)
        env.setdefault("PROJ_DATA", str(proj))
        env.setdefault("PROJ_LIB", str(proj))
    return env


def run_tool(cmd: list[str], what: str, extract: Path, cwd: Path) -> subprocess.CompletedProcess:
    """Run one tool in ``cwd``; a failure is an :class:`InputError` naming ``what`` and the extract."""
    res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=tool_env())
    if res.returncode != 0:
        lines = [ln.strip() for ln in (res.stderr or res.stdout).splitlines()
                 if ln.strip() and "Warning" not in ln and "Quitting" not in ln]
        msg = " ".join(lines)[-300:] or f"exit status {res.returncode}"
        raise InputError(f"{what} failed: {msg}", file=extract)
    return res


def run_tools(cmds: dict[str, list[str]], extract: Path, cwd: Path) -> None:
    """Run independent tool calls at once (one per core is enough: they are single-threaded)."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=max(1, min(len(cmds), os.cpu_count() or 1))) as pool:
        futures = [pool.submit(run_tool, cmd, what, extract, cwd) for what, cmd in cmds.items()]
        for f in futures:
            f.result()  # the first failure's InputError



__all__ = ["open_maybe_gz", "tool_env", "run_tool", "run_tools"]
