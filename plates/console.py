"""The command line's output: standard output written so that a closed pipe or a full disk is
noticed (and reported in one line by :func:`plates.cli.main`), ``--format csv``, and a progress
line on a terminal for what runs longer than a second."""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING, Any, TextIO

if TYPE_CHECKING:
    import threading

PROGRESS_AFTER = 1.0  #: seconds before a progress line appears


class OutputLost(Exception):
    """Standard output could not be written (a closed pipe, a full disk)."""

    def __init__(self, exc: OSError) -> None:
        super().__init__(str(exc))
        self.exc = exc


def emit(text: str) -> None:
    """Write ``text`` and a newline to standard output, flushed, so that a full disk or a closed
    pipe is noticed here (and reported in one line by :func:`main`)."""
    if sys.stdout is None:  # `monge list >&-`: no standard output to write to, nothing to say
        return
    try:
        sys.stdout.write(text + "\n")
        sys.stdout.flush()
    except OSError as exc:
        raise OutputLost(exc) from None


def silence_stdout() -> None:
    """Point the stdout descriptor at /dev/null, so that the interpreter's last flush of what is
    still buffered cannot fail a second time (see the Python docs on SIGPIPE)."""
    try:
        fd = sys.stdout.fileno()
    except (OSError, ValueError, AttributeError):  # a captured stream has none
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def _csv_rows(data: Any, prefix: str = "") -> Iterator[tuple[str, str]]:
    """JSON-ready data flattened to (dotted key, value): lists of 2–3 numbers by X, Y, Z (as the
    check table names them), other lists by index, ``None`` as an empty cell."""
    if isinstance(data, Mapping):
        for k, v in data.items():
            yield from _csv_rows(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(data, (list, tuple)):
        numbers = all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in data)
        names = "XYZ" if numbers and 2 <= len(data) <= 3 else [str(i) for i in range(len(data))]
        for name, v in zip(names, data, strict=False):
            yield from _csv_rows(v, f"{prefix}.{name}" if prefix else name)
    elif data is None:
        yield prefix, ""
    elif isinstance(data, bool):
        yield prefix, str(data).lower()
    elif isinstance(data, float):
        yield prefix, repr(data)
    else:
        yield prefix, str(data)


def to_csv(data: Any) -> str:
    """``--format csv``: a ``key,value`` header and one row per value of the JSON output."""
    import csv
    import io

    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(("key", "value"))
    writer.writerows(_csv_rows(data))
    return buf.getvalue().rstrip("\n")


def json_text(data: Any) -> str:
    return json.dumps(data, indent=2, ensure_ascii=False)


class Progress:
    """A line on a terminal's stderr while something runs longer than ``after`` seconds: what
    runs and the seconds so far, updated each second and cleared at the end. Silent when stderr
    is not a terminal (a log or a pipe wants the result, not a ticker)."""

    def __init__(self, text: str, stream: TextIO | None = None, after: float = PROGRESS_AFTER) -> None:
        self.text = text
        self.stream = stream if stream is not None else sys.stderr
        self.after = after
        self._stop: threading.Event | None = None
        self._thread: threading.Thread | None = None
        self.shown = False

    def _run(self, stop: threading.Event) -> None:
        start = time.monotonic()
        if stop.wait(self.after):
            return
        while True:
            self.stream.write(f"\r{self.text} … {time.monotonic() - start:.0f} s")
            self.stream.flush()
            self.shown = True
            if stop.wait(1.0):
                return

    def __enter__(self) -> Progress:
        if self.stream.isatty():
            import threading  # only a terminal gets the ticker: kept out of start-up

            self._stop = threading.Event()
            self._thread = threading.Thread(target=self._run, args=(self._stop,), daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._stop is not None:
            self._stop.set()
        if self._thread is not None:
            self._thread.join()
            if self.shown:
                self.stream.write("\r\x1b[K")
                self.stream.flush()
