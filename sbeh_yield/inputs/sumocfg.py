"""SUMO configuration files (``.sumocfg``) read by SUMO's own rules.

The options are read with sumolib's reader (:func:`sumolib.options.readOptions`) and checked
against the option template of the installed ``sumo`` (``sumo --save-template``: every option
SUMO knows, its synonyms, type and section), so a configuration SUMO accepts is accepted here
and one SUMO refuses is refused with one line naming the file and the option:

- names: an option SUMO does not know (synonyms such as ``n`` or ``net`` for ``net-file`` are
  known) or one given twice is an error, as in SUMO;
- values: ``TIME`` in seconds or ``[D:]H:M:S`` (:func:`sumolib.miscutils.parseTime`), ``INT``,
  ``FLOAT`` and ``BOOL`` (SUMO's spellings: true/false, 1/0, yes/no, on/off, x/-, t/f);
- files: relative paths are relative to the configuration file's folder (as SUMO resolves
  them), lists are split at commas with the spaces around names dropped, ``.gz`` inputs are
  read as SUMO reads them; a missing input file is an error naming the option.

Every option is then used, passed on to SUMO, or ignored with a :class:`SumoConfigWarning`
naming it:

- used by the scenario: ``net-file``, ``route-files``, ``additional-files``, ``begin``,
  ``end`` (the simulated period unless ``scenario.toml`` sets one), ``seed`` (the run's seed
  unless ``[run] seeds`` lists others), ``step-length`` and ``step-method.ballistic`` (the
  axle timing needs them) and ``scale`` (day types multiply it); SUMO still gets the last
  three;
- ignored: GUI-only options, outputs (the run writes its own reports: tripinfo, fcd, summary,
  device outputs...), messages and logs (``log``, ``verbose``...), the configuration handling
  options (``save-configuration`` would make SUMO stop), the TraCI server (SUMO runs in
  process) and ``random`` (a seed drawn from the clock would make runs unrepeatable);
- every other option goes to SUMO unchanged (files made absolute), through a cleaned
  configuration file (:func:`run_config`) that the run's command line overrides where both
  set an option.
"""

from __future__ import annotations

import functools
import gzip
import json
import os
import subprocess
import warnings
import xml.etree.ElementTree as ET
import xml.sax
from dataclasses import dataclass, field
from pathlib import Path

from sbeh_yield import cache, lifeline
from sbeh_yield.errors import InputError
from sbeh_yield.hashing import text_digest
from sbeh_yield import sumo as installed
from sbeh_yield.io import atomic_path


class SumoConfigWarning(UserWarning):
    """An option of a SUMO configuration that the run does not use (named in the message)."""


#: Options the scenario reads itself (SUMO gets the net, routes, additionals, period and seed
#: on the command line).
USED = ("net-file", "route-files", "additional-files", "begin", "end", "seed", "step-length",
        "step-method.ballistic", "scale")
#: Options read by the scenario that SUMO must also get from the cleaned configuration.
PASSED_USED = ("step-length", "step-method.ballistic", "scale")
#: Input file options whose files must exist.
_INPUT_SECTION = "input"
#: Device outputs whose names do not end with "output".
_DEVICE_OUTPUTS = ("device.ssm.file", "device.toc.file")
#: Why options of a SUMO section are ignored.
_IGNORED_SECTIONS = {
    "gui_only": "GUI only",
    "output": "an output (the run writes its own reports)",
    "report": "messages and logs (the run sets its own)",
    "configuration": "configuration handling (the run writes its own configuration)",
    "traci_server": "the TraCI server (the run drives SUMO in process)",
}
_IGNORED_OPTIONS = {
    "random": "a seed from the clock would make runs unrepeatable (the run sets --seed)",
}
#: Options of sumo-gui builds with optional features that neither this ``sumo`` nor its
#: ``sumo-gui`` template lists (SUMO's sumo-gui documentation: ``--osg-view`` needs a build with
#: OpenSceneGraph); a configuration made for such a build is run without them, with a warning.
_GUI_BUILD_OPTIONS = {"osg-view": "GUI only (sumo-gui with OpenSceneGraph)"}
_TRUE = ("true", "1", "yes", "on", "x", "t")
_FALSE = ("false", "0", "no", "off", "-", "f")


