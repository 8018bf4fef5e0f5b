"""Constructive order and reducing set of a geometric description (Bondyfalat 2000, III §2.2, Alg. 5).

A :class:`Description` lists objects of 3-space — points, lines, planes — and constraints between two
objects: incidence (``on``), parallelism (``parallel``), orthogonality (``perpendicular``). Every constraint
is linear in each of its two objects (Condition 1), so once the other object is built an unknown object
lies in a linear space of its coordinates:

* point: homogeneous ``(x, w)`` in ℝ⁴; plane: ``(n, d)`` with ``n·x = d``; line: Plücker ``(v, m)`` in ℝ⁶
  with ``m = a × v``, on the Klein quadric ``v·m = 0``.

:func:`constructive_order` runs Algorithm 5: the degree of freedom (dof) of every unbuilt object is the
generic dimension of that linear space (∩ the Klein quadric for lines), computed by numerical rank on a
random instance (or on an approximate model, §2.2.2); the object of minimal dof is built next (ties:
smallest dimension, most inactive constraints, then description order or a ``choose`` callback); a
construction that makes another object impossible or equal to a built object is undone (backtracking).
:func:`reducing_set` then writes the rewriting rules / triangular set in affine charts.

Examples
--------
>>> d = Description.parse('''
... point P1 P2
... line l1 l2 l3 l4
... on P1 l1; on P1 l2; on P2 l3; on P2 l4
... parallel l1 l3; parallel l2 l4; perpendicular l3 l4
... ''')
>>> result = constructive_order(d, rng=0)
>>> result.order.index("l4") < result.order.index("l2")   # Bondyfalat 2000, Alg. 5, Example 9
True
"""

import re
from dataclasses import dataclass, field

import numpy as np
import sympy

from symnum._compat import renamed_keywords
from symnum.polys.fraction import FracField
from symnum.polys.ring import PolyRing

KINDS = {"point": (1, 4), "line": (2, 6), "plane": (3, 4)}  # dimension, size of the linear coordinates
RELATIONS = ("on", "parallel", "perpendicular")


@dataclass(frozen=True)
class Constraint:
    """``relation`` between objects ``a`` and ``b`` (``on``: incidence, either order)."""

    relation: str
    a: str
    b: str

    def other(self, name):
        return self.b if name == self.a else self.a

    def __str__(self):
        return f"{self.relation} {self.a} {self.b}"


@dataclass
class Description:
    """Objects ``{name: kind}`` (in description order) and constraints (Bondyfalat 2000, III §2.1)."""

    objects: dict
    constraints: list

    @classmethod
    def parse(cls, text):
        """Read ``point|line|plane NAMES`` and ``on|parallel|perpendicular A B`` lines (``;`` separates).

        Our own tokeniser: names are ``[A-Za-z_][A-Za-z0-9_']*``; nothing is evaluated.
        """
        objects, constraints = {}, []
        for number, raw in enumerate(re.split(r"[;\n]", text), 1):
            words = raw.split("#")[0].split()
            if not words:
                continue
            head, names = words[0], words[1:]
            if any(not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_']*", n) for n in names):
                raise ValueError(f"statement {number}: bad name in {raw.strip()!r}")
            if head in KINDS:
                objects.update((n, head) for n in names)
            elif head in RELATIONS and len(names) == 2 and all(n in objects for n in names):
                constraints.append(Constraint(head, *names))
            else:
                raise ValueError(f"statement {number}: cannot read {raw.strip()!r}")
        return cls(objects, constraints)

    def on(self, name):
        return [c for c in self.constraints if name in (c.a, c.b)]


# --- linear conditions on an unknown object given a built one ----------------------------------------
def _cross(u):
    return np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]], dtype=float)


def _line_parts(x):
    """(point a, direction v) of a line from Plücker (v, m): a = v × m / |v|²."""
    v, m = x[:3], x[3:]
    return np.cross(v, m) / (v @ v), v


