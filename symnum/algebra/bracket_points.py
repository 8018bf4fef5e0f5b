"""Point names of the bracket ring: their natural order (``p2 < p10``), sorting with the permutation's sign,
and the virtual points spanning the hyperplane at infinity (Bondyfalat 2000, Part II §1.2, Remark 18).
"""

import functools
import itertools
import re

#: Names of the virtual points spanning the hyperplane at infinity: 𝓗(x) = [x ∞1 ... ∞(d-1)].
INFINITY = ("∞1", "∞2", "∞3")


@functools.lru_cache(maxsize=4096)
def point_key(name):
    """Sort key of a point name: natural order (``p2 < p10``), ``∞`` points last.

    Examples
    --------
    >>> sorted(["p10", "b", "p2", "∞1", "a"], key=point_key)
    ['a', 'b', 'p2', 'p10', '∞1']
    """
    parts = re.split(r"(\d+)", name)
    return tuple(int(p) if i % 2 else p for i, p in enumerate(parts))


def sort_with_sign(points, key=point_key):
    """Sort ``points`` and return ``(sign, sorted tuple)``; sign 0 when a point repeats.

    Examples
    --------
    >>> sort_with_sign(("c", "a", "b"))
    (1, ('a', 'b', 'c'))
    >>> sort_with_sign(("b", "a", "c"))
    (-1, ('a', 'b', 'c'))
    >>> sort_with_sign(("a", "b", "a"))[0]
    0
    """
    keys = [key(p) for p in points]
    if len(set(keys)) < len(keys):
        return 0, tuple(sorted(points, key=key))
    inversions = sum(1 for i, j in itertools.combinations(range(len(keys)), 2) if keys[i] > keys[j])
    return (-1) ** inversions, tuple(sorted(points, key=key))
