"""Strict TOML reading: every problem becomes a one-line :class:`InputError` naming file and field."""

from __future__ import annotations

import math
import re
import tomllib
from pathlib import Path
from typing import Any, Iterable

from sbeh_yield.errors import InputError


#: Characters no input text may hold: C0 controls but tab, line feed and carriage return; DEL;
#: C1 controls; Unicode line and paragraph separators (Python splits lines there, CSV readers do not).
CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\u2028\u2029]")


def utf8(data: bytes, path: str | Path, *, bom: bool = True) -> str:
    """``data`` (the bytes of ``path``) as text; bytes that are not UTF-8 are one
    :class:`InputError` naming the file, the line and the byte. ``bom``: drop a byte-order mark."""
    try:
        return data.decode("utf-8-sig" if bom else "utf-8")
    except UnicodeDecodeError as err:
        line = data[:err.start].count(b"\n") + 1
        raise InputError(f"not UTF-8 text (byte 0x{data[err.start]:02x}); save the file as UTF-8",
                         file=path, field=f"line {line}") from None


def control_character(text: str, path: str | Path, what: str = "") -> None:
    """Refuse a control character in ``text`` (see :data:`CONTROL`): one :class:`InputError`
    naming the file and the line (or ``what``)."""
    m = CONTROL.search(text)
    if m is not None:
        line = text.count("\n", 0, m.start()) + 1
        raise InputError(f"control character U+{ord(m.group()):04X} (ids and values must be printable text)",
                         file=path, field=what or f"line {line}")


def load_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML file; a missing, unreadable, non-UTF-8 or malformed file, or a control
    character in a key or string, is an :class:`InputError`."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError("file not found", file=path) from None
    except OSError as err:
        raise InputError(f"cannot read ({err.strerror})", file=path) from None
    try:
        table = tomllib.loads(utf8(data, path, bom=False))
    except tomllib.TOMLDecodeError as err:
        raise InputError(f"malformed TOML ({err})", file=path) from None
    _no_control(table, path, "")
    return table


def _no_control(value: Any, path: Path, where: str) -> None:
    """Refuse control characters (escaped ones: ``"\\u0000"``) in the keys and strings of a table."""
    if isinstance(value, dict):
        for k, v in value.items():
            field = f"{where}.{k}" if where else str(k)
            control_character(str(k).replace("\t", " "), path, field)
            _no_control(v, path, field)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _no_control(v, path, f"{where}[{i}]")
    elif isinstance(value, str):
        control_character(value, path, where)


def check_keys(table: dict, allowed: Iterable[str], *, file: Path | str, where: str = "") -> None:
    """Refuse unknown keys (typos must not silently fall back to defaults)."""
    allowed = set(allowed)
    for key in table:
        if key not in allowed:
            raise InputError(
                f"unknown key (allowed: {', '.join(sorted(allowed))})",
                file=file, field=f"{where}.{key}" if where else key,
            )


def number(table: dict, key: str, *, file: Path | str, where: str = "", minimum: float | None = None,
           positive: bool = False, default: float | None = None) -> float:
    """A finite float from ``table[key]``.

    ``positive`` demands > 0; ``minimum`` demands >= minimum. A missing key without a default,
    a non-number, NaN or infinity is an :class:`InputError`.
    """
    field = f"{where}.{key}" if where else key
    if key not in table:
        if default is None:
            raise InputError("missing value", file=file, field=field)
        return float(default)
    raw = table[key]
    if isinstance(raw, bool) or not isinstance(raw, (int, float)):
        raise InputError(f"expected a number, got {raw!r}", file=file, field=field)
    value = float(raw)
    if not math.isfinite(value):
        raise InputError(f"must be finite, got {raw!r}", file=file, field=field)
    if positive and value <= 0:
        raise InputError(f"must be > 0, got {raw!r}", file=file, field=field)
    if minimum is not None and value < minimum:
        raise InputError(f"must be >= {minimum:g}, got {raw!r}", file=file, field=field)
    return value


def table(doc: dict, key: str, *, file: Path | str, where: str = "", required: bool = True) -> dict:
    """The sub-table ``doc[key]`` (``{}`` if absent and not ``required``); a missing or non-table
    value is an :class:`InputError` naming ``file`` and the field."""
    field = f"{where}.{key}" if where else key
    value = doc.get(key, None)
    if value is None:
        if required:
            raise InputError("missing table", file=file, field=field)
        return {}
    if not isinstance(value, dict):
        raise InputError("expected a table", file=file, field=field)
    return value


def text(doc: dict, key: str, *, file: Path | str, where: str = "") -> str:
    """A non-empty string from ``doc[key]``; anything else is an :class:`InputError`."""
    v = doc.get(key)
    if not isinstance(v, str) or not v.strip():
        raise InputError("expected a non-empty string", file=file, field=f"{where}.{key}" if where else key)
    return v


def need_source(sources: dict, name: str, *, file: Path | str) -> None:
    """An :class:`InputError` unless ``sources[name]`` is a non-empty string (every number a file
    states needs its source)."""
    s = sources.get(name)
    if not isinstance(s, str) or not s.strip():
        raise InputError("value has no source (add it to [sources])", file=file, field=f"sources.{name}")


def resolve_path(p: Path, file, field: str | None) -> Path:
    """``p.resolve()`` of a file named in ``file``'s ``field``, with a symlink loop (or an
    unreadable link) as an :class:`InputError`."""
    try:
        return Path(p).resolve()
    except (RuntimeError, OSError) as err:  # Python < 3.13 raises RuntimeError on a loop
        raise InputError(f"cannot resolve {p} ({'symlink loop' if 'loop' in str(err).lower() else err})",
                         file=file, field=field) from None
