"""The Richter-Gebert–Crapo binomial bracket method (Bondyfalat 2000, III §1.2.1, Prop. 53, Def. 20,
Corollary 4, Examples 2–5).

Hypotheses become *binomial relations* ``m1 = a·m2`` between bracket monomials (``a = ±1``): from a
collinearity of X, Y, Z and any two other points P, Q, the Grassmann–Plücker relation
``[XYP][XZQ] − [XYQ][XZP] = [XYZ][XPQ]`` gives ``[XYP][XZQ] = [XYQ][XZP]``; from a midpoint M of AB
(affine points, 𝓗 = 1), ``[PAM] = −[PBM]``. The morphism F (Def. 20) maps a relation to its exponent
vector over the brackets and a sign parity in ℤ/2 (for ln a, ln(−1) = iπ); the conclusion follows if
F(c) is a rational combination of the F(h_j) with odd denominator and matching parity (Cor. 4).

Examples
--------
>>> from symnum.proving import corpus_statement
>>> st = corpus_statement("medians")   # the medians meet: show collinear(A, A1, G)
>>> p = prove_binomial(st)
>>> p.status
'proved'
"""

import itertools
from dataclasses import dataclass
from math import lcm

import flint
import sympy

from symnum._compat import python_random, renamed_keywords

from .errors import NotSupported
from .proof import Deadline, Proof
from .statement import Call


@dataclass(frozen=True)
class Binomial:
    """A binomial relation ``left = sign · right`` between products of brackets (III (1.1)).

    ``left`` and ``right`` are tuples of brackets, each a tuple of three point names (unsorted: the
    signs of the permutations are taken into account by :meth:`vector`).
    """

    left: tuple
    right: tuple
    sign: int = 1
    label: str = ""
    witness: tuple = ()  # for a conclusion: the bracket [XPQ] that must not vanish (GP relation)

    def holds(self, coords):
        """Exact check on a configuration ``{name: (x, y)}`` (FLINT ``fmpq``, Fractions or ints)."""
        return _monomial_value(self.left, coords) == self.sign * _monomial_value(self.right, coords)

    def ratio(self, symbols):
        """``left / (sign · right)`` as a rational function of bracket symbols (1 when it holds)."""
        return _monomial_symbol(self.left, symbols) / (self.sign * _monomial_symbol(self.right, symbols))

    def vector(self, index):
        """F (Def. 20): exponent vector over the sorted brackets in `index`, and the sign parity."""
        vec = [0] * (len(index) - ("__order__" in index))
        sign = self.sign
        for side, step in ((self.left, 1), (self.right, -1)):
            for b in side:
                s, key = _sort(b, index)
                vec[index[key]] += step
                sign *= s
        return vec, (0 if sign == 1 else 1)

    def __str__(self):
        def mono(m):
            return "".join("|" + ",".join(b) + "|" for b in m)

        sign = "" if self.sign == 1 else "−"
        return f"{self.label + ': ' if self.label else ''}{mono(self.left)} = {sign}{mono(self.right)}"


def _det3(rows):
    (a, b), (c, d), (e, f) = rows
    return a * (d - f) - b * (c - e) + (c * f - d * e)


def _monomial_value(mono, coords):
    out = 1
    for b in mono:
        out *= _det3([coords[p] for p in b])
    return out


def _sort(b, index):
    """Sign of the permutation sorting bracket `b` by the point order of `index`, and the sorted key."""
    order = index["__order__"]
    keys = [order[p] for p in b]
    inv = sum(1 for i, j in itertools.combinations(range(3), 2) if keys[i] > keys[j])
    return (-1) ** inv, tuple(sorted(b, key=order.get))


def _monomial_symbol(mono, symbols):
    out = sympy.Integer(1)
    for b in mono:
        out *= symbols[tuple(b)] if tuple(b) in symbols else _sym_sorted(b, symbols)
    return out


