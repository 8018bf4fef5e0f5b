"""``symnum prove``: prove one statement file, or the whole corpus (one row per theorem and method)."""

import json
import sys
from pathlib import Path

from symnum._io import atomic_write

from .runner import DEFAULT_TIMEOUT, METHODS, load_corpus, method_summary, prove, prove_all, run_corpus
from .statement import StatementSyntaxError, load_statement


def add_parser(sub):
    """Register the ``prove`` subcommand on an argparse subparsers object."""
    p = sub.add_parser("prove", help="prove a geometry statement file, or the shipped corpus")
    p.add_argument("file", nargs="?", metavar="FILE", help="a statement file (.thm)")
    p.add_argument("--method", action="append", choices=METHODS, help="method(s) to run (default: all)")
    p.add_argument("--corpus", action="store_true", help="run the shipped corpus")
    p.add_argument(
        "--gclc",
        metavar="DIR",
        help="run every conjecture of the GCLC files (*.gcl) under DIR, a folder or a shipped corpus "
        "(gclc:GoranPredovicCollection, gclc:samples_prover)",
    )
    p.add_argument(
        "--ag",
        metavar="FILE",
        help="run every problem of an AlphaGeometry problem file (a path or ag:jgex): its figure, the goal "
        "checked on it, every method",
    )
    p.add_argument("--defs", metavar="FILE", help="with --ag: the construction definitions (default ag:defs)")
    p.add_argument(
        "--only", nargs="+", metavar="NAME", help="with --ag: only these problems (name or .gex stem)"
    )
    p.add_argument(
        "--to-thm", metavar="DIR", help="with --ag: write each problem as a .thm statement (no proving)"
    )
    p.add_argument(
        "--variants",
        action="store_true",
        help="with --ag: also run a false variant of each problem (goal points swapped)",
    )
    p.add_argument("--seed", type=int, default=0, help="with --ag: the seed of the figures (default 0)")
    p.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="corpus runs: N worker processes (one task per statement and method)",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="corpus runs: hand the tasks to a Dask cluster (tcp://host:port)",
    )
    p.add_argument("--json", metavar="FILE", help="with --corpus, --gclc or --ag: write the results as JSON")
    p.add_argument(
        "--html",
        metavar="DIR",
        help="with --corpus, --gclc or --ag: write a self-contained HTML report (index.html, a page per "
        "proof, each theorem's figure)",
    )
    p.add_argument("--figure", metavar="OUT", help="with FILE: draw the theorem's figure (.svg or .png)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument(
        "--timeout",
        type=float,
        default=DEFAULT_TIMEOUT,
        help="CPU seconds per method and conjecture (default 10)",
    )
    p.set_defaults(func=main)
    return p


def main(parser, args):
    """Run the subcommand; exit code 0 on success, 1 when a false statement is proved, 2 on usage errors."""
    methods = tuple(args.method or METHODS)
    if bool(args.file) + bool(args.corpus) + bool(args.gclc) + bool(args.ag) != 1:
        print("symnum prove: give one of FILE, --corpus, --gclc DIR, --ag FILE", file=sys.stderr)
        return 2
    if args.html and args.file:
        print(
            "symnum prove: --html goes with --corpus, --gclc or --ag (use --figure with FILE)",
            file=sys.stderr,
        )
        return 2
    ag_only = [
        ("--only", args.only),
        ("--to-thm", args.to_thm),
        ("--defs", args.defs),
        ("--variants", args.variants),
    ]
    for flag, value in ag_only:
        if value and not args.ag:
            print(f"symnum prove: {flag} goes with --ag", file=sys.stderr)
            return 2
    if (args.workers or args.scheduler) and args.file:
        print(
            "symnum prove: --workers and --scheduler go with corpus runs (--corpus, --gclc, --ag)",
            file=sys.stderr,
        )
        return 2
    if args.workers is not None and args.workers < 1:
        print("symnum prove: --workers must be at least 1", file=sys.stderr)
        return 2
    if args.file:
        return _file(args, methods)
    if args.figure:
        print("symnum prove: --figure goes with FILE", file=sys.stderr)
        return 2
    if args.gclc:
        return _gclc(args, methods)
    if args.ag:
        from .alphageometry.cli import run as run_ag_cli

        return run_ag_cli(args, methods, _Progress)
    statements = load_corpus()
    with _Progress(len(statements), args.quiet) as bar:
        rows = run_corpus(methods, args.timeout, statements, progress=bar.wrap(_print_row(methods, bar)),
                          workers=args.workers, address=args.scheduler)  # fmt: skip
    print(summary(rows, methods))
    if args.json:
        atomic_write(args.json, json.dumps({"statements": rows}, indent=1, ensure_ascii=False))
    if args.html:
        from .html_report import write_corpus

        print(f"report: {write_corpus(args.html, rows, statements, methods)}")
    wrong = [
        r["name"]
        for r in rows
        if r["expect"] is False and any(m["status"] == "proved" for m in r["methods"].values())
    ]
    return 1 if wrong else 0


