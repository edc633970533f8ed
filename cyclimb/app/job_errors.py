"""The one-line cause of each failed pipeline job, for the terminal.

Snakemake reports a failed job as ``Error in rule NAME:`` with the path of the job's log,
and the cause stays in that log. The ``Snakefile``'s ``onerror`` handler calls
:func:`report` with Snakemake's own log: for each failed job it prints
``Error in rule NAME: <cause> (log: PATH)``, the cause being the last line of the job's log
that starts with ``error:`` (what every ``cyclimb`` step and ``notebook_engine run`` print
last when they fail), else its last non-empty line (a traceback's exception line).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

_ERROR = re.compile(r"^Error in rule (\S+?):\s*$")
_LOG = re.compile(r"^\s+log: (.+?)(?: \(check log file\(s\) for error details\))?\s*$")


def failed_jobs(snakemake_log: str) -> list[tuple[str, list[str]]]:
    """``(rule, [job log paths])`` of each ``Error in rule`` block of Snakemake's log."""
    out, rule = [], None
    for line in snakemake_log.splitlines():
        m = _ERROR.match(line)
        if m:
            rule = m.group(1)
            out.append((rule, []))
            continue
        m = _LOG.match(line)
        if m and rule is not None:
            out[-1][1].extend(p.strip() for p in m.group(1).split(","))
            rule = None
        elif line and not line.startswith(" "):
            rule = None
    return out


def cause(log_path: str | Path) -> str:
    """The last ``error:`` line of a job's log, else its last non-empty line."""
    try:
        lines = Path(log_path).read_text(errors="replace").splitlines()
    except OSError:
        return "(no log written)"
    # progress bars redraw with carriage returns: keep what the line ends with
    lines = [ln.rsplit("\r", 1)[-1].strip() for ln in lines]
    errors = [ln for ln in lines if ln.startswith("error:")]
    if errors:
        return errors[-1].removeprefix("error:").strip()
    rest = [ln for ln in lines if ln]
    return rest[-1] if rest else "(the log is empty)"


def report(snakemake_log, stream=None) -> list[str]:
    """Print ``Error in rule NAME: <cause> (log: PATH)`` for every failed job; return them.

    ``snakemake_log`` is the path of Snakemake's log, or a list of paths (what Snakemake 9
    passes to ``onerror`` as ``log``), or None.
    """
    stream = sys.stderr if stream is None else stream
    paths = [snakemake_log] if isinstance(snakemake_log, (str, Path)) else snakemake_log or []
    text = ""
    for path in paths:
        try:
            text += Path(path).read_text(errors="replace") + "\n"
        except OSError:
            continue
    lines = []
    for rule, logs in failed_jobs(text):
        for log in logs or [""]:
            why = cause(log) if log else "(the rule has no log)"
            lines.append(f"Error in rule {rule}: {why}" + (f" (log: {log})" if log else ""))
    for line in dict.fromkeys(lines):
        print(line, file=stream)
    return lines
