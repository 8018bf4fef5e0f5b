"""Run every method on a GCLC collection: one row per theorem, a summary per method, reasons.

A theorem (one ``.gcl`` file) is proved by a method when all its conjectures are. Per method a theorem
is ``proved``, ``disproved`` (some conjecture), ``timeout`` (some conjecture ran out of time, none
disproved), ``error`` (the file or a conjecture could not be read, or the method failed) or
``unknown``. Every theorem no method proves carries a reason: the conjecture is false as written at
the file's own coordinates, it could not be read, or what each method said.

Examples
--------
>>> from symnum.proving.gclc import read_gclc_text
>>> text = "point A 0 0\\npoint B 4 0\\npoint C 1 3\\nmidpoint M A B\\nmidpoint N A C\\n"
>>> text += "% prove { parallel M N B C }"
>>> th = read_gclc_text(text, path="midline.gcl")
>>> report = run_gclc([th], methods=("wu", "area"), timeout=10)
>>> [(t["name"], t["methods"]["wu"]["status"], t["methods"]["area"]["status"]) for t in report["theorems"]]
[('midline', 'proved', 'proved')]
>>> report["summary"]["wu"]["proved"], report["unproved"]
(1, [])
"""

from pathlib import Path

from .gclc import GclcError, numeric_residual
from .runner import DEFAULT_TIMEOUT, METHODS, method_summary, run_corpus

#: Relative tolerance of the check at the file's coordinates (see :func:`file_check`).
FILE_TOL = 1e-9


def file_check(theorem, k):
    """``(holds, residual)`` of conjecture `k` at the file's own coordinates (relative, ``FILE_TOL``).

    The residual is ``|lhs − rhs| / max(1, |lhs|, |rhs|)`` for an equality and the value of the
    relation's polynomial otherwise, with the coordinates divided by the largest one of the file
    (:func:`~symnum.proving.gclc.numeric_residual`).
    """
    try:
        r = numeric_residual(theorem, k)
    except (GclcError, ValueError, ZeroDivisionError) as exc:
        return None, str(exc)
    return bool(r < FILE_TOL), r


def _status(cells):
    """A theorem's status for one method from the statuses of its conjectures."""
    states = [c["status"] for c in cells]
    if all(s == "proved" for s in states):
        return "proved"
    for s in ("disproved", "timeout"):
        if s in states:
            return s
    if any(c["reason"].startswith("error:") for c in cells):
        return "error"
    return "unknown"


def theorem_row(theorem, rows, methods):
    """One row per theorem from the rows of its conjectures (``run_corpus`` rows, in file order)."""
    checks = [
        file_check(theorem, k) if st is not None else (None, "") for k, st in enumerate(theorem.statements)
    ]
    row = {
        "name": theorem.name,
        "path": theorem.path,
        "conjectures": [text for _, text in theorem.conjectures],
        "file_check": [{"holds": h, "residual": r if isinstance(r, float) else None} for h, r in checks],
        "methods": {},
        "notes": list(theorem.notes),
    }
    errors = [str(e) for e in theorem.errors]
    for m in methods:
        cells = [r["methods"][m] for r in rows]
        if errors or not cells:
            reason = "; ".join(errors) or "no conjecture in the file"
            row["methods"][m] = {"status": "error", "seconds": 0.0, "reason": reason}
            continue
        status = _status(cells)
        reasons = [
            f"#{k + 1}: {c['status']}: {c['reason']}" for k, c in enumerate(cells) if c["status"] != "proved"
        ]
        row["methods"][m] = {
            "status": status,
            "seconds": round(sum(c["seconds"] for c in cells), 4),
            "reason": "; ".join(reasons),
        }
    row["proved_by"] = [m for m in methods if row["methods"][m]["status"] == "proved"]
    row["reason"] = "" if row["proved_by"] else unproved_reason(row, errors, checks, methods)
    return row