@dataclass(frozen=True)
class OptionSpec:
    """One SUMO option of the template: canonical ``name``, ``type`` (``TIME``, ``FILE``...),
    ``section`` (``input``, ``output``, ``gui_only``...)."""

    name: str
    type: str
    section: str


@dataclass(frozen=True)
class SumoConfig:
    """A validated SUMO configuration.

    ``options`` holds what SUMO gets from it (canonical names, files absolute) and ``ignored``
    the options left out, each with the reason. Times are [s]; None where the file has none.
    """

    path: Path
    net_file: Path | None
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    begin_s: float | None
    end_s: float | None
    step_length_s: float
    ballistic: bool
    seed: int | None
    scale: float
    options: dict[str, str] = field(default_factory=dict)
    ignored: dict[str, str] = field(default_factory=dict)


# --- SUMO's option template --------------------------------------------------------------------

@functools.lru_cache(maxsize=1)
def sumo_template() -> tuple[dict[str, OptionSpec], dict[str, str]]:
    """Every option of the installed ``sumo`` (``sumo --save-template``) and its synonyms.

    Returns ``({name: OptionSpec}, {synonym or name: name})``. Kept in the cache folder (an
    entry of kind ``template``: :func:`sbeh_yield.cache.ensure`, checked against the
    digest the product recorded), keyed by the binary's path, size and modification time (0.05 s
    a run otherwise).
    """

    installed.sumo_home()
    binary = Path(installed.sumo_binary("sumo"))
    st = binary.stat()
    key = text_digest(f"{cache.LAYOUT}|{binary.resolve()}|{st.st_size}|{st.st_mtime_ns}")[:24]

    def build(tmp: Path) -> None:
        specs, names = _saved_template(binary)
        (tmp / "template.json").write_text(json.dumps([{k: [v.type, v.section] for k, v in specs.items()}, names]))

    entry = cache.ensure(installed.cache_root() / "template" / key, build)
    specs_raw, names = json.loads((entry.path / "template.json").read_text())
    return {k: OptionSpec(k, *v) for k, v in specs_raw.items()}, names


def _saved_template(binary: Path) -> tuple[dict[str, OptionSpec], dict[str, str]]:
    """``sumo --save-template`` read into ``({name: OptionSpec}, {synonym or name: name})``."""
    with lifeline.temporary_folder("sumocfg") as tmp:
        path = Path(tmp) / "template.xml"
        res = subprocess.run([str(binary), "--save-template", str(path)],
                             capture_output=True, text=True)
        if res.returncode != 0 or not path.is_file():  # pragma: no cover - a broken SUMO
            raise RuntimeError(f"sumo --save-template failed: {res.stderr.strip()}")
        root = ET.parse(path).getroot()
    specs, names = {}, {}
    for section in root:
        for opt in section:
            spec = OptionSpec(opt.tag, opt.get("type", "STR"), section.tag)
            specs[opt.tag] = spec
            names[opt.tag] = opt.tag
            for syn in (opt.get("synonymes") or "").split():
                names.setdefault(syn, opt.tag)
    return specs, names


# --- reading -----------------------------------------------------------------------------------

def _raw_options(path: Path) -> list[tuple[str, str]]:
    """``(tag, value)`` of every element with a ``value`` (sumolib's reader), in file order."""
    import sumolib.options

    try:
        if str(path).endswith(".gz"):
            with gzip.open(path, "rb") as fh:
                handler = sumolib.options.OptionReader()
                xml.sax.parse(fh, handler)
                opts = handler.opts
        else:
            opts = sumolib.options.readOptions(str(path))
    except xml.sax.SAXParseException as err:
        raise InputError(f"malformed XML ({err.getMessage()})", file=path,
                         field=f"line {err.getLineNumber()}") from None
    except OSError as err:
        raise InputError(f"cannot read ({err.strerror or err})", file=path) from None
    return [(o.name, o.value) for o in opts]


