"""AlphaGeometry's problem language in symnum: read, draw, translate, prove (issue 15).

* :mod:`.reader` — our own parser of the problem language and of ``defs.txt`` (the 68 constructions:
  arguments, preconditions, facts, numeric sketches); errors name the file and the line.
* :mod:`.sketch` — the numeric figure from the definitions' sketches (seeded, preconditions checked,
  drawn again until the goal holds, as AlphaGeometry does) and the residual of every predicate on it.
* :mod:`.translate` — each problem as a symnum :class:`~symnum.proving.statement.Statement` fitted to
  its figure: the figure decides every branch (the other intersection when the figure's point is
  known, the root the figure drew otherwise; the model then keeps the figure's component).
* :mod:`.corpus` — every method on every problem (one task per problem and method, locally, in a
  process pool or on Dask), the false variants, the report; ``symnum prove --ag FILE``.

Examples
--------
>>> from symnum.proving.alphageometry import parse_problem, read_defs, translate
>>> from symnum.proving import prove
>>> defs = read_defs()
>>> text = "a b c = triangle a b c; m = midpoint m a b; n = midpoint n a c ? para m n b c"
>>> p = parse_problem("midline", text, defs)
>>> prove(translate(p, defs).statement, "wu").status
'proved'
"""

from .corpus import Prepared, false_variant, load, prepare, prepare_all, run_ag
from .reader import (
    AGSyntaxError,
    Clause,
    Construction,
    Definition,
    Problem,
    parse_defs,
    parse_problem,
    parse_problems,
    read_defs,
    read_problems,
)
from .sketch import Figure, SketchError, draw, residual
from .translate import Translation, Untranslatable, translate

__all__ = [
    "AGSyntaxError",
    "Clause",
    "Construction",
    "Definition",
    "Figure",
    "Prepared",
    "Problem",
    "SketchError",
    "Translation",
    "Untranslatable",
    "draw",
    "false_variant",
    "load",
    "parse_defs",
    "parse_problem",
    "parse_problems",
    "prepare",
    "prepare_all",
    "read_defs",
    "read_problems",
    "residual",
    "run_ag",
    "translate",
]
