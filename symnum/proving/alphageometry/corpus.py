"""Every method on an AlphaGeometry problem file: one row per problem, a summary per method, reasons.

Each problem is read (:mod:`.reader`), drawn (:mod:`.sketch`: the figure, with the goal checked on it
at 1e-9) and translated (:mod:`.translate`: a symnum statement fitted to the figure); then every method
runs on it with a CPU budget (:func:`~symnum.proving.runner.run_jobs`: in this process, a process pool or
a Dask cluster, one task per problem and method, the same results whatever the executor). The rows have
the shape of ``symnum prove --corpus --json``; each also says how its figure was drawn, whether the
statement is modelled generically or on the figure's component (and with which square roots), and which
constructions could not be translated.

Two guards hold the report to the figure: a method never reports ``proved`` for a goal false on the
figure, nor ``disproved`` for one that holds there (such an answer is recorded as ``unknown`` with the
reason, and counted under ``figure_conflicts``). False variants (:func:`false_variant`: two points of the
goal swapped so that it fails on the figure) check that no method proves a false statement.

Examples
--------
>>> from symnum.proving.alphageometry import parse_problem
>>> p = parse_problem("demo", "a b c = triangle a b c; m = midpoint m a b; n = midpoint n a c ? para m n b c")
>>> report = run_ag([prepare(p)], methods=("wu", "area"), timeout=10)
>>> [(r["name"], r["methods"]["wu"]["status"], r["methods"]["area"]["status"]) for r in report["statements"]]
[('demo', 'proved', 'proved')]
>>> report["summary"]["any"]
{'proved': 1, 'problems': 1}
"""

import copy
import math
from collections import Counter
from dataclasses import dataclass, field

from symnum._compat import renamed_keywords

from ..backends import _FigureFloats
from ..construction import Builder
from ..errors import DegenerateConstruction, NotSupported
from ..model import coordinate_model
from ..runner import METHODS, _cell, method_summary, run_jobs  # _cell: the corpus row's cell, one shape
from . import sketch as S
from .reader import Construction, read_defs, read_problems, short_name
from .translate import Untranslatable, goal_calls, translate

#: the methods that give proofs (the numeric check gives evidence)
ALGEBRAIC = ("wu", "groebner", "area", "binomial")
#: a goal holds on the figure below this residual, and is false there above FALSE_TOL
HOLD_TOL, FALSE_TOL = 1e-9, 1e-6


@dataclass
class Prepared:
    """One problem, read, drawn and translated (or the reason it could not be).

    Attributes
    ----------
    problem : Problem
    translation : Translation or None
    error : str
        Why there is no translation ("" when there is one).
    unsupported : list of str
        Names of the constructions or goals that have no translation.
    goal_residual : float
        The goal on the statement's own float instance (AlphaGeometry's meaning of the predicate).
    branch : dict
        ``{"kind": "generic" | "figure's component" | "", "roots": [...], "choices": [...]}``.
    """

    problem: object
    translation: object = None
    error: str = ""
    unsupported: list = field(default_factory=list)
    goal_residual: float = math.nan
    branch: dict = field(default_factory=dict)

    @property
    def statement(self):
        return self.translation.statement if self.translation is not None else None

    @property
    def name(self):
        return self.problem.name


def _points_at_figure(statement):
    """The statement's points on floats at its figure (the nearest root of each quadratic)."""
    values = dict(statement.figure)
    backend = _FigureFloats(values)
    builder = Builder(statement, backend).build()
    return {n: complex(*v) for n, v in builder.objects.items() if isinstance(v, tuple) and len(v) == 2}


def goal_residual(statement, goal, names):
    """AlphaGeometry's residual of `goal` at the statement's figure (:func:`~.sketch.residual`)."""
    pts = _points_at_figure(statement)
    return S.residual(goal.name, [pts[names.get(a, a)] for a in goal.args])


@renamed_keywords(seed="rng")
def prepare(problem, defs=None, rng=0, branches=True):
    """A :class:`Prepared` problem: its figure (drawn from `rng`, a seed or a Generator; ``seed=`` is its
    deprecated alias), translation (with `defs`, default the shipped ``ag:defs``) and checks."""
    out = Prepared(problem)
    try:
        t = translate(problem, defs, rng=rng)
    except Untranslatable as exc:
        out.error = str(exc)
        out.unsupported = [str(exc).split(":", 1)[0].replace("construction ", "").strip("'")]
        return out
    except (S.SketchError, S.Unsupported, DegenerateConstruction, ValueError, ZeroDivisionError) as exc:
        out.error = f"no figure: {exc}"
        return out
    out.translation = t
    out.goal_residual = goal_residual(t.statement, problem.goal, t.names)
    out.branch = {"kind": "", "roots": [], "choices": list(t.choices)}
    if branches:
        out.branch.update(branch_of(t.statement))
    return out