def _conditions(kind, relation, other_kind, y):
    """Rows A with A·x = 0 for an unknown ``kind`` x in ``relation`` with the built object ``y``."""
    z = np.zeros((3, 3))
    if other_kind == "point":
        p = y[:3] / y[3]
    elif other_kind == "plane":
        n, d = y[:3], y[3]
    else:
        a, u = _line_parts(y)
        n = u  # a line's direction plays the normal's part for orthogonality to planes
    key = (kind, relation, other_kind)
    table = {
        ("point", "on", "plane"): lambda: [np.r_[n, -d]],
        ("point", "on", "line"): lambda: np.hstack([-_cross(u), -np.cross(a, u)[:, None]]),
        ("plane", "on", "point"): lambda: [np.r_[p, -1.0]],
        ("plane", "on", "line"): lambda: [np.r_[a, -1.0], np.r_[u, 0.0]],
        ("plane", "parallel", "plane"): lambda: np.hstack([_cross(n), np.zeros((3, 1))]),
        ("plane", "perpendicular", "plane"): lambda: [np.r_[n, 0.0]],
        ("plane", "parallel", "line"): lambda: [np.r_[u, 0.0]],
        ("plane", "perpendicular", "line"): lambda: np.hstack([_cross(u), np.zeros((3, 1))]),
        ("line", "on", "point"): lambda: np.hstack([-_cross(p), np.eye(3)]),
        ("line", "on", "plane"): lambda: np.vstack(
            [np.hstack([d * np.eye(3), _cross(n)]), np.r_[n, 0, 0, 0]]
        ),
        ("line", "parallel", "line"): lambda: np.hstack([_cross(u), z]),
        ("line", "perpendicular", "line"): lambda: [np.r_[u, 0, 0, 0]],
        ("line", "parallel", "plane"): lambda: [np.r_[n, 0, 0, 0]],
        ("line", "perpendicular", "plane"): lambda: np.hstack([_cross(n), z]),
    }
    if key not in table:
        raise ValueError(f"constraint {relation} between a {kind} and a {other_kind} is not supported")
    return np.atleast_2d(np.asarray(table[key](), dtype=float))


def _klein(x, y):
    """Polar form of the Klein quadric v·m (lines of ℙ³)."""
    return x[:3] @ y[3:] + y[:3] @ x[3:]


def _kernel(rows, size, tol):
    """Orthonormal basis (columns) of the null space of the stacked rows, by numerical rank."""
    if not rows:
        return np.eye(size)
    A = np.vstack(rows)
    A = A / np.maximum(np.linalg.norm(A, axis=1, keepdims=True), 1e-300)
    _, s, vt = np.linalg.svd(A)
    rank = int(np.sum(s > tol * max(s[0], 1.0)))
    return vt[rank:].T


def _proper(kind, K, tol):
    """False when every solution is improper (point/line/plane at infinity)."""
    part = K[3:] if kind == "point" else K[:3]
    return K.shape[1] > 0 and np.linalg.norm(part) > tol


def _dof(kind, K, tol):
    """Generic dimension of the solution set; -1 when it is empty (Bondyfalat 2000, III Thm 14)."""
    k = K.shape[1] - 1
    if k < 0 or not _proper(kind, K, tol):
        return -1
    if kind != "line":
        return k
    gram = np.array([[_klein(K[:, i], K[:, j]) for j in range(k + 1)] for i in range(k + 1)])
    if np.abs(gram).max() <= tol:  # the whole linear space consists of lines
        return k
    return k - 1 if k >= 1 else -1


def _normalise(x):
    return x / np.linalg.norm(x)


