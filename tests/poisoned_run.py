"""Draw constructions with a poisoned analytic, in a process of its own (audit hooks stay).

``python tests/poisoned_run.py [--path DIR --package PKG] [--cli] [NAME ...]`` installs, before
any construction is imported,

- a ``sys.meta_path`` finder that refuses to import any module named ``analytic`` (``*.analytic``),
- an audit hook that refuses to open a file named ``analytic.py`` (or its compiled ``.pyc``),
  and refuses to create a process (``subprocess.Popen``, ``os.system``, ``os.exec*``,
  ``os.posix_spawn``, ``os.spawn*``, ``os.fork``),

then validates and drafts every construction named (default: every built-in one; with
``--package``, the ``CONSTRUCTIONS`` of that package under ``DIR``) at its defaults, and prints one
JSON object: per construction its readings by name, or ``{"error": "…"}``. With ``--cli`` it also
runs ``monge protocol NAME --format json`` in-process for each of them, and ``monge build PLATE
--format svg`` and the API's ``plates.api.make(PLATE).svg()`` for every catalogue plate but the
figures of the equations (``PlateDef.from_equations``). Audit hooks cannot be removed: that is
why this runs in a process of its own.
"""

from __future__ import annotations

import importlib.abc
import json
import os
import sys
from pathlib import Path
from typing import Any

REFUSED_EVENTS = {
    "subprocess.Popen",
    "os.system",
    "os.exec",
    "os.posix_spawn",
    "os.spawn",
    "os.fork",
    "os.forkpty",
    "pty.spawn",
}


class Poisoned(Exception):
    """The drawing reached for the analytic solution."""


class BlockAnalytic(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname: str, path: Any, target: Any = None) -> None:
        if fullname.rpartition(".")[2] == "analytic":
            raise ImportError(f"poisoned: import of {fullname} refused")
        return None


def _analytic_file(p: object) -> bool:
    if isinstance(p, int):
        return False
    name = os.path.basename(os.fsdecode(p)) if isinstance(p, (str, bytes, os.PathLike)) else ""
    return name == "analytic.py" or (name.startswith("analytic.") and name.endswith(".pyc"))


def hook(event: str, args: tuple[Any, ...]) -> None:
    if event == "open" and args and _analytic_file(args[0]):
        raise Poisoned(f"poisoned: open of {args[0]} refused")
    if event in REFUSED_EVENTS:
        raise Poisoned(f"poisoned: {event} refused")


def main(argv: list[str]) -> int:
    cli = "--cli" in argv
    argv = [a for a in argv if a != "--cli"]
    path = package = None
    if "--path" in argv:
        i = argv.index("--path")
        path, argv = argv[i + 1], argv[:i] + argv[i + 2 :]
    if "--package" in argv:
        i = argv.index("--package")
        package, argv = argv[i + 1], argv[:i] + argv[i + 2 :]
    sys.meta_path.insert(0, BlockAnalytic())
    sys.addaudithook(hook)
    root = Path(__file__).resolve().parents[1]
    sys.path.insert(0, str(root))
    if path:
        sys.path.insert(0, path)
    from constructions.registry import builtin
    from drafting.tools.steps import readings

    if package:
        import importlib

        table = {c.name: c for c in importlib.import_module(package).CONSTRUCTIONS}
    else:
        table = {n: c for n, c in builtin().items() if c.draft is not None}
    names = argv or sorted(table)
    out: dict[str, Any] = {}
    for name in names:
        c = table[name]
        try:
            values = dict(c.defaults)
            c.validate(values)
            steps, _ = c.run(values, c.frame(values))
            out[name] = {k: r.value for k, r in readings(steps).items()}
        except BaseException as exc:
            out[name] = {"error": f"{type(exc).__name__}: {exc}"}
    if cli:
        import contextlib
        import io
        import tempfile

        from plates.catalogue import PLATES
        from plates.cli import main as monge

        runs = [(name, ["protocol", name, "--format", "json"]) for name in names]
        if not package:
            plates = sorted(n for n, p in PLATES.items() if not p.from_equations)
            runs += [(plate, ["build", plate, "--format", "svg", "--out", "OUT"]) for plate in plates]
        for name, args in runs:
            with tempfile.TemporaryDirectory() as tmp:
                args = [tmp if a == "OUT" else a for a in args]
                buf, err = io.StringIO(), io.StringIO()
                try:
                    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(err):
                        rc = monge(args)
                except BaseException as exc:
                    rc, err = 99, io.StringIO(f"{type(exc).__name__}: {exc}")
                out[f"{name} {args[0]}"] = {"rc": rc, "stderr": err.getvalue()[-500:]}
        if not package:
            from plates import api

            for plate in plates:
                try:
                    svg = api.make(plate).svg()
                    out[f"{plate} api"] = {"ok": svg.startswith("<?xml") or svg.startswith("<svg")}
                except BaseException as exc:
                    out[f"{plate} api"] = {"error": f"{type(exc).__name__}: {exc}"}
    print(json.dumps(out, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
