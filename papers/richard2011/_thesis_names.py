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

property_9 = plane_rotation_isoclinic_factors

#: The thesis's label → the function that computes it (its docstring's first line names the label).
THESIS_NAMES = {"Property 9": property_9}
