"""Run a fuzz case and judge what the user would see.

A case runs in a worker process (typer's CliRunner, or ``python -m vehdyn`` in a child of the
worker), so a hang is a timeout the parent enforces by ending that worker, and no case can
leave state in the process that judges. The outcome classes:

OK (the program did right): OK-accepted, OK-help (help for no command), OK-one-line-error
(exit 2, one line 'error: ...' naming the file, key or option), SOLVER-FAILURE (exit 1, one
line), OK-case-failed (validate: exit 1, the table says why).
FAIL: TRACEBACK (an exception reached the user, or an exit code other than 0, 1, 2, 130),
HANG, MULTI-LINE, HUGE-ERROR (a line over 300 characters), ECHOES-INPUT (a dict or list of
the input in the line), VAGUE-ERROR (names no file, key or option), MALFORMED-ERROR (no
'error:'), USAGE-ERROR (typer's multi-line usage box), SUSPICIOUS-ACCEPT (input that must be
refused was accepted), LATE-REJECT (such input passed the loader and failed in the solver),
FALSE-REJECT (unchanged input refused), BAD-JSON (--json printed no strict JSON object).
"""

from __future__ import annotations

import base64
import json
import math
import multiprocessing
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import traceback
from multiprocessing.connection import wait
from pathlib import Path

from .mutations import TMP, Case

OK = {"OK-accepted", "OK-one-line-error", "SOLVER-FAILURE", "OK-case-failed", "OK-help"}
MAX_LINE = 300
MEMORY_LIMIT = 6 * 2**30
"""address space of a worker [byte]: a mutation that allocates without bound fails there"""


# --------------------------------------------------------------------------- materialise

def materialize(case: Case, folder: Path) -> None:
    """Write the case's files into folder ({tmp} in contents becomes the folder)."""
    folder.mkdir(parents=True, exist_ok=True)
    if case.copy:
        shutil.copytree(case.copy, folder / Path(case.copy).name, dirs_exist_ok=True)
    for name, text in case.files.items():
        _write(folder / name, text.replace(TMP, str(folder)).encode("utf-8"))
    for name, b64 in case.binary.items():
        _write(folder / name, base64.b64decode(b64))
    for name in case.folders:
        target = folder / name
        if target.is_file():
            target.unlink()
        target.mkdir(parents=True, exist_ok=True)


def _write(path: Path, content: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)


def argv_in(case: Case, folder: Path) -> list[str]:
    return [a.replace(TMP, str(folder)) for a in case.argv]


# --------------------------------------------------------------------------- execute

def execute(case: Case, folder: Path) -> dict:
    """Run the case in this process (or a child); what the user would see."""
    materialize(case, folder)
    argv = argv_in(case, folder)
    start = time.perf_counter()
    if case.subprocess and not any("\x00" in a for a in argv):  # no NUL in a real argv
        raw = _run_child(argv, folder, case.timeout)
    elif argv[:1] == ["@load_case"]:
        raw = _run_loader(argv[1])
    else:
        raw = _run_inline(argv, folder)
    raw["elapsed"] = time.perf_counter() - start
    raw.setdefault("timed_out", False)
    raw["names"] = [n.replace(TMP, str(folder)) for n in case.names]
    return raw


def _run_inline(argv: list[str], folder: Path) -> dict:
    from typer.testing import CliRunner

    from vehdyn.cli import app

    old = os.getcwd(), tempfile.tempdir
    os.chdir(folder)
    tempfile.tempdir = str(folder)  # crash logs and fallback results go with the case
    try:
        res = CliRunner().invoke(app, argv, prog_name="vehdyn")
    finally:
        os.chdir(old[0])
        tempfile.tempdir = old[1]
    raw = {"exit_code": res.exit_code, "stdout": res.stdout, "stderr": res.stderr,
           "exception": None}
    if res.exception is not None and not isinstance(res.exception, SystemExit):
        raw.update(_describe(res.exception))
    return _with_crash_log(raw)


