"""The ``sbeh-yield`` command line. Bad input exits with status 2 and one line on stderr.

Each subcommand is a module of this package with ``register(sub)`` (its parser) and
``run(args)``; :data:`COMMANDS` lists them. Every command takes ``-q/--quiet`` (no progress or
notes on stderr, no warnings) and ``-v/--verbose`` (the steps of the work logged on stderr, each
with its time). Python's warnings (:class:`sbeh_yield.bounds.PlausibilityWarning`) go through
:mod:`logging`, one line each. Library code
names Python parameters in its errors (``drive``); :data:`FLAGS` shows them as the flags a user
typed (``--drive``).
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import importlib
import logging
import signal
import sys
import threading

from sbeh_yield import lifeline
from sbeh_yield.errors import InputError

#: The subcommands, each a module ``sbeh_yield.cli.<name>``.
COMMANDS = ("run", "crossing", "traffic", "counts", "site", "costs", "sweep", "report", "osm", "calibrate", "cache", "validate")
#: Python parameter -> command-line flag, for errors raised by library code.
FLAGS = {name: "--" + name.replace("_", "-") for name in (
    "drive", "seeds", "seed", "begin_s", "end_s", "workers", "scheduler", "engine", "design", "day_types",
    "store", "out", "top", "max_speed_kmh", "min_spacing_m", "junction_margin_m", "spacing_m", "max_lanes",
    "score", "crossing_speed_kmh", "candidates", "bumps", "speed_kmh", "axle_load_kg")}


def _version() -> str:
    from sbeh_yield import __version__

    return __version__


def build_parser() -> argparse.ArgumentParser:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("-q", "--quiet", action="store_true", help="no progress or notes on stderr")
    common.add_argument("-v", "--verbose", action="count", default=0, help="log the steps of the work on stderr")
    parser = argparse.ArgumentParser(prog="sbeh-yield", description=__doc__.split("\n\n")[0])
    parser.add_argument("--version", action="version", version=f"sbeh-yield {_version()}")
    sub = parser.add_subparsers(dest="command", required=True)
    add_parser = sub.add_parser
    sub.add_parser = lambda *a, **kw: add_parser(*a, parents=[common, *kw.pop("parents", [])], **kw)
    for name in COMMANDS:
        importlib.import_module(f"sbeh_yield.cli.{name}").register(sub)
    return parser


def _as_flags(err: InputError) -> InputError:
    """The error with a Python parameter shown as the flag the user typed."""
    if err.file is None and err.field in FLAGS:
        return InputError(err.detail, field=FLAGS[err.field])
    return err


#: Code where an exception raised by a signal handler is lost: Python that C calls back through
#: ctypes (llvmlite's callbacks while numba compiles or loads a kernel) prints it and goes on, so
#: a SIGTERM there would be swallowed and the run carry on.
_CALLBACK_CODE = ("/llvmlite/", "\\llvmlite\\")
#: Seconds after which a signal that arrived inside such a callback is raised again.
_RETRY_S = 0.05


class Interrupted(KeyboardInterrupt):
    """A signal ends the run. A subclass, not KeyboardInterrupt itself: CPython marks a
    KeyboardInterrupt that leaves code a C extension ran (``PyRun_*``) as unhandled and, at exit,
    kills the process with SIGINT even after the command caught it (exit -2, not 130)."""


def _terminate(signum, frame):  # pragma: no cover - exercised by the fault tests in a subprocess
    """SIGTERM (and SIGINT): :class:`Interrupted` in the main thread, which releases the pool and
    the temporary folders; inside a ctypes callback it is raised again once out of it (SIGALRM)."""
    while frame is not None:
        if any(part in frame.f_code.co_filename for part in _CALLBACK_CODE):
            signal.signal(signal.SIGALRM, _terminate)
            signal.setitimer(signal.ITIMER_REAL, _RETRY_S)
            return
        frame = frame.f_back
    raise Interrupted


def _handle_signals() -> dict:
    """Install :func:`_terminate` for SIGTERM, SIGINT and SIGALRM; the handlers it replaced."""
    return {sig: signal.signal(sig, _terminate) for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGALRM)}


def _restore_signals(previous: dict) -> None:
    signal.setitimer(signal.ITIMER_REAL, 0.0)
    for sig, handler in previous.items():
        signal.signal(sig, handler)


class _Log(logging.Handler):
    """The command's log on stderr, one line a record, above a progress bar if one is drawn
    (``tqdm.write``), each line with the seconds since the command started."""

    def __init__(self, start: float):
        super().__init__()
        self.start = start

    def emit(self, record: logging.LogRecord) -> None:
        try:
            text = " ".join(record.getMessage().split())  # one line, whatever the message holds
            kind = "" if record.levelno == logging.INFO else f"{record.levelname.lower()}: "
            if record.name == "py.warnings":
                kind = ""  # the warning's category names it
            line = f"sbeh-yield [{record.created - self.start:6.1f} s] {kind}{text}"
            if "tqdm" in sys.modules:
                from tqdm import tqdm

                tqdm.write(line, file=sys.stderr)
            else:
                print(line, file=sys.stderr, flush=True)
        except Exception:  # pragma: no cover - logging must not fail the command
            self.handleError(record)


def _one_line_warning(message, category, filename, lineno, line=None) -> str:
    """A warning as one line: its category and text (not Python's file:line and source line)."""
    return f"{category.__name__}: {message}"


@contextlib.contextmanager
def _logging(verbose: int, quiet: bool):
    """The command's logging: steps at INFO with ``-v`` (DEBUG with ``-vv``), Python's warnings
    through logging (``logging.captureWarnings``) one line each, and none of them with ``-q``;
    undone afterwards (tests and notebooks call :func:`main` many times)."""
    import time
    import warnings

    handler = _Log(time.time())
    level = logging.DEBUG if verbose > 1 else logging.INFO if verbose else logging.WARNING
    loggers = {name: logging.getLogger(name) for name in ("sbeh_yield", "py.warnings")}
    saved = {name: (lg.level, lg.propagate) for name, lg in loggers.items()}
    for name, lg in loggers.items():
        lg.addHandler(handler)
        lg.propagate = False
        lg.setLevel(logging.ERROR if quiet else level if name == "sbeh_yield" else logging.WARNING)
    formatwarning = warnings.formatwarning
    warnings.formatwarning = _one_line_warning
    logging.captureWarnings(True)
    try:
        yield
    finally:
        logging.captureWarnings(False)
        warnings.formatwarning = formatwarning
        for name, lg in loggers.items():
            lg.removeHandler(handler)
            lg.setLevel(saved[name][0])
            lg.propagate = saved[name][1]


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    in_main = threading.current_thread() is threading.main_thread()
    previous = _handle_signals() if in_main else None  # pools, temp folders released
    try:
        lifeline.sweep()  # temporary folders of killed runs
        with _logging(args.verbose, args.quiet):
            return int(args.func(args) or 0)
    except InputError as err:
        print(f"sbeh-yield: error: {_as_flags(err)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sbeh-yield: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (`... --json | head`): not an error of ours
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error at exit
        return 141
    except OSError as err:  # the machine, not the input: a full disk, a folder gone read-only
        where = f"{err.filename}: " if err.filename else ""
        print(f"sbeh-yield: error: {where}{err.strerror or err} (nothing half-written was left; earlier "
              "reports in --out are kept)", file=sys.stderr)
        return 1
    finally:
        if in_main:
            _restore_signals(previous)


def command_line() -> None:
    """The ``sbeh-yield`` program: :func:`main`, then exit without the interpreter's last garbage
    collections over every object pandas, numba and SUMO made (measured in benchmarks/README.md;
    everything is written and closed by then, and ``atexit`` work still runs). Not in :func:`main`,
    which tests and notebooks call: there frozen garbage would never be freed."""
    code = main()
    gc.freeze()
    sys.exit(code)


if __name__ == "__main__":
    command_line()