def _sym_sorted(b, symbols):
    for perm in itertools.permutations(b):
        if perm in symbols:
            inv = sum(
                1 for i, j in itertools.combinations(range(3), 2) if b.index(perm[i]) > b.index(perm[j])
            )
            return (-1) ** inv * symbols[perm]
    raise KeyError(b)


def bracket_index(points):
    """Column index of the brackets of `points` (lexicographic in the given point order, Example 4)."""
    index = {b: i for i, b in enumerate(itertools.combinations(points, 3))}
    index["__order__"] = {p: i for i, p in enumerate(points)}
    return index


def collinear_relations(x, y, z, others, pivots=None):
    """Binomials of the collinearity of x, y, z: pivot X, pairs (P, Q) of other points (Example 3)."""
    out = []
    for pivot in pivots or (x, y, z):
        a, b = [p for p in (x, y, z) if p != pivot]
        for p, q in itertools.combinations([o for o in others if o not in (x, y, z)], 2):
            out.append(
                Binomial(
                    ((pivot, a, p), (pivot, b, q)),
                    ((pivot, a, q), (pivot, b, p)),
                    1,
                    f"{pivot} on ({a}{b}) [{p},{q}]",
                    (pivot, p, q),
                )
            )
    return out


def midpoint_relations(m, a, b, others):
    """Binomials of "M midpoint of AB" (affine points): ``[P,A,M] = −[P,B,M]`` for every other P."""
    return [
        Binomial(((p, a, m),), ((p, b, m),), -1, f"{m} midpoint of [{a}{b}] [{p}]")
        for p in others
        if p not in (m, a, b)
    ]


def _named(step, args):
    if not all(isinstance(a, str) for a in args):
        raise NotSupported(
            f"the binomial method needs named points: {step.name} = {step.call.name}(…) has a nested call"
        )
    return tuple(args)


def _facts(st):
    """Collinearity and midpoint facts of an incidence construction (else NotSupported)."""
    if st.is_algebraic:
        raise NotSupported("an algebraic statement has no construction")
    if st.assumptions:
        raise NotSupported("non-constructive hypotheses ('assume'): the binomial method needs constructions")
    if not st.conclusions:
        raise NotSupported("no conclusion to prove")
    names, col, mid = [], [], []

    def line_points(arg):
        if isinstance(arg, Call) and arg.name == "line" and all(isinstance(a, str) for a in arg.args):
            if arg.args[0] == arg.args[1]:
                raise NotSupported(f"degenerate construction: the points of {arg} differ fails identically")
            return arg.args
        raise NotSupported("the binomial method needs lines given as line(P, Q) of named points")

    for step in st.steps:
        c = step.call
        names.append(step.name)
        if c.name == "free":
            continue
        if c.name == "on_line":
            col.append((step.name, *line_points(c.args[0])))
        elif c.name == "intersection":
            col += [(step.name, *line_points(a)) for a in c.args]
        elif c.name == "midpoint":
            args = _named(step, c.args)
            if args[0] == args[1]:
                text = f"the points of midpoint {step.name} differ"
                raise NotSupported(f"degenerate construction: {text} fails identically")
            col.append((step.name, *args))
            mid.append((step.name, *args))
        else:
            raise NotSupported(f"the binomial method handles incidences and midpoints, not {c.name}")
    return names, col, mid