def _on_quadric(K, rng, target=None, tries=50):
    """A real point of K on the Klein quadric, closest to ``target`` (or random)."""
    x0 = K @ (K.T @ target) if target is not None else K @ rng.standard_normal(K.shape[1])
    if abs(_klein(x0, x0)) < 1e-14 or K.shape[1] == 1:
        return x0
    best = None
    for _ in range(tries):
        x1 = K @ rng.standard_normal(K.shape[1])
        a, b, c = _klein(x1, x1) / 2, _klein(x0, x1), _klein(x0, x0) / 2
        disc = b * b - 4 * a * c
        if disc < 0 or abs(a) < 1e-14:
            continue
        for t in ((-b + np.sqrt(disc)) / (2 * a), (-b - np.sqrt(disc)) / (2 * a)):
            if best is None or abs(t) * np.linalg.norm(x1) < best[0]:
                best = (abs(t) * np.linalg.norm(x1), x0 + t * x1)
    if best is None:
        raise ValueError("no real line in this family (the quadric has no real point)")
    return best[1]


def _instance(kind, K, rng, target=None):
    """A random (or nearest to ``target``) element of the solution set: the free parameters' values."""
    if kind == "line":
        return _normalise(_on_quadric(K, rng, target))
    x = K @ (K.T @ target) if target is not None else K @ rng.standard_normal(K.shape[1])
    return _normalise(x)


def _same(x, y, tol):
    return abs(abs(_normalise(x) @ _normalise(y)) - 1) < tol


def _contains(K, y, tol):
    y = _normalise(y)
    return np.linalg.norm(y - K @ (K.T @ y)) < np.sqrt(tol)


# --- Algorithm 5 -------------------------------------------------------------------------------------
@dataclass
class Step:
    """One iteration: the object built (or rejected), the other candidates, the state afterwards.

    ``state`` holds ``(name, dof, dimension, #inactive constraints)`` of every unbuilt object, the tuples
    of the thesis's traces; ``event`` is ``"build"``, ``"degenerate"`` (an object would coincide with a
    built one), ``"impossible"`` (an object would have no position) or ``"backtrack"``.
    """

    chosen: str
    candidates: tuple
    state: list
    event: str = "build"
    reason: str = ""

    def __str__(self):
        rest = " {" + ",".join(self.candidates) + "}" if self.candidates else ""
        tuples = " ".join(f"({n},{d},{k},{c})" for n, d, k, c in self.state)
        note = f" [{self.event}: {self.reason}]" if self.event != "build" else ""
        return f"{self.chosen}{rest}: {tuples}{note}"


@dataclass
class OrderResult:
    """Output of :func:`constructive_order`: order, dof at build time, instances, full trace."""

    description: Description
    order: list
    dofs: dict
    instance: dict
    trace: list = field(default_factory=list)
    initial: list = field(default_factory=list)
    success: bool = True

    @property
    def free_parameters(self):
        """Dimension of the generic component: the sum of the dof of each object when built."""
        return sum(self.dofs.values())

    def builds(self):
        """The successful steps (the trace without rejected tries)."""
        return [s for s in self.trace if s.event == "build"]


class _State:
    def __init__(self, description, tol):
        self.d, self.tol = description, tol
        self.built = {}

    def kernel(self, name):
        kind = self.d.objects[name]
        rows = []
        for c in self.d.on(name):
            other = c.other(name)
            if other in self.built:
                rows.extend(_conditions(kind, c.relation, self.d.objects[other], self.built[other]))
        return _kernel(rows, KINDS[kind][1], self.tol)

    def row(self, name):
        kind = self.d.objects[name]
        inactive = sum(1 for c in self.d.on(name) if c.other(name) not in self.built)
        return (name, _dof(kind, self.kernel(name), self.tol), KINDS[kind][0], inactive)

    def table(self):
        return [self.row(n) for n in self.d.objects if n not in self.built]

    def problem(self):
        """Step 4 of Alg. 5: an unbuilt object with no position, or forced onto a built object."""
        for name in self.d.objects:
            if name in self.built:
                continue
            kind, K = self.d.objects[name], self.kernel(name)
            dof = _dof(kind, K, self.tol)
            if dof < 0:
                return "impossible", f"{name} has no position"
            if dof == 0:
                for other, y in self.built.items():
                    if self.d.objects[other] == kind and _contains(K, y, self.tol):
                        return "degenerate", f"{name} = {other}"
        return None