def _with_crash_log(raw: dict) -> dict:
    """Where an internal error (exit 3) was raised, read from the log the CLI wrote."""
    m = re.search(r"please report it with (\S+\.log)", raw["stderr"])
    if m and Path(m.group(1)).is_file():
        log = Path(m.group(1)).read_text(errors="replace")
        raw.update(_parse_traceback(log), exception_line=raw["stderr"].strip()[:300])
        raw["crash_log"] = log[-4000:]
    return raw


def _run_loader(path: str) -> dict:
    """The validation-case loader as `vehdyn validate` calls it (InputError = exit 2)."""
    from vehdyn.errors import InputError
    from vehdyn.validation.case import load_case

    raw = {"exit_code": 0, "stdout": "", "stderr": "", "exception": None}
    try:
        load_case(path)
    except InputError as exc:
        raw.update(exit_code=2, stderr=f"error: {exc.one_line()}\n")
    except Exception as exc:  # noqa: BLE001 - any other exception is the finding
        raw.update(exit_code=1, **_describe(exc))
    return raw


def _describe(exc: BaseException) -> dict:
    """Exception type and message, the last vehdyn frame and the frame that raised."""
    frames = traceback.extract_tb(exc.__traceback__)
    ours = [f for f in frames if "/vehdyn/" in f.filename.replace("\\", "/")]
    where = ours[-1] if ours else (frames[-1] if frames else None)
    raised = frames[-1] if frames else None
    return {"exception": f"{type(exc).__name__}: {str(exc)[:300]}",
            "location": _frame(where), "raised_in": _frame(raised)}


def _short_frame(line: str) -> str:
    """'File "/x/vehdyn/a.py", line 3, in f' as 'vehdyn/a.py:3 in f' (as _frame writes it)."""
    m = re.match(r'\s*File "(.*)", line (\d+), in (.*)$', line)
    if not m:
        return line.strip()
    return _frame(traceback.FrameSummary(m.group(1), int(m.group(2)), m.group(3)))


def _frame(f) -> str:
    if f is None:
        return ""
    name = f.filename.replace("\\", "/")
    short = name[name.find("vehdyn/"):] if "vehdyn/" in name else name.rsplit("/", 2)[-1]
    if "site-packages/" in name:
        short = name.split("site-packages/")[-1]
    return f"{short}:{f.lineno} in {f.name}"


