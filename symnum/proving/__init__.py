"""symnum.proving: automated geometry theorem proving (Bondyfalat 2000, Part III ch. 1).

Statements are text files in our own format (:mod:`~symnum.proving.statement`, parsed without eval);
one construction semantics (:mod:`~symnum.proving.model`) feeds the methods, each returning a
:class:`Proof` (status ``proved``/``disproved``/``unknown``/``timeout``, NDG conditions, certificate,
trace, seconds):

* ``wu`` — characteristic sets in construction order, prem, component splitting (III §1.1.2);
* ``groebner`` — Rabinowitsch refutation and elimination ideals (III §1.1.1, Theorems 8–9);
* ``area`` — Chou–Gao–Zhang elimination of constructed points in reverse order (III §1.2.2);
* ``binomial`` — Richter-Gebert–Crapo binomial bracket proofs (III §1.2.1);
* ``numeric`` — the conclusion on thousands of random instances through a compiled kernel.

Beyond proving: :mod:`~symnum.proving.order` (constructive order and reducing set, III ch. 2, Alg. 5),
:mod:`~symnum.proving.discovery` (property discovery in the bracket algebra, III ch. 3, Alg. 6) and
:mod:`~symnum.proving.noisy` (noisy instances and inconsistent descriptions, III §1.3).

:func:`prove` runs one method in a worker process with a time budget; :func:`load_corpus` gives the shipped
corpus (``symnum prove --corpus`` on the command line), :func:`corpus_statement` one of its statements by
name. :mod:`~symnum.proving.gclc` reads GCLC's theorem files and :func:`run_gclc` runs every method on them
(``symnum prove --gclc DIR``); :mod:`~symnum.proving.alphageometry` reads AlphaGeometry's problem language,
draws each problem's figure and proves it on the figure's component (``symnum prove --ag ag:jgex``).
:func:`run_jobs` runs statements and methods as parallel tasks (a process pool or a Dask cluster).

Examples
--------
>>> from symnum.proving import parse_statement, prove
>>> st = parse_statement('''
... theorem: orthocentre
... expect: true
... points A B C
... H = intersection(perpendicular(A, line(B, C)), perpendicular(B, line(A, C)))
... show perpendicular(C, H, A, B)
... ''')
>>> prove(st, "wu").status, prove(st, "area").status
('proved', 'proved')
"""

from .alphageometry import AGSyntaxError, read_defs, read_problems, run_ag, translate
from .area import eliminate, prove_area
from .binomial import Binomial, bracket_index, collinear_relations, midpoint_relations, prove_binomial
from .discovery import Discovery, bracket_reducer, components, coordinate_reducer, describe, discover
from .gclc import (
    GclcError,
    GclcTheorem,
    numeric_residual,
    read_collection,
    read_gclc,
    read_gclc_text,
    swapped_conjecture,
)
from .gclc_report import run_gclc
from .groebner import elimination_ideal, generic_ideal_member, prove_groebner, rabinowitsch
from .methods import holds_on_some_branch, prove_numeric, prove_wu, wu_components
from .model import (
    DegenerateConstruction,
    FloatBackend,
    NotSupported,
    coordinate_model,
    figure_values,
    quantity,
)
from .noisy import conclusion_drift, constraint_rank, inconsistency, project
from .order import Description, build_in_order, constructive_order, reducing_set
from .proof import Deadline, Proof, Timeout
from .runner import (
    METHODS,
    corpus_dir,
    corpus_paths,
    corpus_statement,
    load_corpus,
    prove,
    prove_all,
    run_corpus,
    run_jobs,
)
from .statement import Statement, StatementSyntaxError, format_statement, load_statement, parse_statement
from .vectors import VectorBackend, vector_model
from .wu import basic_set, characteristic_set, initial, pclass, prem, remainder, split

__all__ = [
    "AGSyntaxError",
    "format_statement",
    "read_defs",
    "read_problems",
    "run_ag",
    "run_jobs",
    "translate",
    "figure_values",
    "Description",
    "Discovery",
    "GclcError",
    "GclcTheorem",
    "read_collection",
    "read_gclc",
    "read_gclc_text",
    "numeric_residual",
    "run_gclc",
    "swapped_conjecture",
    "generic_ideal_member",
    "holds_on_some_branch",
    "FloatBackend",
    "quantity",
    "bracket_reducer",
    "build_in_order",
    "components",
    "conclusion_drift",
    "constraint_rank",
    "constructive_order",
    "coordinate_reducer",
    "describe",
    "discover",
    "inconsistency",
    "project",
    "reducing_set",
    "METHODS",
    "Binomial",
    "Deadline",
    "DegenerateConstruction",
    "NotSupported",
    "Proof",
    "Statement",
    "StatementSyntaxError",
    "Timeout",
    "basic_set",
    "bracket_index",
    "characteristic_set",
    "collinear_relations",
    "coordinate_model",
    "corpus_dir",
    "corpus_paths",
    "corpus_statement",
    "eliminate",
    "elimination_ideal",
    "initial",
    "load_corpus",
    "load_statement",
    "midpoint_relations",
    "parse_statement",
    "pclass",
    "prem",
    "prove",
    "prove_all",
    "prove_area",
    "prove_binomial",
    "prove_groebner",
    "prove_numeric",
    "prove_wu",
    "rabinowitsch",
    "remainder",
    "run_corpus",
    "split",
    "VectorBackend",
    "vector_model",
    "wu_components",
]
