"""Bondyfalat 2000's numbers for symnum's descriptive names, for the items that quote the thesis.

symnum names a function for what it computes and puts the thesis's equation, proposition or lemma in its
docstring (DESIGN.md, "Names"); the thesis-numbered names live only here. The file starts with ``_``, so
the registry does not read it as an item script.

Examples
--------
>>> THESIS_NAMES["(4.6)"] is NUMBERED["eq46"]
True
>>> NUMBERED["eq46"].__name__
'generic_horizontal_plane_parallelism'
"""

from symnum.algebra import meet_printed
from symnum.algebra.dictionary import collinearity_identity
from symnum.vision import gc_constraints as gc

# Part II ch. 3 (one photograph and its map), ch. 4 (several photographs): the table of gc_constraints'
# deprecated aliases, here as the functions themselves; §1.1 (the meet), §1.2 (dictionary).
NUMBERED = gc.THESIS_NUMBERED_NAMES | {
    "lemma8_identity": collinearity_identity,
    "meet_prop24_printed": meet_printed,
}
globals().update(NUMBERED)

#: The thesis's label → its numbered name; THESIS_NAMES → the function that computes it (the function's
#: docstring's first line names the label).
LABELS = {
    "Corollary 3": "corollary3",
    "(3.4)": "eq34",
    "(3.5)": "eq35",
    "(3.7)": "eq37",
    "(4.1)": "bilinear_41",
    "(4.4)": "eq44",
    "(4.5)": "eq45",
    "(4.6)": "eq46",
    "Lemma 8": "lemma8_identity",
    "Prop. 24": "meet_prop24_printed",
}
THESIS_NAMES = {label: NUMBERED[name] for label, name in LABELS.items()}