def _ranked(table):
    """Candidate set of Alg. 5: minimal dof, then minimal dimension, then most inactive constraints."""
    low = min(r[1] for r in table)
    rows = [r for r in table if r[1] == low]
    return [r[0] for r in sorted(rows, key=lambda r: (r[2], -r[3]))]


def _ties(table, ranked):
    best = {r[0]: (r[2], -r[3]) for r in table}
    return [n for n in ranked if best[n] == best[ranked[0]]]


@renamed_keywords(seed="rng")
def constructive_order(description, rng=0, approximate=None, tol=1e-9, choose=None, max_steps=10000):
    """Algorithm 5 of Bondyfalat 2000 (III §2.2.1): constructive order by minimal dof, with backtracking.

    Parameters
    ----------
    description : Description
    rng : int or numpy.random.Generator, default 0
        Seed or generator of the random instances (free parameters drawn at random at every construction);
        ``seed=`` is its deprecated alias.
    approximate : dict, optional
        ``name -> linear coordinates`` of an approximate model (§2.2.2: free parameters taken from it
        instead of at random; ``tol`` is then the threshold of the "determinant ≈ 0" test).
    tol : float
        Relative singular-value threshold of the numerical rank.
    choose : callable, optional
        ``choose(tied_names) -> name`` breaks the remaining ties (default: description order).
    max_steps : int
        Bound on the number of tries (the search is depth first).

    Returns
    -------
    OrderResult

    Examples
    --------
    >>> d = Description.parse("point P; plane H1 H2; on P H1; on P H2; perpendicular H1 H2")
    >>> r = constructive_order(d)
    >>> r.order, r.free_parameters     # Bondyfalat 2000, Alg. 5
    (['P', 'H1', 'H2'], 6)
    """
    rng = np.random.default_rng(rng)
    state = _State(description, tol)
    result = OrderResult(description, [], {}, {}, initial=state.table())
    budget = [max_steps]
    result.success = _search(state, result, rng, approximate or {}, choose, budget)
    result.instance = dict(state.built)
    return result


def _search(state, result, rng, approximate, choose, budget):
    table = state.table()
    if not table:
        return True
    ranked = _ranked(table)
    remaining = list(ranked)
    while remaining and budget[0] > 0:
        budget[0] -= 1
        tied = _ties(table, remaining)
        name = choose(tied) if choose and len(tied) > 1 else tied[0]
        remaining.remove(name)
        others = tuple(n for n in state.d.objects if n in remaining)
        kind, K = state.d.objects[name], state.kernel(name)
        dof = _dof(kind, K, state.tol)
        state.built[name] = _instance(kind, K, rng, approximate.get(name))
        trouble = state.problem()
        if trouble:
            result.trace.append(Step(name, others, state.table(), *trouble))
            del state.built[name]
            continue
        result.trace.append(Step(name, others, state.table()))
        result.order.append(name)
        result.dofs[name] = dof
        if _search(state, result, rng, approximate, choose, budget):
            return True
        result.trace.append(Step(name, others, [], "backtrack", f"undo {name}"))
        result.order.pop()
        del result.dofs[name]
        del state.built[name]
    return False


