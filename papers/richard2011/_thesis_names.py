"""Richard 2011's numbers for symnum's descriptive names, for the items that quote the thesis.

symnum names a function for what it computes and puts the thesis's property or theorem in its docstring
(DESIGN.md, "Names"); the thesis-numbered names live only here. The file starts with ``_``, so the
registry does not read it as an item script.

Examples
--------
>>> property_9.__name__
'plane_rotation_isoclinic_factors'
"""

from symnum.rotations import plane_rotation_isoclinic_factors
from symnum.rotations.experiments import frobenius_error, ga_schur_task, mean_vector_error

property_9 = plane_rotation_isoclinic_factors
criterion_1 = frobenius_error  # ch. 3's error criteria
criterion_2 = mean_vector_error
fig_3_3_task = ga_schur_task  # a cell of the figure's sweep

#: The thesis's label → the function that computes it (its docstring's first line names the label).
THESIS_NAMES = {
    "Property 9": property_9,
    "criterion 1": criterion_1,
    "criterion 2": criterion_2,
    "Fig. 3.3": fig_3_3_task,
}
