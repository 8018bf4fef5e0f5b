"""One base for symnum's errors: every public exception class of the package is a SymnumError, keeps the
built-in base it always had, and the readers' errors and the solver's bad input are InputErrors."""

import importlib
import inspect
import pkgutil

import pytest

import symnum
from symnum.errors import InputError, SymnumError

# internal control flow, never seen by a caller (caught where raised)
PRIVATE = {"_TooBig", "FieldFull", "NotExact", "NotModular"}


def _exception_classes():
    found = {}
    for info in pkgutil.walk_packages(symnum.__path__, "symnum."):
        module = importlib.import_module(info.name)
        for name, obj in vars(module).items():
            if inspect.isclass(obj) and issubclass(obj, BaseException) and obj.__module__ == info.name:
                found[f"{info.name}.{name}"] = obj
    return found


CLASSES = _exception_classes()


def test_the_walk_finds_the_known_errors():
    names = {k.rsplit(".", 1)[1] for k in CLASSES}
    assert {"GclcError", "SolverError", "InputError", "RingError", "NotARotationError"} <= names


@pytest.mark.parametrize("qualname", sorted(k for k in CLASSES if k.rsplit(".", 1)[1] not in PRIVATE))
def test_every_public_error_is_a_symnum_error(qualname):
    assert issubclass(CLASSES[qualname], SymnumError), qualname


@pytest.mark.parametrize(
    "qualname, builtin",
    [
        ("symnum.proving.gclc.GclcError", ValueError),
        ("symnum.proving.alphageometry.reader.AGSyntaxError", ValueError),
        ("symnum.proving.statement.StatementSyntaxError", ValueError),
        ("symnum.algebra.bracket_parse.BracketSyntaxError", ValueError),
        ("symnum.vision.scene_files.SceneFileError", ValueError),
        ("symnum.vision.scene_model.SceneModelError", ValueError),
        ("symnum.reproduce.expected.ExpectedFileError", ValueError),
        ("symnum.polys.errors.InputError", ValueError),
    ],
)
def test_bad_input_is_an_input_error_and_still_what_it_was(qualname, builtin):
    cls = CLASSES[qualname]
    assert issubclass(cls, InputError) and issubclass(cls, builtin)


def test_readers_keep_their_location_and_message():
    from symnum.proving.gclc import GclcError
    from symnum.proving.statement import StatementSyntaxError

    err = GclcError("unknown command 'circel'", path="a.gcl", line=4)
    assert (str(err), err.path, err.line, err.reason) == (
        "a.gcl:4: unknown command 'circel'",
        "a.gcl",
        4,
        "unknown command 'circel'",
    )
    err = StatementSyntaxError("expected ')'", line=2, column=7, path="t.txt")
    assert (str(err), err.line, err.column, err.reason) == ("t.txt:2:7: expected ')'", 2, 7, "expected ')'")


def test_the_solver_names_a_bad_equation_with_an_input_error():
    import sympy as sp

    from symnum import polys

    x, y = sp.symbols("x y")
    with pytest.raises(InputError, match="equation 1"):
        polys.solve_system([x**2 - 1, y * sp.nan], [x, y])
    with pytest.raises(polys.SolverError):  # what it was before: callers catching SolverError still do
        polys.solve_system([x**2 - 1, sp.sin(y)], [x, y])
