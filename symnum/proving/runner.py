"""Run proving methods with a time budget and over the corpus.

A sympy call cannot be interrupted, so each method runs in a forked worker process that is killed when
its budget (default 10 s) is spent; the methods also check a cooperative :class:`Deadline`. The budget
is CPU time of the worker (``RLIMIT_CPU``; the kernel ends the process), so that a proof gets the same
10 s on a machine shared with other jobs; a wall-clock limit of ``WALL_FACTOR`` budgets is a safety net
for a worker that waits instead of computing. The seconds reported are the worker's CPU seconds.

Examples
--------
>>> from symnum.proving.statement import parse_statement
>>> st = parse_statement("expect: true\\npoints A B\\nM = midpoint(A, B)\\nshow collinear(A, B, M)")
>>> prove(st, "wu", timeout=10).status
'proved'
"""

import difflib
import math
import multiprocessing
import resource
import time
from importlib import resources
from pathlib import Path

from .corpora import CorpusNotFoundError
from .proof import Deadline, Proof, Timeout
from .statement import load_statement

METHODS = ("wu", "groebner", "area", "binomial", "numeric")
DEFAULT_TIMEOUT = 10.0
WALL_FACTOR = 10


def method_function(method):
    """The ``prove_<method>(statement, deadline)`` function of a method name."""
    from . import area, binomial, groebner, methods

    table = {
        "wu": methods.prove_wu,
        "groebner": groebner.prove_groebner,
        "numeric": methods.prove_numeric,
        "area": area.prove_area,
        "binomial": binomial.prove_binomial,
    }
    if method not in table:
        raise ValueError(f"unknown method {method!r}; known: {', '.join(METHODS)}")
    return table[method]


def _run_inline(statement, method, timeout, clock=time.perf_counter):
    deadline = Deadline(timeout, clock)
    try:
        return method_function(method)(statement, deadline)
    except Timeout as exc:
        return Proof(statement.name, method, "timeout", seconds=deadline.elapsed(), reason=str(exc))
    except Exception as exc:  # a bug or an unsupported corner must not stop a corpus run
        reason = f"error: {type(exc).__name__}: {exc}"
        return Proof(statement.name, method, "unknown", seconds=deadline.elapsed(), reason=reason)


def _worker(conn, statement, method, timeout):
    if timeout is not None:  # the kernel stops the worker once its CPU budget is spent (SIGXCPU)
        soft = int(math.ceil(timeout)) + 1
        resource.setrlimit(resource.RLIMIT_CPU, (soft, resource.getrlimit(resource.RLIMIT_CPU)[1]))
    conn.send(_run_inline(statement, method, timeout, time.process_time).to_dict())
    conn.close()


def prove(statement, method="wu", timeout=DEFAULT_TIMEOUT, isolate=True):
    """Run one method on a statement (or a path) within `timeout` seconds; returns a :class:`Proof`.

    With ``isolate=True`` the method runs in a forked process terminated at the deadline (sympy calls
    cannot be interrupted); ``isolate=False`` relies on the cooperative deadline only.
    """
    if isinstance(statement, (str, Path)):
        statement = load_statement(statement)
    method_function(method)  # unknown names fail here, in the caller
    if not isolate:
        return _run_inline(statement, method, timeout)
    if multiprocessing.current_process().daemon:  # a Dask worker: multiprocessing forbids children there
        return _prove_in_fork(statement, method, timeout)
    ctx = multiprocessing.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_worker, args=(child, statement, method, timeout), daemon=True)
    proc.start()
    child.close()
    result = None
    wall = None if timeout is None else WALL_FACTOR * timeout + 5.0
    if parent.poll(wall):
        try:
            result = parent.recv()
        except EOFError:  # the worker was killed at its CPU limit before answering
            result = None
    proc.join(0.5)
    if proc.is_alive():
        proc.terminate()
        proc.join()
    return _answer(statement, method, timeout, result)