@renamed_keywords(seed="rng")
def random_instance(st, rng=7):
    """Exact coordinates (``flint.fmpq``) of the points of an incidence construction at random rational
    free points and line parameters, drawn from ``rng`` (a seed or a numpy Generator; ``seed=`` is its
    deprecated alias; an integer seeds Python's :class:`random.Random`).

    Examples
    --------
    >>> from symnum.proving.statement import parse_statement
    >>> st = parse_statement("expect: true\\npoints A B\\nM = midpoint(A, B)\\nshow collinear(A, B, M)")
    >>> p = random_instance(st)
    >>> p["M"] == tuple((a + b) / 2 for a, b in zip(p["A"], p["B"]))
    True
    """
    rnd = python_random(rng)

    def number():
        return flint.fmpq(rnd.randint(-(10**6), 10**6), rnd.randint(1, 1000))

    pts = {}
    for step in st.steps:
        c = step.call
        if c.name == "free":
            pts[step.name] = (number(), number())
        elif c.name == "on_line":
            (ax, ay), (bx, by) = (pts[p] for p in c.args[0].args)
            if (ax, ay) == (bx, by):
                raise NotSupported(f"degenerate construction: the line of {step.name} has two equal points")
            t = number()
            pts[step.name] = (ax + t * (bx - ax), ay + t * (by - ay))
        elif c.name == "intersection":
            (a, b), (e, f) = ([pts[p] for p in line.args] for line in c.args)
            u, v = (b[0] - a[0], b[1] - a[1]), (f[0] - e[0], f[1] - e[1])
            den = u[0] * v[1] - u[1] * v[0]
            if den == 0:
                raise NotSupported(f"degenerate construction: the lines of {step.name} are parallel")
            t = ((e[0] - a[0]) * v[1] - (e[1] - a[1]) * v[0]) / den
            pts[step.name] = (a[0] + t * u[0], a[1] + t * u[1])
        elif c.name == "midpoint":
            (ax, ay), (bx, by) = (pts[p] for p in c.args)
            pts[step.name] = ((ax + bx) / 2, (ay + by) / 2)
    return pts


def conclusion_relations(call, others):
    """Binomial forms of a collinearity or concurrency conclusion (Lemma 9 for concurrency)."""
    if call.name == "collinear":
        return collinear_relations(*call.args, others)
    if call.name == "concurrent":
        a, b, c, d, e, f = call.args  # lines AB, CD, EF (Lemma 9, corrected sign "−", spec §12)
        return [Binomial(((a, b, e), (c, d, f)), ((a, b, f), (c, d, e)), 1, "concurrency")]
    raise NotSupported(f"the binomial method proves collinearity and concurrency, not {call.name}")


def _nonzero(st, names):
    """Brackets that do not vanish at an exact random instance (vanishing ones cannot enter a binomial;
    a bracket nonzero at one instance is nonzero in general position)."""
    pts = random_instance(st)
    return {b for b in itertools.combinations(names, 3) if _det3([pts[p] for p in b]) != 0}


def solve(relations, target, index):
    """Corollary 4: rational x with Σ x_j F(h_j) = F(c), odd common denominator and matching parity."""
    return Span(relations, index).solve(target)


class Span:
    """The span over ℚ of the exponent vectors F(h_j) of binomial relations (Def. 20), reduced once.

    The vectors are the columns of H (``flint.fmpq_mat``); the reduced row echelon form of ``[H | I]``
    gives ``E`` with ``E·H = R`` (R reduced). A target t is in the span iff ``(E·t)_r = 0`` below the rank,
    and then ``x_(pivot of row r) = (E·t)_r`` — the solution of the rref of ``[H | t]``, for every
    conclusion without reducing again.
    """

    def __init__(self, relations, index):
        self.rows = [r.vector(index) for r in relations]
        self.index = index
        n, m = len(index) - 1, len(self.rows)
        entries = [0] * (n * (m + n))
        for j, (vec, _) in enumerate(self.rows):
            for i, v in enumerate(vec):
                if v:
                    entries[i * (m + n) + j] = v
        for i in range(n):
            entries[i * (m + n) + m + i] = 1
        rref, _ = flint.fmpq_mat(n, m + n, entries).rref()  # rank n: the rows of I
        pivots = [next(j for j in range(m + n) if rref[r, j] != 0) for r in range(n)]
        self.pivots = [j for j in pivots if j < m]  # pivots increase: the first rows are H's
        self.rank = len(self.pivots)
        self.transform = flint.fmpq_mat([[rref[i, m + k] for k in range(n)] for i in range(n)])

    def solve(self, target):
        """``(den, alpha)`` with ``den·F(c) = Σ alpha_j F(h_j)`` (den odd, parities matching), or None."""
        tv, tp = target.vector(self.index)
        y = self.transform * flint.fmpq_mat([[v] for v in tv])
        if any(y[r, 0] != 0 for r in range(self.rank, y.nrows())):
            return None
        x = [flint.fmpq(0)] * len(self.rows)
        for r, col in enumerate(self.pivots):
            x[col] = y[r, 0]
        den = lcm(*[int(v.q) for v in x]) if x else 1
        alpha = [int(v * den) for v in x]
        parity = sum(a * p for a, (_, p) in zip(alpha, self.rows, strict=True)) % 2
        if den % 2 == 0 or (den * tp) % 2 != parity:
            return None
        return den, alpha