def _file(args, methods):
    """``symnum prove FILE``: every method's proof printed; ``--figure OUT`` draws the theorem."""
    try:
        st = load_statement(args.file)
    except (OSError, StatementSyntaxError) as exc:
        print(f"symnum prove: {exc}", file=sys.stderr)
        return 2
    if args.figure:
        from .errors import DegenerateConstruction
        from .figure import draw

        try:
            draw(st, args.figure)
        except (DegenerateConstruction, ValueError) as exc:
            print(f"symnum prove: --figure: {exc}", file=sys.stderr)
            return 2
        print(f"figure: {args.figure}")
    for method in methods:
        print(prove(st, method, timeout=args.timeout))
    return 0


class _Progress:
    """A tqdm bar on a terminal (one step per theorem, its name and the elapsed time); rows printed
    through it so the bar stays at the bottom. Silent with ``--quiet`` or when stderr is not a terminal."""

    def __init__(self, total, quiet):
        self.bar = None
        if not quiet and sys.stderr.isatty():
            from tqdm.auto import tqdm

            self.bar = tqdm(total=total, file=sys.stderr, unit="theorem", leave=False)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.close()

    def print(self, text):
        if self.bar is None:
            print(text, flush=True)
        else:
            self.bar.write(text)

    def wrap(self, show):
        def step(row):
            show(row)
            if self.bar is not None:
                self.bar.set_description_str(str(row.get("name", ""))[:40])
                self.bar.update()

        return step


def _gclc(args, methods):
    """``--gclc DIR``: one row per theorem, the per-method summary, the unproved theorems and why."""
    from . import gclc_report
    from .corpora import CorpusNotFoundError, corpus_path, is_corpus_name
    from .gclc import read_collection

    try:
        folder = corpus_path(args.gclc) if is_corpus_name(args.gclc) else Path(args.gclc)
    except CorpusNotFoundError as exc:
        print(f"symnum prove: --gclc: {exc}", file=sys.stderr)
        return 2
    if not folder.is_dir():
        print(f"symnum prove: --gclc {args.gclc}: not a directory", file=sys.stderr)
        return 2
    theorems = read_collection(folder)
    if not theorems:
        print(f"symnum prove: --gclc {args.gclc}: no *.gcl file", file=sys.stderr)
        return 2
    print(gclc_report.header(methods))
    with _Progress(len(theorems), args.quiet) as bar:
        report = gclc_report.run_gclc(
            theorems,
            methods,
            args.timeout,
            progress=bar.wrap(lambda row: bar.print(gclc_report.format_row(row, methods))),
            workers=args.workers,
            address=args.scheduler,
        )
    print(gclc_report.format_summary(report, methods))
    if args.json:
        atomic_write(args.json, json.dumps(report, indent=1, ensure_ascii=False))
    if args.html:
        from .html_report import write_gclc

        print(f"report: {write_gclc(args.html, report, theorems, methods)}")
    return 0


def _print_row(methods, out=None):
    print(f"{'statement':40s} {'expect':6s} " + " ".join(f"{m:>18s}" for m in methods))
    write = out.print if out is not None else (lambda text: print(text, flush=True))

    def show(row):
        cells = [f"{row['methods'][m]['status']:>9s} {row['methods'][m]['seconds']:7.2f}s" for m in methods]
        write(f"{row['name']:40s} {str(row['expect']).lower():6s} " + " ".join(cells))

    return show


def summary(rows, methods):
    """Per method: proved / disproved / unknown / timeout counts, median and maximum time."""
    lines = [
        "",
        f"{'method':10s} {'proved':>7s} {'disproved':>9s} {'unknown':>7s} {'timeout':>7s} {'median s':>9s} {'max s':>7s}",  # noqa: E501
    ]
    for m in methods:
        r = method_summary(rows, m)
        lines.append(
            f"{m:10s} {r['proved']:7d} {r['disproved']:9d} {r['unknown']:7d} {r['timeout']:7d} "
            f"{r['median_seconds']:9.3f} {r['max_seconds']:7.2f}"
        )
    true_rows = [r for r in rows if r["expect"]]
    proved_any = sum(any(v["status"] == "proved" for v in r["methods"].values()) for r in true_rows)
    false_proved = sum(
        any(v["status"] == "proved" for v in r["methods"].values()) for r in rows if not r["expect"]
    )
    lines.append(
        f"true statements proved by some method: {proved_any}/{len(true_rows)}; "
        f"false statements proved: {false_proved}/{len(rows) - len(true_rows)}"
    )
    return "\n".join(lines)


__all__ = ["add_parser", "main", "summary", "prove_all"]