def _prove_in_fork(statement, method, timeout):
    """:func:`prove` by a bare ``os.fork`` (the same CPU limit and wall-clock safety net)."""
    import os
    import pickle
    import select
    import signal

    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: prove, send, leave without running the parent's cleanup
        os.close(read)
        try:
            if timeout is not None:
                soft = int(math.ceil(timeout)) + 1
                resource.setrlimit(resource.RLIMIT_CPU, (soft, resource.getrlimit(resource.RLIMIT_CPU)[1]))
            data = pickle.dumps(_run_inline(statement, method, timeout, time.process_time).to_dict())
            with os.fdopen(write, "wb") as out:
                out.write(data)
        finally:
            os._exit(0)
    os.close(write)
    wall = None if timeout is None else WALL_FACTOR * timeout + 5.0
    chunks, start = [], time.monotonic()
    with os.fdopen(read, "rb") as pipe:
        while True:
            left = None if wall is None else max(0.0, wall - (time.monotonic() - start))
            ready, _, _ = select.select([pipe], [], [], left)
            if not ready:
                break
            chunk = os.read(pipe.fileno(), 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    os.waitpid(pid, 0)
    try:
        result = pickle.loads(b"".join(chunks)) if chunks else None
    except (pickle.UnpicklingError, EOFError):
        result = None
    return _answer(statement, method, timeout, result)


def _answer(statement, method, timeout, result):
    if result is None:
        reason = f"no answer within {timeout} s of CPU time (worker killed)"
        return Proof(statement.name, method, "timeout", seconds=float(timeout), reason=reason)
    if result["seconds"] > timeout and result["status"] != "timeout":
        reason = f"{result['status']} after {result['seconds']:.2f} s, beyond the budget of {timeout} s"
        return Proof(statement.name, method, "timeout", seconds=result["seconds"], reason=reason)
    return Proof(**result)


def _prove_job(rng, job):
    """One task of :func:`run_jobs` (module level: a process pool or a Dask worker unpickles it)."""
    statement, method, timeout = job
    return {"proof": prove(statement, method, timeout).to_dict()}


def run_jobs(jobs, workers=None, address=None, progress=None):
    """Proofs of ``(statement, method, timeout)`` jobs, in order, whatever runs them.

    By default they are proved one after the other from this process (each in its own worker, as
    :func:`prove`); with `workers` (an integer) they run in a process pool of that many processes, with
    `address` (a Dask scheduler, ``tcp://host:port``) on that cluster — one task per statement and
    method (:func:`symnum.experiments.sweep`). Each job keeps its CPU budget wherever it runs, so the
    results do not depend on the executor (only the wall time does). `progress` is called once per
    finished job (local runs).

    Examples
    --------
    >>> from symnum.proving.statement import parse_statement
    >>> st = parse_statement("points A B\\nM = midpoint(A, B)\\nshow collinear(A, B, M)")
    >>> [p.status for p in run_jobs([(st, "wu", 10), (st, "area", 10)])]
    ['proved', 'proved']
    """
    jobs = list(jobs)
    if address is None and not workers:
        out = []
        for statement, method, timeout in jobs:
            out.append(prove(statement, method, timeout))
            if progress:
                progress(out[-1])
        return out
    if not jobs:
        return []
    from symnum.experiments import sweep

    kind = "dask" if address is not None else "process"
    frame = sweep(_prove_job, {"job": jobs}, executor=kind, address=address, workers=workers, progress=True)
    out = []
    for (statement, method, _), proof, error in zip(jobs, frame["proof"], frame["error"], strict=True):
        if error or not isinstance(proof, dict):
            out.append(Proof(statement.name, method, "unknown", reason=f"error: {error or 'no result'}"))
        else:
            out.append(Proof(**proof))
    return out


def prove_all(statement, methods=METHODS, timeout=DEFAULT_TIMEOUT, isolate=True):
    """Every method on one statement: ``{method: Proof}``."""
    return {m: prove(statement, m, timeout, isolate) for m in methods}


def corpus_dir():
    """Folder of the shipped corpus (``symnum/proving/corpus``)."""
    return Path(str(resources.files("symnum.proving") / "corpus"))


def corpus_paths():
    """Paths of the corpus statements, sorted by name."""
    return sorted(corpus_dir().glob("*.thm"))


def load_corpus():
    """Parsed corpus statements, sorted by file name."""
    return [load_statement(p) for p in corpus_paths()]


def corpus_statement(name):
    """The shipped corpus statement `name` (its file's stem, which is also its ``theorem:`` name), parsed.

    The examples of the proving modules take their statements from here, so that one text of a theorem
    is the one every method is shown on (the statement language itself is shown in
    :mod:`~symnum.proving.statement`).

    Raises
    ------
    CorpusNotFoundError
        For a name the corpus does not hold; the message names the closest ones.

    Examples
    --------
    >>> st = corpus_statement("midline")
    >>> st.name, [f"{s.name} = {s.call}" for s in st.steps[3:]], [str(c) for c in st.conclusions]
    ('midline', ['M = midpoint(A, B)', 'N = midpoint(A, C)'], ['parallel(M, N, B, C)'])
    >>> corpus_statement("midpoints")
    Traceback (most recent call last):
    ...
    symnum.proving.corpora.CorpusNotFoundError: no corpus statement 'midpoints'; closest: ...
    """
    paths = {p.stem: p for p in corpus_paths()}
    if name not in paths:
        close = difflib.get_close_matches(str(name), sorted(paths), n=4, cutoff=0.5)
        hint = f"; closest: {', '.join(close)}" if close else ""
        raise CorpusNotFoundError(
            f"no corpus statement {name!r}{hint} (corpus_paths() lists all {len(paths)} in {corpus_dir()})"
        )
    return load_statement(paths[name])


def run_corpus(methods=METHODS, timeout=DEFAULT_TIMEOUT, statements=None, progress=None, workers=None,
               address=None):  # fmt: skip
    """Every method on every statement: a list of ``{"name", "expect", "path", "methods": {...}}``.

    Each ``methods[m]`` is ``{"status", "seconds", "reason", "ndg", "certificate", "trace"}``. With
    `workers` or a Dask scheduler `address` the statements and methods run as parallel tasks
    (:func:`run_jobs`); the rows are the same.
    """
    statements = list(statements if statements is not None else load_corpus())
    done = None
    if workers or address:
        results = iter(run_jobs([(st, m, timeout) for st in statements for m in methods], workers, address))
        done = [{m: next(results) for m in methods} for _ in statements]
    rows = []
    for k, st in enumerate(statements):
        proofs = done[k] if done is not None else prove_all(st, methods, timeout)
        rows.append(
            {
                "name": st.name,
                "expect": st.expect,
                "path": st.path,
                "methods": {m: _cell(p) for m, p in proofs.items()},
            }
        )
        if progress:
            progress(rows[-1])
    return rows


def _cell(proof):
    """One method's result in a corpus row: status, CPU seconds, reason, and the proof's text (NDG
    conditions, certificate, trace) for reports."""
    return {
        "status": proof.status,
        "seconds": round(proof.seconds, 4),
        "reason": proof.reason,
        "ndg": list(proof.ndg),
        "certificate": list(proof.certificate),
        "trace": list(proof.trace),
    }


#: Every status a method can report for a statement.
STATUSES = ("proved", "disproved", "unknown", "timeout", "error")


def method_summary(rows, method):
    """Counts of each status and the times of one method over rows shaped like :func:`run_corpus`'s.

    Returns ``{"proved", "disproved", "unknown", "timeout", "error", "not_proved", "median_seconds",
    "median_proof_seconds", "max_seconds"}`` (times in seconds; NaN without rows or proofs).
    """
    import math
    import statistics

    cells = [r["methods"][method] for r in rows]
    times = [c["seconds"] for c in cells]
    proofs = [c["seconds"] for c in cells if c["status"] == "proved"]
    counts = {s: sum(c["status"] == s for c in cells) for s in STATUSES}
    return {
        **counts,
        "not_proved": len(cells) - counts["proved"],
        "median_seconds": statistics.median(times) if times else math.nan,
        "median_proof_seconds": statistics.median(proofs) if proofs else math.nan,
        "max_seconds": max(times) if times else math.nan,
    }
