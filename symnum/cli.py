"""The ``symnum`` command.

``symnum reproduce --all`` regenerates every registered thesis table and figure under
``papers/<thesis>/out/`` and prints the comparison with the printed values. Exit codes: 0 when no check
fails and nothing errors (documented differences listed, not failing), 1 otherwise, 2 for a usage error.
"""

import argparse
import sys

import symnum


def main(argv=None):
    """Entry point of the ``symnum`` command; returns the exit code."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help(sys.stderr)
        return 2
    return args.func(parser, args)


def _parser():
    parser = argparse.ArgumentParser(prog="symnum", description="symbolic-numeric research toolkit")
    parser.add_argument("--version", action="version", version=f"symnum {symnum.__version__}")
    sub = parser.add_subparsers(dest="command")
    rep = sub.add_parser("reproduce", help="regenerate thesis tables and figures and compare them")
    rep.add_argument(
        "ids", nargs="*", metavar="ID", help="item ids, thesis names or globs (e.g. 'richard2011:*')"
    )
    rep.add_argument("--all", action="store_true", help="run every registered item")
    rep.add_argument("--list", action="store_true", help="list the registered items and exit")
    rep.add_argument("--quick", action="store_true", help="reduced repetitions for statistical items")
    rep.add_argument("--json", metavar="FILE", help="also write a machine-readable report")
    rep.add_argument(
        "--html",
        metavar="DIR",
        help="also write a self-contained HTML report (index.html, a page per item with its figures)",
    )
    rep.add_argument("--scheduler", metavar="ADDRESS", help="hand sweeps to a Dask cluster (tcp://host:port)")
    rep.add_argument(
        "--executor",
        choices=("local", "process", "dask"),
        default="local",
        help="executor for sweeps when no --scheduler is given (default: local)",
    )
    rep.add_argument("--seed", type=int, default=0, help="base seed of random experiments (default 0)")
    rep.add_argument("--papers", metavar="DIR", help="papers/ folder (default: the clone's)")
    rep.add_argument("--no-progress", "--quiet", action="store_true", help="no progress bar")
    rep.set_defaults(func=_reproduce)
    _add_prove(sub)
    return parser


def _add_prove(sub):
    from symnum.proving import cli as proving_cli

    proving_cli.add_parser(sub)


def _reproduce(parser, args):
    from symnum import reproduce

    try:
        known = reproduce.discover(args.papers)
    except (FileNotFoundError, ValueError) as exc:
        print(f"symnum reproduce: {exc}", file=sys.stderr)
        return 2
    for path, error in reproduce.broken_scripts().items():
        print(f"symnum reproduce: {path} failed to load: {error.strip().splitlines()[-1]}", file=sys.stderr)
    if args.list:
        for it in known:
            print(f"{it.id:40s} {it.kind:12s} {it.title}")
        return 0
    if bool(args.ids) == bool(args.all):
        print("symnum reproduce: give item ids or --all (not both); --list shows the items", file=sys.stderr)
        return 2
    try:
        report = reproduce.run(
            None if args.all else args.ids,
            papers_dir=args.papers,
            quick=args.quick,
            seed=args.seed,
            scheduler=args.scheduler,
            executor=args.executor,
            progress=False if args.no_progress else None,
        )
    except reproduce.UnknownItemError as exc:
        print(f"symnum reproduce: {exc.args[0]}", file=sys.stderr)
        return 2
    except reproduce.ExpectedFileError as exc:
        print(f"symnum reproduce: {exc}", file=sys.stderr)
        return 1
    print(report.table())
    if args.json:
        report.write_json(args.json)
    if args.html:
        from symnum.reproduce.html import write_html

        print(f"report: {write_html(report, args.html)}")
    return report.exit_code


if __name__ == "__main__":
    sys.exit(main())
