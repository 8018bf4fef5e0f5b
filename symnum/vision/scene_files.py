"""Scene files of Bondyfalat 2000, II §5.1.1 (Table 5.1): photographs, the map, the geometry.

Three plain-text formats, read by our own line grammar (nothing is ever evaluated):

* a **point file** per photograph (``mire.1.data``): one line ``n x y`` per 3-D object ``n`` seen in the
  photograph, ``x, y`` its pixel coordinates;
* the **map file**: lines ``n X Z`` (map coordinates of a point or of a vertical segment ``n``);
* the **geometry file** ``Geom.data`` (Table 5.1): records ``id TYPE args...`` with TYPE one of

  ====  ===============================================  ==================================
  V     vertical segment                                 its point ids
  S     horizontal segment                               its point ids
  H     vertical plane (a segment of the map)            its vertical-segment ids
  o     orthogonality in a vertical plane                plane, vertical segment, segment
  p     parallelism in a vertical plane                  plane, two segments
  O     orthogonality in a horizontal plane              two segments
  P     parallelism in a horizontal plane                two segments
  ====  ===============================================  ==================================

The thesis prints the files with artefacts (spec part 2-3 §3.1, §12): a header line naming the file
(the map's header reads ``mire.3.data``), elided lines (``⋮``, ``:``), the digit ``0`` for the record type
``O`` and the id 700 twice. The default reader accepts them and lists each in ``warnings``;
``strict=True`` rejects them. Every error (:class:`SceneFileError`) names the file, the line and the
record.

Examples
--------
>>> g = parse_geometry('''200 V 1 9 17
... 201 V 2 10 18
... 300 S 1 2
... 400 H 200 201
... 500 o 400 200 300''', "Geom.data")
>>> g[500].kind, g[500].args
('o', (400, 200, 300))
>>> p = parse_points("1 139.222 32.194\\n2 157.544 31.219", "mire.1.data")
>>> p.ids.tolist(), p.xy[0].tolist()
([1, 2], [139.222, 32.194])
"""

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from symnum._io import atomic_write
from symnum.errors import InputError

__all__ = [
    "RECORD_TYPES",
    "SceneFileError",
    "PointFile",
    "Record",
    "Geometry",
    "Scene",
    "parse_points",
    "parse_geometry",
    "read_points",
    "read_map",
    "read_geometry",
    "read_scene",
    "write_points",
    "write_geometry",
    "format_points",
    "format_geometry",
    "mire_geometry",
]

# Argument kinds of each record type: a tuple of allowed kinds per position, or (kinds, "*") for a list.
_LINE = ("V", "S")
RECORD_TYPES = {
    "V": (("point",), "*"),
    "S": (("point",), "*"),
    "H": (("V",), "*"),
    "o": (("H",), ("V",), _LINE),
    "p": (("H",), _LINE, _LINE),
    "O": (_LINE, _LINE),
    "P": (_LINE, _LINE),
}
_INT = re.compile(r"[0-9]+")
_NUMBER = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?")
_ELISION = re.compile(r"[\s⋮:.…]+")
_HEADER = re.compile(r"[A-Za-z0-9_\-]+(\.[A-Za-z0-9_\-]+)*\.data")


class SceneFileError(InputError):
    """A syntax or reference error in a scene file; the message names the file, the line and the record."""

    def __init__(self, file, line, record, message):
        self.file, self.line, self.record = file, line, record
        where = f"{file}:{line}" if line else f"{file}"
        text = f" record {record!r}:" if record else ""
        super().__init__(f"{where}:{text} {message}")


@dataclass
class PointFile:
    """A photograph's (or the map's) points: ``ids`` (n,), coordinates ``xy`` (n, 2), source ``lines`` (n,).

    ``elided`` holds the ``(previous id, next id)`` around every elision mark of a printed file;
    ``warnings`` the artefacts accepted by the tolerant reader.
    """

    name: str
    ids: np.ndarray
    xy: np.ndarray
    lines: np.ndarray
    header: str = None
    elided: list = field(default_factory=list)
    warnings: list = field(default_factory=list)

    def __len__(self):
        return len(self.ids)

    def __contains__(self, n):
        return bool(np.any(self.ids == n))

    def point(self, n):
        """Coordinates of object ``n``; KeyError naming the file if it is not in it."""
        hit = np.flatnonzero(self.ids == n)
        if not hit.size:
            raise KeyError(f"{self.name}: no object {n}")
        return self.xy[hit[0]]

    def as_dict(self):
        return {int(n): tuple(map(float, v)) for n, v in zip(self.ids, self.xy, strict=True)}