def branch_of(statement):
    """Whether the statement is modelled generically or on the figure's component (and how)."""
    try:
        m = coordinate_model(statement)
    except (DegenerateConstruction, NotSupported) as exc:
        return {"kind": "", "roots": [f"no model: {exc}"]}
    quad = [str(e.var) for e in m.chain if e.degree >= 2]
    kind = "figure's component" if m.branches else "generic"
    return {"kind": kind, "roots": list(m.branches), "quadratic": quad}


@renamed_keywords(seed="rng")
def prepare_all(problems, defs, rng=0, branches=True):
    """:func:`prepare` of every problem, each figure drawn from `rng` (``seed=`` is its deprecated alias)."""
    return [prepare(p, defs, rng, branches) for p in problems]


# ---------------------------------------------------------------------------------------------------
# false variants


#: goals made of segments (pairs of points): a segment with equal ends makes them vacuous
SEGMENTS = {"para", "perp", "cong", "eqangle", "eqratio"}


def degenerate_goal(goal):
    """True when a goal is vacuous as written: a segment of two equal points (``perp a a b c``), or a
    repeated point where distinct ones are meant (``coll a a b``, a triangle ``a a b``)."""
    args = goal.args
    if goal.name in SEGMENTS:
        return any(args[i] == args[i + 1] for i in range(0, len(args), 2))
    if goal.name in ("simtri", "contri"):
        return len(set(args[:3])) < 3 or len(set(args[3:])) < 3
    return len(set(args)) < len(args)


def _variant_goals(goal, others):
    """Goals with two positions swapped (then one goal point replaced by a point outside the goal),
    vacuous ones left out."""
    args = list(goal.args)
    out = []
    for i in range(len(args)):
        for j in range(i + 1, len(args)):
            if args[i] != args[j]:
                new = list(args)
                new[i], new[j] = new[j], new[i]
                out.append((Construction(goal.name, tuple(new)), (args[i], args[j])))
    for i in range(len(args)):
        for p in others:
            if p not in args:
                new = list(args)
                new[i] = p
                out.append((Construction(goal.name, tuple(new)), (args[i], p)))
    return [(g, pair) for g, pair in out if not degenerate_goal(g)]


def false_variant(prepared):
    """``(goal, statement)`` of a false variant: the first swap of two goal points (else of a goal point
    with another point of the problem) whose goal is false on the figure (residual > 1e-6), or None."""
    t = prepared.translation
    if t is None:
        return None
    pts = _points_at_figure(t.statement)
    others = [p for p in prepared.problem.points]
    for goal, (a, b) in _variant_goals(prepared.problem.goal, others):
        try:
            r = S.residual(goal.name, [pts[t.names.get(x, x)] for x in goal.args])
        except (ZeroDivisionError, ValueError, S.SketchError):
            continue
        if not (math.isfinite(r) and r > FALSE_TOL):
            continue
        st = copy.copy(t.statement)
        st.name = f"{t.statement.name} (swapped {a}, {b})"
        st.expect = False
        st.conclusions = goal_calls(goal, t.names)
        return goal, st
    return None


# ---------------------------------------------------------------------------------------------------
# running


def _guard(cell, residual):
    """The figure decides: no ``proved`` for a goal false there, no ``disproved`` for one that holds."""
    if cell["status"] == "proved" and residual > FALSE_TOL:
        cell["reason"] = (
            f"reported proved, but the goal fails on the figure (residual {residual:.2e}); {cell['reason']}"
        )
        cell["status"], cell["conflict"] = "unknown", True
    elif cell["status"] == "disproved" and residual <= HOLD_TOL:
        cell["reason"] = (
            f"reported disproved, but the goal holds on the figure (residual {residual:.1e}): "
            f"not a counterexample; {cell['reason']}"
        )
        cell["status"], cell["conflict"] = "unknown", True
    return cell