@renamed_keywords(seed="rng")
def build_in_order(description, order, rng=0, tol=1e-9):
    """Build the objects in a forced order; return ``(built names, problem or None)``.

    Shows why Alg. 5 builds minimal-dof objects first (Bondyfalat 2000, III Example 9).

    Examples
    --------
    >>> d = Description.parse('''point P1 P2; line l1 l2 l3 l4; on P1 l1; on P1 l2; on P2 l3; on P2 l4
    ... parallel l1 l3; parallel l2 l4; perpendicular l3 l4''')
    >>> build_in_order(d, ["P1", "l1", "l3", "P2", "l2"])[1]
    ('impossible', 'l4 has no position')
    """
    rng = np.random.default_rng(rng)
    state = _State(description, tol)
    for name in order:
        kind, K = description.objects[name], state.kernel(name)
        state.built[name] = _instance(kind, K, rng)
        trouble = state.problem()
        if trouble:
            return list(state.built), trouble
    return list(state.built), None


# --- reducing set --------------------------------------------------------------------------------------
def chart_symbols(name, kind):
    """Affine chart of an object: point ``(x, y, z)``; plane ``a x + b y + c z + 1 = 0``; line
    ``x = l1 + l3 z, y = l2 + l4 z`` (the coordinates ``name[1..k]`` of the thesis's output)."""
    size = {"point": 3, "line": 4, "plane": 3}[kind]
    return sympy.symbols(f"{name}[1:{size + 1}]")


def _chart_conditions(kind, relation, other_kind, x, y):
    """Polynomials (linear in the unknown ``x``) of a constraint in the affine charts."""

    def line_pts(s):
        return (s[0], s[1], 0), (s[0] + s[2], s[1] + s[3], 1)

    def plane_eval(h, p):
        return h[0] * p[0] + h[1] * p[1] + h[2] * p[2] + 1

    def direction(kind_, s):
        return (s[2], s[3], 1) if kind_ == "line" else tuple(s)

    if relation == "on":
        pair = {kind: x, other_kind: y} if kind != other_kind else None
        if pair is None:
            raise ValueError("incidence between two objects of the same kind")
        if "point" in pair and "line" in pair:
            p, s = pair["point"], pair["line"]
            return [p[0] - s[0] - s[2] * p[2], p[1] - s[1] - s[3] * p[2]]
        if "point" in pair:
            return [plane_eval(pair["plane"], pair["point"])]
        p0, p1 = line_pts(pair["line"])
        return [plane_eval(pair["plane"], p0), plane_eval(pair["plane"], p1) - plane_eval(pair["plane"], p0)]
    u, v = sympy.Matrix(direction(kind, x)), sympy.Matrix(direction(other_kind, y))
    along = (relation == "parallel") == (kind == other_kind)  # parallel directions/normals, else dot = 0
    if along:
        return [e for e in u.cross(v) if e != 0]
    return [u.dot(v)]


def reducing_set(result):
    """Rewriting rules and triangular set of the component found by Alg. 5 (Bondyfalat 2000, III §2.2.1).

    For each object in constructive order, the constraints with earlier objects are written in affine
    charts (:func:`chart_symbols`); they are linear in the object's coordinates, so an independent subset
    (chosen by numerical rank at the built instance) is solved for as many coordinates, the rest are free
    parameters.

    Returns
    -------
    list of dict
        One per object: ``name``, ``polynomials`` (the triangular set members), ``rules``
        (``{coordinate: expression}``) and ``free`` (the free coordinates).

    Examples
    --------
    >>> d = Description.parse("point P; plane H; on P H")
    >>> rs = reducing_set(constructive_order(d))
    >>> [(r["name"], len(r["free"])) for r in rs], rs[1]["polynomials"]
    ([('P', 3), ('H', 2)], [H[1]*P[1] + H[2]*P[2] + H[3]*P[3] + 1])
    """
    d = result.description
    charts = {n: chart_symbols(n, k) for n, k in d.objects.items()}
    values = {}
    for n, x in result.instance.items():
        values.update(zip(charts[n], _chart_values(d.objects[n], x), strict=True))
    values = {str(s): float(v) for s, v in values.items()}  # the instance, for the numerical Jacobian
    out, done = [], set()
    for name in result.order:
        kind, x = d.objects[name], charts[name]
        polys = []
        for c in d.on(name):
            other = c.other(name)
            if other in done:
                polys += _chart_conditions(kind, c.relation, d.objects[other], x, charts[other])
        out.append(_solve_object(name, x, polys, values))
        done.add(name)
    return out


