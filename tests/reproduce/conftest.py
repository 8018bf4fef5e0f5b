import textwrap

import pytest

from symnum.reproduce import registry


@pytest.fixture
def clean_registry(monkeypatch):
    """An empty item registry for the test, restored afterwards."""
    monkeypatch.setattr(registry, "_REGISTRY", {})
    monkeypatch.setattr(registry, "_LOADED", set())
    monkeypatch.setattr(registry, "_BROKEN", {})
    return registry


@pytest.fixture
def papers(tmp_path, clean_registry):
    """A papers/ folder with one thesis 'toy' and items of each kind and outcome."""
    root = tmp_path / "papers"
    (root / "toy").mkdir(parents=True)
    (root / "toy" / "items.py").write_text(
        textwrap.dedent("""
        import numpy as np
        import pandas as pd
        from symnum.reproduce import Repetitions, item

        @item("toy:good", kind="exact", title="a passing exact item")
        def good(ctx):
            ctx.write_table(pd.DataFrame({"x": [1, 2], "y": [0.5, 0.25]}))
            return {"half": 0.5000001, "vec": np.array([1.0, 2.0]), "name": "ok", "flag": True}

        @item("toy:bad", kind="exact", title="an exact item off by 0.1")
        def bad(ctx):
            return {"value": 1.1}

        @item("toy:stat", kind="statistical", title="a band of seeded repetitions, quick aware")
        def stat(ctx):
            n = ctx.repeats(1000, 10)
            rng = np.random.default_rng(ctx.seed)
            return {"mean_abs": Repetitions(np.abs(rng.normal(size=n))), "n": n}

        @item("toy:claim", kind="qualitative", title="a qualitative claim that does not hold")
        def claim(ctx):
            return {"claim": False}

        @item("toy:known", kind="exact", title="a documented difference")
        def known(ctx):
            return {"N": 455, "k": 7}

        @item("toy:boom", kind="qualitative", title="raises")
        def boom(ctx):
            raise RuntimeError("deliberate failure")
    """)
    )
    (root / "toy" / "expected.toml").write_text(
        textwrap.dedent("""
        thesis = "toy"
        [items.good.checks.half]
        expected = 0.5
        decimals = 3
        [items.good.checks.vec]
        expected = [1, 2]
        decimals = 0
        [items.good.checks.name]
        expected = "ok"
        [items.good.checks.flag]
        expected = true
        [items.bad.checks.value]
        expected = 1.0
        decimals = 2
        [items.stat.checks.mean_abs]
        expected = 0.7979
        compare = "band"
        band = "mean"
        source = "E|N(0, 1)| = sqrt(2/pi)"
        [items.claim.checks.claim]
        expected = true
        [items.known.checks.N]
        expected = 364
        compare = "equal"
        expected_difference = "erratum: 364 contradicts D = 100"
        corrected = 455
        [items.known.checks.k]
        expected = 7
        compare = "equal"
        [items.boom.checks.claim]
        expected = true
    """)
    )
    return root