@dataclass(frozen=True)
class Record:
    """One record ``id kind args...`` of a geometry file, with its source line."""

    id: int
    kind: str
    args: tuple
    line: int = 0

    def __str__(self):
        return " ".join([str(self.id), self.kind, *map(str, self.args)])


@dataclass
class Geometry:
    """The records of a geometry file by id (file order), with the accepted artefacts in ``warnings``."""

    name: str
    records: dict
    header: str = None
    elided: list = field(default_factory=list)
    warnings: list = field(default_factory=list)
    unresolved: list = field(default_factory=list)

    def __getitem__(self, n):
        return self.records[n]

    def __contains__(self, n):
        return n in self.records

    def __len__(self):
        return len(self.records)

    def of_kind(self, kind):
        """The records of one type, in file order."""
        return [r for r in self.records.values() if r.kind == kind]

    def counts(self):
        """Number of records of each type present."""
        out = {}
        for r in self.records.values():
            out[r.kind] = out.get(r.kind, 0) + 1
        return out


# --- the line grammar ----------------------------------------------------------------------------------
def _lines(text):
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if line:
            yield number, line, raw.strip()


def _preamble(name, number, line, state, strict, expect_header):
    """Header lines and elision marks (printed artefacts); True when the line was one of them."""
    if _ELISION.fullmatch(line) and not _INT.search(line):
        if strict:
            raise SceneFileError(name, number, line, "elided lines ('⋮', ':') are not data (strict mode)")
        state["elided"].append(state["last"])
        state["warnings"].append(f"{name}:{number}: elided lines skipped")
        return True
    if state["first"] and _HEADER.fullmatch(line.split()[0]) and len(line.split()) == 1:
        state["header"] = line
        own = Path(name).name
        if line != own and name != "<text>":
            message = f"header names {line!r} but the file is {own!r}"
            if expect_header == "map":
                message += " (the map file's printed header is a copy error, spec §3.1)"
            if strict:
                raise SceneFileError(name, number, line, message + " (strict mode)")
            state["warnings"].append(f"{name}:{number}: {message}")
        return True
    return False


def _int(name, number, record, token, what):
    if not _INT.fullmatch(token):
        raise SceneFileError(name, number, record, f"{what} {token!r} is not a non-negative integer")
    return int(token)


def _float(name, number, record, token, what):
    if not _NUMBER.fullmatch(token):
        raise SceneFileError(name, number, record, f"{what} {token!r} is not a number")
    return float(token)


def _duplicate(name, number, record, previous, same, strict, state):
    """Same id twice: identical content is a printed artefact (id 700 of Table 5.1), otherwise an error."""
    text = f"id {record.split()[0]} already defined on line {previous}"
    if strict or not same:
        raise SceneFileError(name, number, record, text + ("" if same else " with different content"))
    state["warnings"].append(f"{name}:{number}: duplicate of line {previous} skipped ({text})")


