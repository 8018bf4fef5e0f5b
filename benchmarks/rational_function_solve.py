"""Benchmark: linear solves over ℚ(u, v), the number context of a ring with parameters, against SymPy.

On the same seeded random n×n systems (entries of degree ≤ 2 in u, v, 30 % of them fractions; one
right-hand side), in one run: :meth:`symnum.numbers.RationalFunctionField.solve` (Bareiss's fraction-free
elimination in ℤ[u, v] on FLINT) against SymPy's ``DomainMatrix.lu_solve`` over its fraction field
ZZ(u, v), both solutions checked equal. Printed: the median CPU time of each side over ``--repeat`` runs
(SymPy's once) and their ratio.

    OPENBLAS_NUM_THREADS=1 python benchmarks/rational_function_solve.py [--repeat 5] [--sizes 3 4 5]
"""

import argparse
import random
import time

import sympy
from _timing import median_time  # benchmarks/ is on sys.path when a script runs
from sympy.polys.matrices import DomainMatrix

from symnum.polys.ring import PolyRing

U, V = sympy.symbols("u v")


def random_entry(rng, fraction):
    monomials = [sympy.Integer(1), U, V, U * U, U * V, V * V]
    poly = sum(rng.randint(-3, 3) * m for m in monomials)
    den = sum(rng.randint(-2, 2) * m for m in monomials) if fraction else 1
    return poly / den if den != 0 else poly


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--sizes", type=int, nargs="+", default=[3, 4, 5])
    args = parser.parse_args()
    K = PolyRing(["x"], params=[U, V]).number_context
    print(f"{'n':>3} {'symnum (s)':>12} {'SymPy (s)':>12} {'ratio':>8}")
    for n in args.sizes:
        rng = random.Random(n)
        a = sympy.Matrix([[random_entry(rng, rng.random() < 0.3) for _ in range(n)] for _ in range(n)])
        b = sympy.Matrix([[random_entry(rng, False)] for _ in range(n)])
        ka, kb = K.matrix(a.tolist()), K.matrix(b.tolist())
        da, db = (m.to_field() for m in DomainMatrix.from_Matrix(a).unify(DomainMatrix.from_Matrix(b)))
        ours = median_time(lambda ka=ka, kb=kb: K.solve(ka, kb), args.repeat, clock=time.process_time)
        start = time.process_time()
        expected = da.lu_solve(db)
        theirs = time.process_time() - start
        assert K.solve(ka, kb) == [[K.convert(v)] for v in expected.to_Matrix()], n
        print(f"{n:>3} {ours:>12.4f} {theirs:>12.4f} {theirs / ours:>7.0f}×")


if __name__ == "__main__":
    main()