def parse_time(text: str, path: Path, name: str) -> float:
    """Seconds of a SUMO time value: seconds or ``[D:]H:M:S`` (sumolib's rules) [s]."""
    from sumolib.miscutils import parseTime

    try:
        value = parseTime(text.strip())
    except (ValueError, IndexError):
        value = None
    if value is None:
        raise InputError(f"expected a time in seconds or H:M:S, got {text!r}", file=path,
                         field=name)
    return float(value)


def parse_bool(text: str, path: Path, name: str) -> bool:
    """A SUMO boolean (true/false, 1/0, yes/no, on/off, x/-, t/f; any case)."""
    low = text.strip().lower()
    if low in _TRUE:
        return True
    if low in _FALSE:
        return False
    raise InputError(f"expected true or false, got {text!r}", file=path, field=name)


def _check_value(spec: OptionSpec, text: str, path: Path) -> None:
    """Raise :class:`InputError` if SUMO would refuse ``text`` for ``spec``."""
    kind = spec.type  # the template's types: BOOL, FILE, FLOAT, INT, STR, STR[], TIME
    try:
        if kind == "INT":
            int(text.strip())
        elif kind == "FLOAT":
            float(text.strip())
    except ValueError:
        what = "an integer" if kind == "INT" else "a number"
        raise InputError(f"expected {what}, got {text!r}", file=path, field=spec.name) from None
    if kind == "TIME":
        parse_time(text, path, spec.name)
    elif kind == "BOOL":
        parse_bool(text, path, spec.name)


def split_files(text: str) -> list[str]:
    """File names of a SUMO file list: split at commas, spaces around each name dropped."""
    return [part.strip() for part in text.split(",") if part.strip()]


def _files(text: str, base: Path, path: Path, name: str, must_exist: bool) -> tuple[Path, ...]:
    out = []
    for part in split_files(text):
        p = Path(part) if Path(part).is_absolute() else (base / part)
        p = Path(os.path.abspath(p))
        if must_exist and not p.exists():
            raise InputError(f"file not found: {p}", file=path, field=name)
        out.append(p)
    return tuple(out)


def _ignore_reason(spec: OptionSpec) -> str | None:
    if spec.name in _IGNORED_OPTIONS:
        return _IGNORED_OPTIONS[spec.name]
    if spec.name.endswith("output") or spec.name in _DEVICE_OUTPUTS:
        return _IGNORED_SECTIONS["output"]
    return _IGNORED_SECTIONS.get(spec.section)


def read_sumocfg(path: str | Path, *, warn: bool = True) -> SumoConfig:
    """Read and validate a SUMO configuration file.

    Parameters
    ----------
    path : path-like
        The ``.sumocfg`` (or ``.sumocfg.gz``).
    warn : bool
        Emit a :class:`SumoConfigWarning` naming the ignored options (one per reason; once per
        file and process).

    Raises
    ------
    InputError
        Naming the file and the option (or line) for malformed XML, an option SUMO does not
        know or one given twice, a value SUMO would refuse, a missing input file.
    """
    path = Path(os.path.abspath(path))
    if not path.is_file():
        raise InputError("file not found", file=path)
    specs, names = sumo_template()
    base = path.parent
    seen: dict[str, str] = {}
    options: dict[str, str] = {}
    ignored: dict[str, str] = {}
    for tag, value in _raw_options(path):
        if tag not in names and tag in _GUI_BUILD_OPTIONS:
            ignored[tag] = _GUI_BUILD_OPTIONS[tag]
            continue
        if tag not in names:
            raise InputError(f"no SUMO option named {tag!r}", file=path, field=tag)
        spec = specs[names[tag]]
        if spec.name in seen:
            raise InputError(f"given twice (as {seen[spec.name]!r} and {tag!r})", file=path,
                             field=spec.name)
        seen[spec.name] = tag
        reason = _ignore_reason(spec)
        if reason is not None:
            ignored[spec.name] = reason
            continue
        _check_value(spec, value, path)
        if spec.type == "FILE":
            files = _files(value, base, path, spec.name,
                           must_exist=spec.section == _INPUT_SECTION or spec.name in USED)
            value = ",".join(str(p) for p in files)
        options[spec.name] = value

    def files(name: str) -> tuple[Path, ...]:
        return tuple(Path(p) for p in split_files(options.get(name, "")))

    nets = files("net-file")
    if len(nets) > 1:
        raise InputError("expected one network file", file=path, field="net-file")
    times = {k: parse_time(options[k], path, k) for k in ("begin", "end", "step-length")
             if k in options}
    end = times.get("end")
    if times.get("step-length", 1.0) <= 0:
        raise InputError(f"must be > 0, got {options['step-length']!r}", file=path,
                         field="step-length")
    scale = float(options.get("scale", "1"))
    if scale < 0:
        raise InputError(f"must be >= 0, got {options['scale']!r}", file=path, field="scale")
    cfg = SumoConfig(
        path=path, net_file=nets[0] if nets else None, route_files=files("route-files"),
        additional_files=files("additional-files"), begin_s=times.get("begin"),
        end_s=None if end is None or end < 0 else end,  # SUMO's -1: no end
        step_length_s=times.get("step-length", 1.0),
        ballistic=parse_bool(options.get("step-method.ballistic", "false"), path,
                             "step-method.ballistic"),
        seed=int(options["seed"]) if "seed" in options else None, scale=scale,
        options={k: v for k, v in options.items() if k not in USED or k in PASSED_USED},
        ignored=ignored)
    if warn and ignored:
        _warn_ignored(path, ignored)
    return cfg


