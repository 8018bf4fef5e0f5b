"""Reader for GCLC theorem files (``*.gcl``): constructions and conjectures → :class:`Statement`.

The supported part of GCLC's language (Janičić's GCLC, as used by its prover samples):

* objects: ``point X x y``, ``line l A B``, ``intersec X l m``, ``intersec2 X Y a b`` (line/circle
  pairs), ``online X A B`` and ``online X l``, ``oncircle X O A``, ``midpoint M A B``, ``med l A B``,
  ``perp l A m``, ``parallel l A m``, ``foot X A l``, ``bis l A B C`` (internal bisector of ∠ABC),
  ``circle k O A``, ``towards X A B r`` (``X = A + r(B − A)``), ``translate X A B P`` (``X = P + B − A``);
* drawing, labelling and layout commands (``draw*``, ``cmark*``, ``printat``, ``dim``, ``color``, …) are
  ignored; any other command is recorded as unsupported (file, line, command) and an error is raised when
  a conjecture uses an object it defines;
* ``% skip`` on a line marks the next line as drawing-only; the construction's own object is then primed
  (``online B' O A``) and the conjecture names it without the prime (``B``);
* conjectures: ``prove { … }`` commands and ``% prove { … }`` comment lines (not ``%% prove``), with
  ``equal``, ``collinear``, ``parallel``, ``perpendicular``, ``harmonic``, ``same_length``,
  ``alg_sum_zero3`` and the quantities ``sratio``, ``segment`` (squared length), ``signed_area3``,
  ``signed_area4``, ``pythagoras_difference3``, ``angle`` (its tangent), ``mult``, ``sum``, ``ratio`` and
  numbers. ``% thmnamee`` gives the English name.

Conventions of GCLC kept by the reader: ``intersec2 X Y`` names the roots in GCLC's order (its
``get_intersec2``: line and circle, the larger y first — larger x for a horizontal line; two circles, the
smaller y first), a root that is an existing point is that point; ``bis`` is the internal bisector of the
picture; a ratio written as a long truncated decimal (``0.333333333``) is the fraction it truncates
(:func:`ratio_number`; ``papers/gclc-corpus/ERRATA.md``).

The text is read by our own tokenizer (words, numbers, braces); nothing is evaluated. Every conjecture
becomes a constructive :class:`Statement`: one of our predicates where there is one (collinear, parallel,
perpendicular, equal segments, equal angles), else ``vanishes(tree)`` — the quantity tree evaluated by
:func:`~symnum.proving.model.quantity` in each method's backend (coordinates for Wu and Gröbner,
area/vector invariants for the area method). Angles are oriented angles of lines (mod π) taken as
tangents ``det/dot`` (GCLC's provers reject them); an equality of tangents holds for the internal and the
external bisector alike, so the bisector's sign ambiguity does not change the statement. Each theorem
also carries a numeric instance — the file's coordinates, its ``% skip`` picture points for points on
lines and circles, GCLC's root of each ``intersec2`` — checked by :func:`numeric_residual`.

Examples
--------
>>> th = read_gclc_text('''
... point A 0 0
... point B 4 0
... point C 1 3
... midpoint M A B
... midpoint N A C
... % prove { parallel M N B C }
... ''', path="demo.gcl")
>>> [str(c) for c in th.statements[0].conclusions], th.statements[0].expect
(['parallel(M, N, B, C)'], True)

The package's modules: :mod:`~symnum.proving.gclc.syntax` (words, numbers, conjectures and
:class:`GclcError`), :mod:`~symnum.proving.gclc.reader` (the commands, :func:`read_gclc_text`),
:mod:`~symnum.proving.gclc.conjectures` (a conjecture as a :class:`~symnum.proving.statement.Statement`)
and :mod:`~symnum.proving.gclc.checks` (the file's numeric instance: residuals, swapped variants).
"""

from .checks import evaluate, model_instance, numeric_residual, swapped_conjecture
from .conjectures import conjecture_statement
from .reader import ANGLE_NOTE as ANGLE_NOTE
from .reader import BISECTOR_NOTE as BISECTOR_NOTE
from .reader import DEFAULT_T as DEFAULT_T
from .reader import IGNORED as IGNORED
from .reader import IGNORED_PREFIXES as IGNORED_PREFIXES
from .reader import SUPPORTED as SUPPORTED
from .reader import (
    GclcTheorem,
    Unsupported,
    gclc_paths,
    read_collection,
    read_gclc,
    read_gclc_text,
    statements,
)
from .syntax import GclcError, parse_conjecture, ratio_number
from .syntax import tree_points as tree_points

# the names imported ``as`` themselves were public before the split, though not in __all__
__all__ = ["GclcError", "GclcTheorem", "Unsupported", "conjecture_statement", "evaluate", "gclc_paths",
           "model_instance", "numeric_residual", "parse_conjecture", "ratio_number", "read_collection",
           "read_gclc", "read_gclc_text", "statements", "swapped_conjecture"]  # fmt: skip