def parse_points(text, name="<text>", strict=False, kind="photo"):
    """Read a point file (``n x y`` per line) from text; ``kind="map"`` for the map (``n X Z``).

    Parameters
    ----------
    text : str
    name : str
        File name used in messages (and compared with a printed header line).
    strict : bool
        Reject the printed artefacts (header naming another file, elision marks, duplicate lines).
    kind : {"photo", "map"}

    Returns
    -------
    PointFile

    Raises
    ------
    SceneFileError
        For a line that is not three fields ``integer number number`` or an id defined twice.

    Examples
    --------
    >>> parse_points("1 2 x", "a.data")
    Traceback (most recent call last):
    ...
    symnum.vision.scene_files.SceneFileError: a.data:1: record '1 2 x': y 'x' is not a number
    """
    state = {"first": True, "header": None, "elided": [], "warnings": [], "last": None}
    ids, xy, lines, seen = [], [], [], {}
    axes = ("X", "Z") if kind == "map" else ("x", "y")
    for number, line, raw in _lines(text):
        if _preamble(name, number, line, state, strict, kind):
            state["first"] = False
            continue
        state["first"] = False
        fields = line.split()
        if len(fields) != 3:
            raise SceneFileError(
                name, number, raw, f"expected 3 fields 'n {axes[0]} {axes[1]}', got {len(fields)}"
            )
        n = _int(name, number, raw, fields[0], "id")
        values = [_float(name, number, raw, f, a) for f, a in zip(fields[1:], axes, strict=True)]
        if n in seen:
            same = xy[seen[n]] == values
            _duplicate(name, number, raw, lines[seen[n]], same, strict, state)
            continue
        seen[n] = len(ids)
        ids.append(n)
        xy.append(values)
        lines.append(number)
        state["last"] = n
    state["elided"] = _gaps(state["elided"], ids)
    return PointFile(
        name,
        np.array(ids, dtype=int),
        np.array(xy, dtype=float).reshape(-1, 2),
        np.array(lines, dtype=int),
        state["header"],
        state["elided"],
        state["warnings"],
    )


def _gaps(marks, ids):
    """(previous id, next id) around each elision mark (marks hold the id read just before)."""
    out = []
    for before in marks:
        k = ids.index(before) if before in ids else -1
        after = ids[k + 1] if k + 1 < len(ids) else None
        out.append((before, after))
    return out


def parse_geometry(text, name="<text>", strict=False):
    """Read a geometry file (Table 5.1 records ``id TYPE args...``) from text.

    References between records are checked: an argument must be the id of a record of an allowed type
    (``RECORD_TYPES``), and in an ``o`` record the vertical segment must belong to the plane. In a printed
    (elided) file, a missing id inside an elided range is listed in ``unresolved`` instead of failing.

    Parameters
    ----------
    text : str
    name : str
    strict : bool
        Reject the printed artefacts: header, elision marks, ``0`` for ``O``, a repeated record.

    Returns
    -------
    Geometry

    Examples
    --------
    >>> parse_geometry("200 V 1 2\\n500 o 4 200 200", "g")
    Traceback (most recent call last):
    ...
    symnum.vision.scene_files.SceneFileError: g:2: record '500 o 4 200 200': argument 1 (4) is not defined
    >>> g = parse_geometry("300 S 1 2\\n301 S 3 4\\n800 0 300 301", "g.data")
    >>> g[800].kind, g.warnings
    ('O', ["g.data:3: record type '0' read as 'O' (printed artefact, spec §3.1)"])
    """
    state = {"first": True, "header": None, "elided": [], "warnings": [], "last": None}
    records = {}
    for number, line, raw in _lines(text):
        if _preamble(name, number, line, state, strict, "geometry"):
            state["first"] = False
            continue
        state["first"] = False
        record = _record(name, number, line, raw, strict, state)
        if record.id in records:
            old = records[record.id]
            same = (old.kind, old.args) == (record.kind, record.args)
            _duplicate(name, number, raw, old.line, same, strict, state)
            continue
        records[record.id] = record
        state["last"] = record.id
    geometry = Geometry(
        name, records, state["header"], _gaps(state["elided"], list(records)), state["warnings"]
    )
    _check_references(geometry)
    return geometry


def _record(name, number, line, raw, strict, state):
    fields = line.split()
    if len(fields) < 2:
        raise SceneFileError(name, number, raw, "expected 'id TYPE arguments...'")
    n = _int(name, number, raw, fields[0], "id")
    kind = fields[1]
    if kind == "0":  # printed artefact: the digit zero for the letter O (spec §3.1, §12)
        if strict:
            raise SceneFileError(name, number, raw, "unknown record type '0' (did you mean 'O'?)")
        state["warnings"].append(
            f"{name}:{number}: record type '0' read as 'O' (printed artefact, spec §3.1)"
        )
        kind = "O"
    if kind not in RECORD_TYPES:
        known = ", ".join(RECORD_TYPES)
        raise SceneFileError(name, number, raw, f"unknown record type {kind!r} (known: {known})")
    args = tuple(_int(name, number, raw, f, f"argument {k}") for k, f in enumerate(fields[2:], 1))
    spec = RECORD_TYPES[kind]
    if spec[-1] == "*":
        if not args:
            raise SceneFileError(name, number, raw, f"a {kind} record needs at least one argument")
    elif len(args) != len(spec):
        raise SceneFileError(
            name, number, raw, f"a {kind} record takes {len(spec)} arguments, got {len(args)}"
        )
    return Record(n, kind, args, number)