#: Configurations already warned about in this process (a batch loads a scenario per unit).
_WARNED: set[tuple[Path, float]] = set()


def _warn_ignored(path: Path, ignored: dict[str, str]) -> None:
    key = (path, path.stat().st_mtime)
    if key in _WARNED:
        return
    _WARNED.add(key)
    by_reason: dict[str, list[str]] = {}
    for name, reason in ignored.items():
        by_reason.setdefault(reason, []).append(name)
    for reason, opts in by_reason.items():  # shown as "<config file>:0: SumoConfigWarning: ..."
        warnings.warn_explicit(f"option(s) {', '.join(opts)} ignored: {reason}",
                               SumoConfigWarning, filename=str(path), lineno=0,
                               module=__name__)


# --- writing -----------------------------------------------------------------------------------

def write_config(options: dict[str, str], path: str | Path) -> Path:
    """A SUMO configuration holding ``options`` (canonical names), in SUMO's sections.

    Written atomically; empty sections are left out (SUMO would read one as an option).
    """
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_bytes(config_bytes(options))
    return path


def config_bytes(options: dict[str, str]) -> bytes:
    """The XML of :func:`write_config`."""
    specs, _ = sumo_template()
    root = ET.Element("configuration")
    sections: dict[str, ET.Element] = {}
    for name, value in options.items():
        section = specs[name].section if name in specs else "processing"
        if section not in sections:
            sections[section] = ET.SubElement(root, section)
        ET.SubElement(sections[section], name, value=str(value))
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True)


def run_config(options: dict[str, str], cache_dir: Path | None = None) -> Path | None:
    """The cleaned configuration SUMO runs with (None if there is no option to give).

    A cache entry (:func:`sbeh_yield.cache.ensure`, kind ``sumocfg``) keyed by the
    options (its whole content), so runs in parallel share one file and nothing is written into
    the scenario folder; an entry whose bytes are not what the product recorded (an option added
    by hand) is discarded and written again before SUMO reads it.
    """
    if not options:
        return None

    options = dict(sorted(options.items()))  # one order, one file
    text = "\n".join(f"{k}={v}" for k, v in options.items())
    base = Path(cache_dir) if cache_dir is not None else installed.cache_root()
    key = text_digest(f"{cache.LAYOUT}\n{text}")[:24]
    def build(tmp: Path) -> None:
        write_config(options, tmp / "run.sumocfg")

    entry = cache.ensure(base / "sumocfg" / key, build)
    if (entry.path / "run.sumocfg").read_bytes() != config_bytes(options):  # written by other code
        cache.discard(entry.path, "its configuration is not what these options make")
        entry = cache.ensure(base / "sumocfg" / key, build)
    return entry.path / "run.sumocfg"


__all__ = ["SumoConfig", "SumoConfigWarning", "OptionSpec", "read_sumocfg", "write_config",
           "run_config", "sumo_template", "parse_time", "parse_bool", "split_files"]
