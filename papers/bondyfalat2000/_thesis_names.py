"""Bondyfalat 2000's numbers for symnum's descriptive names, for the items that quote the thesis.

symnum names a function for what it computes and puts the thesis's equation, proposition or lemma in its
docstring (DESIGN.md, "Names"); the thesis-numbered names live only here. The file starts with ``_``, so
the registry does not read it as an item script.

Examples
--------
>>> THESIS_NAMES["(4.6)"] is eq46
True
>>> eq46.__name__
'generic_horizontal_plane_parallelism'
"""

from symnum.algebra import meet_printed
from symnum.algebra.dictionary import collinearity_identity
from symnum.vision import gc_constraints as gc

# Part II ch. 3 (one photograph and its map), ch. 4 (several photographs), §1.1 (the meet), §1.2 (dictionary).
corollary3 = gc.vertical_plane_parallelism
corollary3_rows = gc.vertical_plane_parallelism_rows
eq34 = gc.vertical_plane_orthogonality
eq34_rows = gc.vertical_plane_orthogonality_rows
eq35 = gc.horizontal_plane_orthogonality
eq37 = gc.horizontal_plane_parallelism
eq37_rows = gc.horizontal_plane_parallelism_rows
bilinear_41 = gc.match_bilinear_form
eq44 = gc.generic_vertical_plane_orthogonality
eq44_rows = gc.generic_vertical_plane_orthogonality_rows
eq45 = gc.generic_horizontal_plane_orthogonality
eq46 = gc.generic_horizontal_plane_parallelism
eq46_rows = gc.generic_horizontal_plane_parallelism_rows
lemma8_identity = collinearity_identity
meet_prop24_printed = meet_printed

#: The thesis's label → the function that computes it (its docstring's first line names the label).
THESIS_NAMES = {
    "Corollary 3": corollary3,
    "(3.4)": eq34,
    "(3.5)": eq35,
    "(3.7)": eq37,
    "(4.1)": bilinear_41,
    "(4.4)": eq44,
    "(4.5)": eq45,
    "(4.6)": eq46,
    "Lemma 8": lemma8_identity,
    "Prop. 24": meet_prop24_printed,
}
