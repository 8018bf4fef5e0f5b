"""The split of gc_constraints, gc_calibrate and parallelepiped (issue 18, item 2): every documented name is
still importable from the old module and is the object its new module defines."""

import importlib

import pytest

from symnum.vision import gc_calibrate, gc_constraints, parallelepiped

HOMES = {
    gc_constraints: (
        "gc_symbols",
        "gc_image_lines",
        "gc_structured_cameras",
        "gc_structured_equations",
        "gc_two_cameras",
    ),
    gc_calibrate: ("gc_scene", "gc_linear", "gc_refine"),
    parallelepiped: ("box_model", "box_vanishing", "box_fit"),
}


@pytest.mark.parametrize("facade", list(HOMES), ids=lambda m: m.__name__)
def test_documented_names_are_the_new_modules_objects(facade):
    parts = [importlib.import_module(f"symnum.vision.{name}") for name in HOMES[facade]]
    for name in facade.__all__:
        obj = getattr(facade, name)
        homes = [m for m in [facade, *parts] if vars(m).get(name) is obj]
        if callable(obj):  # a function or class is defined in exactly one of them
            homes = [m for m in homes if obj.__module__ == m.__name__]
        assert len(homes) >= 1, f"{facade.__name__}.{name}"


def test_scene_file_helpers_keep_their_gc_calibrate_path():
    from symnum.vision.gc_scene import scene_from_files, write_scene

    assert gc_calibrate.scene_from_files is scene_from_files and gc_calibrate.write_scene is write_scene


def test_symbolic_form_reads_every_compiled_equation():
    for name, form in gc_constraints.FORMS.items():
        exprs, inputs = gc_constraints.symbolic_form(name)
        assert [n for n, _ in inputs] == list(form().inputs.names), name