def _row(prep, methods, proofs, statement=None, residual=None, expect=True):
    st = statement or prep.statement
    residual = prep.goal_residual if residual is None else residual
    row = {
        "name": st.name if st is not None else prep.name,
        "expect": expect,
        "path": prep.problem.path,
        "problem": short_name(prep.problem),
        "text": prep.problem.text,
        "methods": {},
    }
    for m in methods:
        if prep.translation is None:
            row["methods"][m] = {
                "status": "error",
                "seconds": 0.0,
                "reason": prep.error,
                "ndg": [],
                "certificate": [],
                "trace": [],
            }
        else:
            row["methods"][m] = _guard(_cell(proofs[m]), residual)
    row["proved_by"] = [m for m in methods if row["methods"][m]["status"] == "proved"]
    if prep.translation is not None:
        f = prep.translation.figure
        row["figure"] = {
            "seed": f.seed,
            "tries": f.tries,
            "goal_residual": f.goal_residual,
            "statement_residual": residual,
            "fit": prep.translation.mismatch,
        }
        row["branch"] = dict(prep.branch)
    else:
        row["error"] = prep.error
    return row


def run_ag(
    prepared, methods=METHODS, timeout=60.0, variants=False, workers=None, address=None, progress=None
):
    """Every method on every prepared problem (and, with ``variants=True``, on its false variant).

    Returns ``{"statements", "summary", "unsupported", "unproved", "problems", "variants"}``:
    ``statements`` one row per problem (the shape of ``symnum prove --corpus --json``, with ``figure``,
    ``branch`` and ``proved_by``), ``summary`` per method (:func:`~symnum.proving.runner.method_summary`)
    and ``any`` (proved by some algebraic method), ``unsupported`` the untranslated constructions by
    count, ``unproved`` each problem no algebraic method proves with its reason, ``variants`` the rows of
    the false variants and how many a method proved (must be 0). `progress` is called with each row.
    """
    plan = []  # (problem index, variant or None, statement)
    for k, prep in enumerate(prepared):
        if prep.translation is None:
            continue
        plan.append((k, None, prep.statement))
        if variants:
            v = false_variant(prep)
            if v is not None:
                plan.append((k, v, v[1]))
    proofs = {}
    if workers or address:  # every task at once: the pool or the cluster orders them
        jobs = [(st, m, timeout) for _, _, st in plan for m in methods]
        results = iter(run_jobs(jobs, workers=workers, address=address))
        for k, v, _ in plan:
            proofs[(k, id(v))] = {m: next(results) for m in methods}
    rows, variant_rows = [], []
    by_problem = {}
    for k, v, st in plan:
        by_problem.setdefault(k, []).append((v, st))
    for k, prep in enumerate(prepared):
        for v, st in by_problem.get(k, [(None, None)]):
            if st is None:
                row = _row(prep, methods, {})
            else:
                got = proofs.get((k, id(v))) or dict(
                    zip(methods, run_jobs([(st, m, timeout) for m in methods]), strict=True)
                )
                if v is None:
                    row = _row(prep, methods, got)
                else:
                    goal = v[0]
                    pts = _points_at_figure(st)
                    residual = S.residual(
                        goal.name, [pts[prep.translation.names.get(a, a)] for a in goal.args]
                    )
                    variant_rows.append(_row(prep, methods, got, st, residual, expect=False))
                    continue
            rows.append(row)
            if progress:
                progress(row)
    return report(prepared, rows, methods, variant_rows, variants)


def report(prepared, rows, methods, variant_rows=(), variants=False):
    """The report of :func:`run_ag` from its rows."""
    summary = {m: method_summary(rows, m) for m in methods}
    algebraic = [m for m in methods if m in ALGEBRAIC]
    proved_any = sum(any(r["methods"][m]["status"] == "proved" for m in algebraic) for r in rows)
    summary["any"] = {"proved": proved_any, "problems": len(rows)}
    unsupported = Counter(name for p in prepared for name in p.unsupported)
    unproved = [
        {"name": r["name"], "problem": r["problem"], "reason": unproved_reason(r, algebraic)}
        for r in rows
        if not any(r["methods"][m]["status"] == "proved" for m in algebraic)
    ]
    conflicts = sum(
        bool(c.get("conflict")) for r in list(rows) + list(variant_rows) for c in r["methods"].values()
    )
    out = {
        "statements": rows,
        "summary": summary,
        "unsupported": dict(unsupported),
        "unproved": unproved,
        "problems": {
            "read": len(prepared),
            "translated": sum(p.translation is not None for p in prepared),
            "goal_holds_on_figure": sum(
                p.translation is not None and p.goal_residual <= HOLD_TOL for p in prepared
            ),
            "figure_component": sum(p.branch.get("kind") == "figure's component" for p in prepared),
            "figure_conflicts": conflicts,
        },
    }
    if variants:
        out["variants"] = {
            "statements": list(variant_rows),
            "count": len(variant_rows),
            "proved": {m: sum(r["methods"][m]["status"] == "proved" for r in variant_rows) for m in methods},
        }
    return out