@renamed_keywords(deadline="timeout")
def prove_binomial(st, timeout=None):
    """Binomial bracket proof of a collinearity/concurrency (Prop. 53, Corollary 4)."""
    deadline = Deadline.of(timeout)
    try:
        names, col, mid = _facts(st)
        alive = _nonzero(st, names)
    except NotSupported as exc:
        return Proof(st.name, "binomial", "unknown", seconds=deadline.elapsed(), reason=str(exc))
    index = bracket_index(names)
    order = index["__order__"]

    def usable(rel):
        brackets = rel.left + rel.right + ((rel.witness,) if rel.witness else ())
        return all(tuple(sorted(b, key=order.get)) in alive for b in brackets)

    hyps = [r for f in col for r in collinear_relations(*f, names) if usable(r)]
    hyps += [r for f in mid for r in midpoint_relations(*f, names) if usable(r)]
    trace = [f"{len(hyps)} binomial hypotheses over {len(index) - 1} brackets"]
    certs, span = [], None
    for call in st.conclusions:
        try:
            forms = [c for c in conclusion_relations(call, names) if usable(c)]
        except NotSupported as exc:
            return Proof(
                st.name, "binomial", "unknown", seconds=deadline.elapsed(), reason=str(exc), trace=trace
            )
        for c in forms:
            deadline.check()
            span = span or Span(hyps, index)
            sol = span.solve(c)
            if sol is not None:
                certs.append(certificate(c, hyps, *sol))
                break
        else:
            reason = "no combination of the hypothesis binomials gives the conclusion (not a disproof)"
            return Proof(
                st.name, "binomial", "unknown", seconds=deadline.elapsed(), reason=reason, trace=trace
            )
    ndg = [f"|{','.join(b)}| ≠ 0" for b in sorted({b for c in certs for b in c[1]})]
    ndg += [f"|{','.join(c[2])}| ≠ 0 (the conclusion binomial means collinearity)" for c in certs if c[2]]
    text = [line for c in certs for line in c[0]]
    return Proof(
        st.name, "binomial", "proved", ndg=ndg, certificate=text, trace=trace, seconds=deadline.elapsed()
    )


def certificate(target, hyps, den, alpha):
    """Multiplicative certificate ``c^den = Π h_j^α_j`` as text, and the brackets it uses."""
    used = [(a, h) for a, h in zip(alpha, hyps, strict=True) if a]
    lines = [f"c: {target}"]
    lines += [f"h{k + 1}: {h}" for k, (_, h) in enumerate(used)]
    factors = " · ".join(f"h{k + 1}^{a}" if a != 1 else f"h{k + 1}" for k, (a, _) in enumerate(used))
    lines.append(f"c{'^' + str(den) if den != 1 else ''} = {factors}")
    brackets = {tuple(b) for _, h in used for b in h.left + h.right} | {
        tuple(b) for b in target.left + target.right
    }
    return lines, {tuple(sorted(b)) for b in brackets}, target.witness