def _elided(geometry, n):
    return any(a is not None and b is not None and a < n < b for a, b in geometry.elided)


def _check_references(geometry):
    for record in geometry.records.values():
        spec = RECORD_TYPES[record.kind]
        kinds = [spec[0]] * len(record.args) if spec[-1] == "*" else list(spec)
        for k, (arg, allowed) in enumerate(zip(record.args, kinds, strict=True), 1):
            if allowed == ("point",):
                continue  # points live in the photograph and map files: checked by read_scene
            target = geometry.records.get(arg)
            if target is None:
                if _elided(geometry, arg):
                    geometry.unresolved.append((record.id, arg))
                    continue
                raise SceneFileError(
                    geometry.name, record.line, str(record), f"argument {k} ({arg}) is not defined"
                )
            if target.kind not in allowed:
                raise SceneFileError(
                    geometry.name,
                    record.line,
                    str(record),
                    f"argument {k} ({arg}) is a {target.kind} record, expected {' or '.join(allowed)}",
                )
        if record.kind == "o" and record.args[0] in geometry:
            plane, vertical = geometry[record.args[0]], record.args[1]
            if vertical not in plane.args and not _elided(geometry, vertical):
                raise SceneFileError(
                    geometry.name, record.line, str(record), f"segment {vertical} is not in plane {plane.id}"
                )


# --- files --------------------------------------------------------------------------------------------
def _read(path):
    path = Path(path)
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise SceneFileError(str(path), 0, "", f"not a UTF-8 text file ({exc.reason})") from None


def read_points(path, strict=False):
    """Read a photograph's point file (``n x y`` lines); see :func:`parse_points`."""
    return parse_points(_read(path), str(path), strict=strict)


def read_map(path, strict=False):
    """Read the map file (``n X Z`` lines); see :func:`parse_points`."""
    return parse_points(_read(path), str(path), strict=strict, kind="map")


def read_geometry(path, strict=False):
    """Read a geometry file (Table 5.1); see :func:`parse_geometry`."""
    return parse_geometry(_read(path), str(path), strict=strict)


@dataclass
class Scene:
    """Photographs, map and geometry of one scene, cross-checked (Bondyfalat 2000, II §5.1.1)."""

    photos: list
    map: PointFile
    geometry: Geometry
    unresolved: list = field(default_factory=list)

    @property
    def warnings(self):
        files = [*self.photos, self.map, self.geometry]
        return [w for f in files if f is not None for w in f.warnings]

    def observations(self, ids):
        """Pixels of objects ``ids`` in every photograph: ``(n_photos, len(ids), 2)``, NaN where unseen."""
        ids = np.asarray(ids)
        out = np.full((len(self.photos), len(ids), 2), np.nan)
        for k, photo in enumerate(self.photos):
            index = {int(n): i for i, n in enumerate(photo.ids)}
            for j, n in enumerate(ids):
                if int(n) in index:
                    out[k, j] = photo.xy[index[int(n)]]
        return out


def _in_gap(files, n):
    return any(a is not None and b is not None and a < n < b for f in files for a, b in f.elided)


