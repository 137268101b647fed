"""CSV tables of ids and numbers: comments only where a line starts with ``#``.

Ids are opaque strings: an edge id ``240042194#0`` or a bump id ``a # b`` is a value, never a
comment (pandas' ``comment="#"`` would cut the line there). A line whose first non-blank
character is ``#`` is a comment; blank lines are skipped; cells are stripped of surrounding
spaces; quoting is the CSV standard's (RFC 4180: ``"a, b"`` holds a comma, ``""`` a quote).
Every row keeps its line number in the file, for errors that name the line.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Iterator

import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.io import atomic_path
from sbeh_yield.inputs.tomlio import control_character, utf8

#: Column holding each row's line number in the file (1-based).
LINE = "_line"


def is_comment(line: str) -> bool:
    """True for a comment line (first non-blank character ``#``) or a blank line."""
    text = line.strip()
    return not text or text.startswith("#")


def read_text(path: Path) -> str:
    """A UTF-8 text file's content (a byte-order mark dropped); one-line errors naming the file
    (and the line: bytes that are not UTF-8, a control character such as NUL)."""

    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise InputError("file not found", file=path) from None
    except OSError as err:
        raise InputError(f"cannot read ({err.strerror})", file=path) from None
    text = utf8(data, path)
    control_character(text, path)
    return text


def read_csv_table(path: str | Path) -> pd.DataFrame:
    """All cells of a CSV file as stripped strings, one row per data line, plus ``_line``.

    Raises
    ------
    InputError
        File missing or unreadable, not UTF-8, no header, a row longer than the header, or
        an unterminated quote (naming the line).
    """
    path = Path(path)
    text = read_text(path)
    current = [0]

    def data_lines() -> Iterator[str]:
        for number, line in enumerate(text.splitlines(keepends=True), start=1):
            current[0] = number
            if not is_comment(line):
                yield line

    rows, lines = [], []
    reader = csv.reader(data_lines(), strict=True)
    try:
        for cells in reader:
            rows.append([c.strip() for c in cells])
            lines.append(current[0])
    except csv.Error as err:
        raise InputError(f"malformed CSV ({err})", file=path, field=f"line {current[0]}") from None
    if not rows:
        raise InputError("empty file (no header)", file=path)
    header, body, body_lines = rows[0], rows[1:], lines[1:]
    if any(not c for c in header) or len(set(header)) != len(header):
        raise InputError(f"header needs distinct non-empty column names, got {','.join(header)!r}",
                         file=path, field=f"line {lines[0]}")
    out = []
    for cells, line in zip(body, body_lines):
        if len(cells) > len(header):
            raise InputError(f"{len(cells)} cells, the header has {len(header)}", file=path,
                             field=f"line {line}")
        out.append(cells + [""] * (len(header) - len(cells)))
    df = pd.DataFrame(out, columns=header, dtype=object)
    df[LINE] = body_lines
    return df


def write_csv_table(df: pd.DataFrame, path: str | Path) -> Path:
    """Write ``df`` as CSV that :func:`read_csv_table` reads back cell for cell, atomically.

    Text cells are quoted (an id starting with ``#`` is then not a comment line); numbers are
    written as Python's shortest round-trip form.
    """

    path = Path(path)
    with atomic_path(path) as tmp:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            writer = csv.writer(fh, quoting=csv.QUOTE_NONNUMERIC, lineterminator="\n")
            writer.writerow([str(c) for c in df.columns])
            for row in df.itertuples(index=False):
                writer.writerow([_cell(v) for v in row])
    return path


def _cell(value):
    if isinstance(value, bool) or value is None:
        return "" if value is None else str(value).lower()
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return value  # QUOTE_NONNUMERIC leaves numbers bare
    try:
        import numpy as np

        if isinstance(value, np.generic):
            return value.item()
    except ImportError:  # pragma: no cover
        pass
    return str(value)



def first_duplicate(df, keys: list[str]) -> tuple[dict, list[int]] | None:
    """The first row whose ``keys`` appear again, and the file lines (column ``line``) of every
    row with those keys; None when each combination appears once."""
    dup = df[df.duplicated(keys, keep=False)]
    if not len(dup):
        return None
    first = dup.iloc[0]
    return first.to_dict(), dup[(dup[keys] == first[keys]).all(axis=1)]["line"].tolist()


__all__ = ["read_csv_table", "write_csv_table", "is_comment", "first_duplicate", "LINE"]