def unproved_reason(row, methods):
    """Why no algebraic method proves a problem: not translated, or what each method said."""
    if "error" in row:
        return f"not translated: {row['error']}"
    said = [f"{m}: {row['methods'][m]['status']} ({row['methods'][m]['reason'][:140]})" for m in methods]
    return "the goal holds on the figure; no method finished a proof — " + "; ".join(said)


# ---------------------------------------------------------------------------------------------------
# text


def header(methods):
    return f"{'problem':44s} " + " ".join(f"{m:>17s}" for m in methods) + "  branch"


def format_row(row, methods):
    cells = " ".join(
        f"{row['methods'][m]['status']:>9s} {row['methods'][m]['seconds']:6.2f}s" for m in methods
    )
    kind = row.get("branch", {}).get("kind", "") or ("not translated" if "error" in row else "")
    return f"{row['problem'][:44]:44s} {cells}  {kind}"


def format_summary(rep, methods):
    """The per-method summary, the problem counts, the unsupported constructions and the unproved list."""
    s = rep["summary"]
    cols = ("proved", "not_proved", "disproved", "unknown", "timeout", "error")
    lines = [
        "",
        f"{'method':10s} "
        + " ".join(f"{c.replace('_', ' '):>10s}" for c in cols)
        + f" {'median s':>9s} {'median proof s':>14s} {'max s':>7s}",
    ]
    for m in methods:
        r = s[m]
        lines.append(
            f"{m:10s} "
            + " ".join(f"{r[c]:10d}" for c in cols)
            + f" {r['median_seconds']:9.3f} {r['median_proof_seconds']:14.3f} {r['max_seconds']:7.2f}"
        )
    p = rep["problems"]
    lines.append(
        f"problems read {p['read']}, translated {p['translated']}, goal holds on the figure "
        f"{p['goal_holds_on_figure']}, modelled on the figure's component {p['figure_component']}; "
        f"proved by some algebraic method: {s['any']['proved']}/{s['any']['problems']}"
    )
    unsupported = ", ".join(f"{k} ({v})" for k, v in sorted(rep["unsupported"].items())) or "none"
    lines.append(f"unsupported constructions and goals: {unsupported}")
    if p["figure_conflicts"]:
        lines.append(f"answers against the figure (recorded as unknown): {p['figure_conflicts']}")
    if "variants" in rep:
        v = rep["variants"]
        lines.append(
            f"false variants: {v['count']}; proved by a method: "
            + ", ".join(f"{m} {n}" for m, n in v["proved"].items())
        )
    if rep["unproved"]:
        lines.append("not proved by an algebraic method:")
        lines += [f"  {u['problem']}: {u['reason'][:400]}" for u in rep["unproved"]]
    return "\n".join(lines)


def load(path=None, defs_path=None, only=None):
    """The problems of a file (default ``ag:jgex``) and the definitions, keeping the names in `only`
    (a problem's full name or its short name)."""
    defs = read_defs(defs_path)
    problems = read_problems(path, defs)
    if only:
        wanted = set(only)
        problems = [p for p in problems if p.name in wanted or short_name(p) in wanted]
        missing = wanted - {p.name for p in problems} - {short_name(p) for p in problems}
        if missing:
            raise KeyError(f"no problem named {', '.join(sorted(missing))}")
    return problems, defs


__all__ = [
    "ALGEBRAIC",
    "FALSE_TOL",
    "HOLD_TOL",
    "Prepared",
    "branch_of",
    "false_variant",
    "format_row",
    "format_summary",
    "goal_residual",
    "header",
    "load",
    "prepare",
    "prepare_all",
    "report",
    "run_ag",
    "unproved_reason",
]
