"""``symnum prove --ag FILE``: every method on every problem of an AlphaGeometry file (see :mod:`.corpus`)."""

import json
import sys
from pathlib import Path

from symnum._io import atomic_write

from ..corpora import CorpusNotFoundError
from ..statement import format_statement
from .corpus import format_row, format_summary, header, load, prepare_all, run_ag
from .reader import AGSyntaxError, short_name


def thm_files(prepared, folder):
    """Write each translated problem as ``folder/<name>.thm``; returns ``(written paths, skipped names)``."""
    folder = Path(folder)
    written, skipped, taken = [], [], set()
    for prep in prepared:
        if prep.statement is None:
            skipped.append(f"{short_name(prep.problem)}: {prep.error}")
            continue
        stem = short_name(prep.problem)
        name, k = stem, 1
        while name in taken:
            k += 1
            name = f"{stem}-{k}"
        taken.add(name)
        text = f"# {prep.problem.name}\n# AlphaGeometry: {prep.problem.text}\n" + format_statement(
            prep.statement
        )
        written.append(atomic_write(folder / f"{name}.thm", text + "\n"))
    return written, skipped


def _figures(prepared):
    """Per problem: the figure's values and roots for the HTML report's drawings."""
    out = []
    for prep in prepared:
        t = prep.translation
        out.append(None if t is None else (dict(t.values), dict(t.roots)))
    return out


def run(args, methods, progress_bar):
    """Run the ``--ag`` options of ``symnum prove`` (`progress_bar`: the command's progress class)."""
    try:
        problems, defs = load(args.ag, args.defs, args.only)
    except (AGSyntaxError, CorpusNotFoundError, KeyError) as exc:
        print(f"symnum prove: --ag: {exc}", file=sys.stderr)
        return 2
    prepared = prepare_all(problems, defs, rng=args.seed)
    if args.to_thm:
        written, skipped = thm_files(prepared, args.to_thm)
        print(f"wrote {len(written)} statements to {args.to_thm}")
        for line in skipped:
            print(f"  not translated: {line}")
        return 0
    print(header(methods))
    with progress_bar(len(prepared), args.quiet) as bar:
        rep = run_ag(
            prepared,
            methods,
            args.timeout,
            variants=args.variants,
            workers=args.workers,
            address=args.scheduler,
            progress=bar.wrap(lambda row: bar.print(format_row(row, methods))),
        )
    print(format_summary(rep, methods))
    if args.json:
        atomic_write(args.json, json.dumps(rep, indent=1, ensure_ascii=False))
    if args.html:
        from ..html_report import write_corpus

        path = write_corpus(
            args.html,
            rep["statements"],
            [p.statement for p in prepared],
            methods,
            title="AlphaGeometry problems",
            figures=_figures(prepared),
        )
        print(f"report: {path}")
    wrong = sum(rep.get("variants", {}).get("proved", {}).values())
    return 1 if wrong else 0


__all__ = ["run", "thm_files"]
