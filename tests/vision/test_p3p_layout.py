"""The layout of P3P after its split (issue 18, items 1 and 2): every public name where it was documented,
the régionnement in its own module, and the multiplication matrix and the Newton polish taken from
symnum.polys (the line limit and import circles of the whole package: tests/test_layout.py)."""

from pathlib import Path

from symnum import polys
from symnum.vision import _p3p_distances, _p3p_macaulay, p3p, p3p_regions

# the régionnement: its module's public names (read from __all__, not from the module's namespace: the
# mutation job's mutmut defines a public function per mutant there)
REGIONS = sorted(p3p_regions.__all__)


def test_public_names_stay_in_symnum_vision_p3p():
    assert len(p3p.__all__) == 20
    missing = [name for name in p3p.__all__ if not hasattr(p3p, name)]
    assert missing == []
    # the régionnement is its own module; the front door re-exports the same objects
    assert len(REGIONS) == 10 and "count_grid" in REGIONS and "h_function" in REGIONS
    # every public function the module defines is in __all__
    defined = {
        name
        for name, value in vars(p3p_regions).items()
        if not name.startswith(("_", "x_")) and getattr(value, "__module__", None) == p3p_regions.__name__
    }
    assert defined <= set(REGIONS)
    assert all(getattr(p3p, name) is getattr(p3p_regions, name) for name in REGIONS)
    assert set(REGIONS) <= set(p3p.__all__)


def test_macaulay_and_newton_come_from_polys():
    m, basis, size = _p3p_macaulay.multiplication_matrix()
    system, gens = polys.systems.p3p()
    mac = polys.macaulay_matrix(system, gens, f0=gens[0], params=polys.systems.P3P_PARAMS)
    assert (size, basis) == (mac.size, list(mac.basis))
    assert (m - polys.multiplication_matrix(mac)).applyfunc(lambda e: e.cancel()).is_zero_matrix
    source = Path(_p3p_distances.__file__).read_text()
    assert "from symnum.polys.newton import newton" in source and source.count("for _ in range") == 0