def _run_child(argv: list[str], folder: Path, timeout: float) -> dict:
    """`python -m vehdyn ...` as the user runs it (same vehdyn as this process)."""
    import vehdyn

    src = str(Path(vehdyn.__file__).resolve().parents[1])
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([src, os.environ.get("PYTHONPATH", "")]),
           "_TYPER_STANDARD_TRACEBACK": "1", "COLUMNS": "100", "TMPDIR": str(folder)}
    try:
        p = subprocess.run([sys.executable, "-m", "vehdyn", *argv], cwd=folder, env=env,
                           capture_output=True, timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return {"exit_code": None, "stdout": "", "stderr": "", "exception": None,
                "timed_out": True}
    raw = {"exit_code": p.returncode, "stdout": p.stdout.decode(errors="replace"),
           "stderr": p.stderr.decode(errors="replace"), "exception": None}
    if "Traceback (most recent call last)" in raw["stderr"]:
        raw.update(_parse_traceback(raw["stderr"]))
    return _with_crash_log(raw)


def _parse_traceback(text: str) -> dict:
    lines = text.strip().splitlines()
    files = [_short_frame(ln) for ln in lines if ln.strip().startswith('File "')]
    ours = [f for f in files if f.startswith("vehdyn/")]
    return {"exception": lines[-1][:300], "location": (ours or files or [""])[-1],
            "raised_in": (files or [""])[-1]}


# --------------------------------------------------------------------------- classify

def classify(case: Case, raw: dict) -> tuple[str, str]:
    """(outcome class, why) of what a case showed the user."""
    if raw.get("timed_out"):
        return "HANG", f"no answer within {case.timeout:g} s"
    if raw.get("exception"):
        return "TRACEBACK", f"{raw['exception']} ({raw.get('location', '')})"
    text = raw["stdout"] + raw["stderr"]
    if "Traceback (most recent call last)" in text:
        return "TRACEBACK", text.strip().splitlines()[-1][:300]
    code = raw["exit_code"]
    if code == 3 and raw.get("exception"):  # the CLI caught a bug and logged its traceback
        return "TRACEBACK", f"{raw['exception']} ({raw.get('location', '')})"
    if code not in (0, 1, 2, 130):
        return "TRACEBACK", f"exit code {code}: {raw['stderr'].strip()[:200]}"
    lines = [ln for ln in raw["stderr"].splitlines() if ln.strip()]
    if code == 0:
        return _accepted(case, raw)
    if "Usage:" in raw["stdout"] and not lines and case.expect != "reject":
        return "OK-help", ""
    if "Usage:" in raw["stderr"]:
        return "USAGE-ERROR", " / ".join(ln.strip("│╭╰─ ") for ln in lines)[:300]
    if code == 1 and case.argv[:1] == ["validate"]:
        return ("FALSE-REJECT", raw["stdout"][-300:]) if case.expect == "accept" else (
            "OK-case-failed", raw["stdout"].strip()[-200:])
    if code == 1:
        lines = [ln for ln in lines if not ln.startswith("partial result up to")]
    verdict = _one_line(case, lines, raw.get("names", case.names) if code == 2 else [])
    if verdict:
        return verdict
    if case.expect == "accept":
        return "FALSE-REJECT", lines[0]
    if code == 1:
        return ("LATE-REJECT" if case.expect == "reject" else "SOLVER-FAILURE"), lines[0]
    return "OK-one-line-error", lines[0]


def _accepted(case: Case, raw: dict) -> tuple[str, str]:
    if case.expect == "reject":
        return "SUSPICIOUS-ACCEPT", f"{case.mutation}: {case.detail}"[:300]
    if "--json" in case.argv and not _one_json_object(raw["stdout"]):
        return "BAD-JSON", raw["stdout"].strip()[:200]
    return "OK-accepted", ""


def _one_json_object(text: str) -> bool:
    def no_constant(name):
        raise ValueError(name)

    try:
        obj = json.loads(text, parse_constant=no_constant)
    except ValueError:
        return False
    return isinstance(obj, dict | list) and _all_finite(obj)


def _all_finite(obj) -> bool:
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, dict):
        return all(_all_finite(v) for v in obj.values())
    if isinstance(obj, list):
        return all(_all_finite(v) for v in obj)
    return True


def _named(name: str, line: str) -> bool:
    """Whether the line names `name`; a very long name may be shortened (its start shown)."""
    return name in line or (len(name) > 100 and name[:60] in line)


def _one_line(case: Case, lines: list[str], names: list[str]) -> tuple[str, str] | None:
    """The failure of an error report's form, or None when it is one good line (naming one of
    names, and one of the case's key names, when given)."""
    if len(lines) != 1:
        return "MULTI-LINE", f"{len(lines)} lines: " + " / ".join(ln[:100] for ln in lines[:4])
    line = lines[0]
    if not line.startswith("error:"):
        return "MALFORMED-ERROR", line[:300]
    if len(line) > MAX_LINE:
        return "HUGE-ERROR", f"{len(line)} chars: {line[:200]}"
    if any(d.count(": ") > 1 for d in re.findall(r"\{'[^{}]*\}", line)):
        return "ECHOES-INPUT", line  # a table of the input, not just the one bad value
    if names and not any(n and _named(n, line) for n in names):
        return "VAGUE-ERROR", line
    if names and case.key_names and not any(k and k in line for k in case.key_names):
        return "VAGUE-ERROR", f"names no key of {case.key_names}: {line}"
    return None


