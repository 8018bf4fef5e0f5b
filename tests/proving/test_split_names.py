"""symnum.proving after the split of issue 18: the public names of the split modules are importable from
where they were, and are the objects of their new homes (the line limit and the import circles of the
whole package are tests/test_layout.py's)."""

import importlib

import pytest

#: the public module-level names of the four modules before they were split (git show f7158e4:<path>)
BEFORE = {
    "symnum.proving.model": "AlgebraicRoot Builder ChainElement Circle CoordinateBackend CoordinateModel"
    " DegenerateConstruction FloatBackend HALF Line NotSupported QUANTITIES QuadraticRoot RELATIONS"
    " coordinate_model figure_values model_ring predicate quantity",
    "symnum.proving.gclc": "ANGLE_NOTE BISECTOR_NOTE DEFAULT_T GclcError GclcTheorem IGNORED IGNORED_PREFIXES"
    " SUPPORTED Unsupported conjecture_statement evaluate gclc_paths model_instance numeric_residual"
    " parse_conjecture ratio_number read_collection read_gclc read_gclc_text statements swapped_conjecture"
    " tree_points",
    "symnum.proving.alphageometry.translate": "EMITTERS FIT_TOL RESERVED Translation Untranslatable"
    " goal_calls point_names translate",
    "symnum.proving.alphageometry.sketch": "Figure MARGIN Ray Round SAME SketchError Unsupported bisect"
    " bline circle_circle circumcentre draw foot holds line_circle line_line reduce residual",
}


@pytest.mark.parametrize("module", sorted(BEFORE))
def test_the_names_of_a_split_module_are_importable_where_they_were(module):
    mod = importlib.import_module(module)
    missing = [n for n in BEFORE[module].split() if not hasattr(mod, n)]
    assert missing == [], f"{module} lost {missing}"


def test_the_split_modules_reexport_the_objects_of_their_new_homes():
    from symnum.proving import backends, construction, gclc, model, predicates
    from symnum.proving.alphageometry import constructions, plane, sketch
    from symnum.proving.gclc import reader

    # the module, not the function that symnum.proving.alphageometry.translate names
    translate = importlib.import_module("symnum.proving.alphageometry.translate")

    assert (model.Builder, model.FloatBackend, model.quantity) == (
        construction.Builder,
        backends.FloatBackend,
        predicates.quantity,
    )
    assert translate.EMITTERS is constructions.EMITTERS  # a patched handler is the one translate uses
    assert (sketch.line_line, gclc.read_gclc_text) == (plane.line_line, reader.read_gclc_text)


def test_gclc_error_keeps_its_documented_home():
    from symnum.proving.gclc import GclcError

    assert f"{GclcError.__module__}.{GclcError.__qualname__}" == "symnum.proving.gclc.GclcError"