def _chart_values(kind, x):
    if kind == "point":
        return x[:3] / x[3]
    if kind == "plane":
        return x[:3] / -x[3]
    a, v = _line_parts(x)
    a0 = a - v * a[2] / v[2]  # the point with z = 0
    return np.array([a0[0], a0[1], v[0] / v[2], v[1] / v[2]])


def _solve_object(name, x, polys, values):
    """Pick independent constraints and pivot coordinates by the numerical Jacobian; solve linearly.

    The constraints are linear in the object's coordinates `x` (Condition 1): on the exact engine, the
    Jacobian rows are their coefficients evaluated at the built instance, and the pivots are solved by
    Cramer's rule (fraction-free determinants, one gcd-simplified quotient per pivot).
    """
    others = sorted(set().union(*(p.free_symbols for p in polys)) - set(x), key=str) if polys else []
    R = PolyRing(list(x) + others, "QQ")
    engine = R.from_sympy_list(polys)
    if any(p.degree(s) > 1 for p in engine for s in x):
        raise ValueError(f"{name}: a constraint is not linear in the coordinates of {name}")
    chosen, rows, originals = [], [], []
    for p, original in zip(engine, polys, strict=True):
        row = [_float_at(p.coefficient(s, 1), values) for s in x]
        if np.linalg.matrix_rank(np.array(rows + [row]), tol=1e-8) > len(rows):
            chosen.append(p)
            rows.append(row)
            originals.append(original)
    pivots = []
    if rows:
        _, _, perm = _pivoting(np.array(rows))
        pivots = [x[i] for i in perm[: len(rows)]]
    rules = _cramer(R, chosen, pivots)
    return {"name": name, "polynomials": originals, "rules": rules, "free": [s for s in x if s not in pivots]}


def _float_at(p, at):
    """Float value of an engine polynomial at ``{name: float}``."""
    names = p.ring.names
    total = 0.0
    for mono, c in p.raw.terms():
        t = float(c)
        for n, e in zip(names, mono, strict=True):
            if e:
                t *= at[n] ** int(e)
        total += t
    return total


def _cramer(R, equations, pivots):
    """``{pivot: SymPy rational function}`` solving the linear equations (engine elements) for `pivots`."""
    if not pivots:
        return {}
    A = [[p.coefficient(v, 1) for v in pivots] for p in equations]
    b = [-p.compose({v: R.zero for v in pivots}) for p in equations]
    det = _bareiss(A)
    if det.is_zero():
        return {}
    field = FracField(R)
    rules = {}
    for j, v in enumerate(pivots):
        Aj = [row[:j] + [bi] + row[j + 1 :] for row, bi in zip(A, b, strict=True)]
        rules[v] = field.new(_bareiss(Aj), det).to_sympy()
    return rules


def _bareiss(M):
    """Determinant of a square matrix of polynomials by fraction-free elimination (exact divisions)."""
    M = [list(row) for row in M]
    n, sign, prev = len(M), 1, None
    for k in range(n - 1):
        if M[k][k].is_zero():
            swap = next((i for i in range(k + 1, n) if not M[i][k].is_zero()), None)
            if swap is None:
                return M[k][k]
            M[k], M[swap], sign = M[swap], M[k], -sign
        for i in range(k + 1, n):
            for j in range(k + 1, n):
                num = M[i][j] * M[k][k] - M[i][k] * M[k][j]
                M[i][j] = num if prev is None else num.exquo(prev)
        prev = M[k][k]
    return M[n - 1][n - 1] * sign


def _pivoting(A):
    """Column order of a QR with column pivoting (largest pivots first)."""
    from scipy.linalg import qr

    return qr(A, pivoting=True)