# --------------------------------------------------------------------------- worker pool

def _worker(conn, scratch: str) -> None:
    """Loop: receive a case, run it in a fresh folder, send back what the user saw."""
    try:
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    except (ImportError, ValueError, OSError):
        pass
    import matplotlib

    matplotlib.use("Agg")
    os.chdir(scratch)
    n = 0
    while True:
        msg = conn.recv()
        if msg is None:
            return
        n += 1
        folder = Path(tempfile.mkdtemp(prefix=f"c{n}-", dir=scratch))
        try:
            raw = execute(Case.from_json(msg), folder)
        except BaseException as exc:  # noqa: BLE001 - the harness must survive any case
            raw = {"exit_code": None, "stdout": "", "stderr": "", **_describe(exc),
                   "harness": True}
        finally:
            shutil.rmtree(folder, ignore_errors=True)
        conn.send(raw)


def _deadline(case: Case) -> float:
    """Seconds the parent waits: a child process gets time to be ended by its worker first."""
    return case.timeout + (10.0 if case.subprocess else 1.0)


class Pool:
    """Worker processes that run cases; a case over its timeout ends its worker (a hang)."""

    def __init__(self, workers: int = 1, scratch: Path | None = None):
        self.ctx = multiprocessing.get_context("spawn")
        self.scratch = Path(scratch or tempfile.mkdtemp(prefix="vehdyn-fuzz-"))
        self.scratch.mkdir(parents=True, exist_ok=True)
        self.slots = [self._start() for _ in range(workers)]

    def _start(self):
        parent, child = self.ctx.Pipe()
        proc = self.ctx.Process(target=_worker, args=(child, str(self.scratch)), daemon=True)
        proc.start()
        return {"proc": proc, "conn": parent, "case": None, "since": 0.0}

    def run(self, cases, on_result) -> None:
        """Run every case; on_result(case, raw) as each finishes."""
        todo = list(cases)[::-1]
        while todo or any(s["case"] for s in self.slots):
            for slot in self.slots:
                if slot["case"] is None and todo:
                    case = todo.pop()
                    slot.update(case=case, since=time.monotonic())
                    slot["conn"].send(case.to_json())
            busy = [s for s in self.slots if s["case"]]
            ready = wait([s["conn"] for s in busy], timeout=0.5)
            for i, slot in enumerate(self.slots):
                if slot["case"] is None:
                    continue
                if slot["conn"] in ready:
                    self._collect(i, slot, on_result)
                elif time.monotonic() - slot["since"] > _deadline(slot["case"]):
                    on_result(slot["case"], {"exit_code": None, "stdout": "", "stderr": "",
                                             "exception": None, "timed_out": True,
                                             "elapsed": time.monotonic() - slot["since"]})
                    self._replace(i)

    def run_one(self, case: Case) -> dict:
        """What one case showed the user."""
        out = []
        self.run([case], lambda _, raw: out.append(raw))
        return out[0]

    def _collect(self, i: int, slot: dict, on_result) -> None:
        try:
            raw = slot["conn"].recv()
        except (EOFError, OSError):  # the worker died (e.g. a crash inside Exudyn)
            raw = {"exit_code": slot["proc"].exitcode, "stdout": "", "stderr": "",
                   "exception": f"worker died (exit code {slot['proc'].exitcode})"}
            on_result(slot["case"], raw)
            self._replace(i)
            return
        case, slot["case"] = slot["case"], None
        on_result(case, raw)

    def _replace(self, i: int) -> None:
        old = self.slots[i]
        old["proc"].kill()
        old["proc"].join(5)
        self.slots[i] = self._start()

    def close(self) -> None:
        for slot in self.slots:
            try:
                slot["conn"].send(None)
            except (BrokenPipeError, OSError):
                pass
            slot["proc"].join(2)
            if slot["proc"].is_alive():
                slot["proc"].kill()
        shutil.rmtree(self.scratch, ignore_errors=True)