def read_scene(geometry, photos, map=None, strict=False):
    """Read a scene's files and check the references between them.

    Every point of a ``V`` or ``S`` record must be seen in some photograph (or the map); every object of
    the map must be a point of a photograph or a ``V`` record. References into an elided range of a printed
    file are listed in ``Scene.unresolved``.

    Parameters
    ----------
    geometry : path
    photos : list of path
    map : path, optional
    strict : bool

    Returns
    -------
    Scene
    """
    geom = read_geometry(geometry, strict=strict)
    shots = [read_points(p, strict=strict) for p in photos]
    plan = read_map(map, strict=strict) if map is not None else None
    files = shots + ([plan] if plan is not None else [])
    seen = {int(n) for f in shots for n in f.ids}
    known = seen | ({int(n) for n in plan.ids} if plan is not None else set())
    scene = Scene(shots, plan, geom, list(geom.unresolved))
    for record in geom.records.values():
        if record.kind not in ("V", "S"):
            continue
        for n in record.args:
            if n in known:
                continue
            if _in_gap(files, n):
                scene.unresolved.append((record.id, n))
                continue
            raise SceneFileError(
                geom.name, record.line, str(record), f"point {n} is in no photograph or map file"
            )
    for n, line in zip(
        plan.ids if plan is not None else [], plan.lines if plan is not None else [], strict=True
    ):
        n = int(n)
        if (n in geom and geom[n].kind == "V") or n in seen:
            continue
        if _elided(geom, n) or _in_gap(shots, n):
            scene.unresolved.append((None, n))
            continue
        raise SceneFileError(
            plan.name, int(line), str(n), f"object {n} is neither a photographed point nor a V record"
        )
    return scene


# --- writing ------------------------------------------------------------------------------------------
def format_points(points):
    """Text of a point file (``repr`` floats: reading it back is exact).

    The strict format, except that the elision marks of a printed file (``points.elided``) are kept as
    ``⋮`` lines, so that a printed file round-trips (tolerant reading).
    """
    gaps = {a for a, b in points.elided}
    out = []
    for n, (x, y) in zip(points.ids, points.xy, strict=True):
        out.append(f"{int(n)} {float(x)!r} {float(y)!r}")
        if int(n) in gaps:
            out.append("⋮")
    return "".join(line + "\n" for line in out)


def format_geometry(geometry):
    """Text of a geometry file, a blank line between blocks of one type (elision marks kept as ``⋮``)."""
    gaps = {a for a, b in geometry.elided}
    out, previous = [], None
    for record in geometry.records.values():
        if previous is not None and record.kind != previous:
            out.append("")
        out.append(str(record))
        if record.id in gaps:
            out.append("⋮")
        previous = record.kind
    return "\n".join(out) + "\n"


def write_points(path, points):
    """Write a point (or map) file atomically in the strict format; returns the path."""
    return atomic_write(path, format_points(points))


def write_geometry(path, geometry):
    """Write a geometry file atomically in the strict format; returns the path."""
    return atomic_write(path, format_geometry(geometry))


def mire_geometry(n=8):
    """The complete ``Geom.data`` of the two-face n×n calibration target, as Table 5.1 implies [REC].

    Points ``1 + n r + c`` (face 1) and ``n² + 1 + n r + c`` (face 2); vertical segments ``200 + c`` (face 1),
    ``200 + n + c`` (face 2); horizontal segments ``300 + r``, ``300 + n + r``; planes 400, 401; ``o``
    records 500.. (face 1) and 600.. (face 2), every column ⊥ every row; ``p`` records 700.. (row 0 ∥
    every other row of its face); ``O`` records 800.. (rows of equal height on the two faces). Spec
    part 2-3 §3.1 [REC] (its id 701 for the printed second 700).

    Examples
    --------
    >>> g = mire_geometry()
    >>> len(g), str(g[663]), str(g[701]), str(g[807])
    (184, '663 o 401 215 315', '701 p 400 300 302', '807 O 307 315')
    """
    records = {}

    def add(i, kind, *args):
        records[i] = Record(i, kind, tuple(args))

    for face in range(2):
        for c in range(n):
            add(200 + face * n + c, "V", *(face * n * n + 1 + n * r + c for r in range(n)))
    for face in range(2):
        for r in range(n):
            add(300 + face * n + r, "S", *(face * n * n + 1 + n * r + c for c in range(n)))
    add(400, "H", *range(200, 200 + n))
    add(401, "H", *range(200 + n, 200 + 2 * n))
    for face in range(2):
        for c in range(n):
            for r in range(n):
                add(500 + 100 * face + n * c + r, "o", 400 + face, 200 + face * n + c, 300 + face * n + r)
    k = 700
    for face in range(2):
        for r in range(1, n):
            add(k, "p", 400 + face, 300 + face * n, 300 + face * n + r)
            k += 1
    for r in range(n):
        add(800 + r, "O", 300 + r, 300 + n + r)
    geometry = Geometry("Geom.data", dict(sorted(records.items())))
    _check_references(geometry)
    return geometry