def unproved_reason(row, errors, checks, methods):
    """Why no method proves a theorem: unreadable, false as written, else what each method said."""
    if errors:
        return "not read: " + "; ".join(errors)
    false = [f"#{k + 1} (residual {r:.3g})" for k, (h, r) in enumerate(checks) if h is False]
    if false:
        return "the conjecture as written is false at the file's own coordinates: " + ", ".join(false)
    said = [f"{m}: {row['methods'][m]['status']} ({row['methods'][m]['reason'][:160]})" for m in methods]
    return "holds at the file's coordinates; no method finished a proof — " + "; ".join(said)


def summary(theorem_rows, methods):
    """Per method: counts of proved / disproved / unknown / timeout / error, median and max times."""
    out = {m: method_summary(theorem_rows, m) for m in methods}
    out["any"] = {"proved": sum(bool(t["proved_by"]) for t in theorem_rows), "theorems": len(theorem_rows)}
    return out


def run_gclc(theorems, methods=METHODS, timeout=DEFAULT_TIMEOUT, progress=None, workers=None, address=None):
    """Every method on every conjecture of `theorems`; ``{"statements", "theorems", "summary", "unproved"}``.

    ``statements`` has the rows of :func:`~symnum.proving.runner.run_corpus` (one per conjecture, the
    shape of ``symnum prove --corpus --json``), ``theorems`` one row per file (:func:`theorem_row`),
    ``unproved`` the theorems no method proves with their reason. `progress` is called with each
    theorem row. With `workers` (a process pool) or `address` (a Dask scheduler) every conjecture and
    method is one parallel task; the report is the same.
    """
    statements, theorem_rows = [], []
    parallel = None
    if workers or address:  # every conjecture of every file at once, regrouped by file below
        todo = [s for th in theorems if not th.errors for s in th.statements if s is not None]
        parallel = iter(run_corpus(methods, timeout, todo, workers=workers, address=address))
    for th in theorems:
        sts = [s for s in th.statements if s is not None]
        if th.errors:
            rows = []
        elif parallel is not None:
            rows = [next(parallel) for _ in sts]
        else:
            rows = run_corpus(methods, timeout, sts)
        statements += rows
        theorem_rows.append(theorem_row(th, rows, methods))
        if progress:
            progress(theorem_rows[-1])
    unproved = [
        {"name": t["name"], "path": t["path"], "reason": t["reason"]}
        for t in theorem_rows
        if not t["proved_by"]
    ]
    return {"statements": statements, "theorems": theorem_rows, "summary": summary(theorem_rows, methods),
            "unproved": unproved}  # fmt: skip


def format_row(row, methods):
    """One line of the theorem table: file, then status and seconds per method."""
    cells = " ".join(
        f"{row['methods'][m]['status']:>9s} {row['methods'][m]['seconds']:6.2f}s" for m in methods
    )
    return f"{Path(row['path']).stem[:44]:44s} {cells}"


def header(methods):
    return f"{'theorem':44s} " + " ".join(f"{m:>17s}" for m in methods)


def format_summary(report, methods):
    """The per-method summary and the list of unproved theorems with their reasons."""
    s = report["summary"]
    cols = ("proved", "disproved", "unknown", "timeout", "error")
    lines = ["", f"{'method':10s} " + " ".join(f"{c:>9s}" for c in cols)
             + f" {'median s':>9s} {'median proof s':>14s} {'max s':>7s}"]  # fmt: skip
    for m in methods:
        r = s[m]
        times = f" {r['median_seconds']:9.3f} {r['median_proof_seconds']:14.3f} {r['max_seconds']:7.2f}"
        lines.append(f"{m:10s} " + " ".join(f"{r[c]:9d}" for c in cols) + times)
    lines.append(f"theorems proved by some method: {s['any']['proved']}/{s['any']['theorems']}")
    if report["unproved"]:
        lines.append("not proved by any method:")
        lines += [f"  {Path(u['path']).stem}: {u['reason']}" for u in report["unproved"]]
    return "\n".join(lines)


__all__ = [
    "FILE_TOL",
    "file_check",
    "format_row",
    "format_summary",
    "header",
    "run_gclc",
    "summary",
    "theorem_row",
]
