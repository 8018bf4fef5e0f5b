"""Bondyfalat 2000, Part II ch. 5 §5.1.1, Table 5.1: the scene files of the calibration target ("mire").

The three photograph files, the map file and ``Geom.data`` are stored as printed (``data/``), elisions
included. They are read by our own grammar (:mod:`symnum.vision.scene_files`), which accepts and lists
the printed artefacts (the map file's header ``mire.3.data``, ``0`` for the record type ``O``, the id 700
twice, elided lines), and whose strict mode rejects them. Every printed record agrees with the complete
description implied by Table 5.1 [REC], and the files round-trip exactly through the writer.
"""

import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from symnum.reproduce import item
from symnum.vision import scene_files as sf

DATA = Path(__file__).resolve().parent / "data"
PHOTOS = [DATA / f"mire.{k}.data" for k in (1, 2, 3)]
FILES = [*PHOTOS, DATA / "mire.map.data", DATA / "Geom.data"]


def _rejected_by_strict(path):
    reader = sf.read_geometry if path.name == "Geom.data" else sf.read_points
    try:
        reader(path, strict=True)
    except sf.SceneFileError:
        return True
    return False


def _round_trip(scene):
    """Printed files: written with their elision marks, read back tolerantly; the complete one strictly."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        same = []
        for k, points in enumerate([*scene.photos, scene.map]):
            again = sf.read_points(sf.write_points(tmp / f"{k}.data", points))
            same.append(np.array_equal(again.ids, points.ids) and np.array_equal(again.xy, points.xy))
        for geometry, strict in ((scene.geometry, False), (sf.mire_geometry(), True)):
            again = sf.read_geometry(sf.write_geometry(tmp / "Geom.data", geometry), strict=strict)
            same.append(
                [str(r) for r in again.records.values()] == [str(r) for r in geometry.records.values()]
            )
    return all(same)


@item(
    "bondyfalat2000:table-5.1",
    kind="exact",
    title="Table 5.1: scene files parse, artefacts listed, round trip",
)
def compute(ctx):
    scene = sf.read_scene(DATA / "Geom.data", PHOTOS, DATA / "mire.map.data")
    warnings = "\n".join(scene.warnings)
    full = sf.mire_geometry()
    printed_agree = all(
        (full[r.id].kind, full[r.id].args) == (r.kind, r.args) for r in scene.geometry.records.values()
    )
    rows = [[r.id, r.kind, " ".join(map(str, r.args)), r.line] for r in scene.geometry.records.values()]
    ctx.write_table(pd.DataFrame(rows, columns=["id", "type", "arguments", "line"]))
    return {
        "photo1_point1": scene.photos[0].point(1),
        "photo2_point128": scene.photos[1].point(128),
        "photo3_point5": scene.photos[2].point(5),
        "map_point122": scene.map.point(122),
        "map_segment215": scene.map.point(215),
        "record_200": str(scene.geometry[200]),
        "record_663": str(scene.geometry[663]),
        "record_807": str(scene.geometry[807]),
        "map_header": scene.map.header,
        "zero_read_as_O": warnings.count("record type '0' read as 'O'"),
        "duplicate_700_skipped": "id 700 already defined" in warnings,
        "strict_rejects_every_printed_file": all(_rejected_by_strict(p) for p in FILES),
        "printed_records_in_complete_description": bool(printed_agree),
        "complete_description_records": len(full),
        "round_trip_exact": _round_trip(scene),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-5.1"]))
