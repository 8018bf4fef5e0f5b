"""Scene files of Bondyfalat 2000, II §5.1.1 (Table 5.1): the printed files, artefacts, errors, round trip."""

from pathlib import Path

import numpy as np
import pytest

from symnum.vision import scene_files as sf

DATA = Path(__file__).resolve().parents[2] / "papers" / "bondyfalat2000" / "data"
PHOTOS = [DATA / f"mire.{k}.data" for k in (1, 2, 3)]


def test_printed_files_parse_with_their_artefacts_listed():
    scene = sf.read_scene(DATA / "Geom.data", PHOTOS, DATA / "mire.map.data")
    assert [len(p) for p in scene.photos] == [8, 8, 8]
    assert scene.photos[0].point(1).tolist() == [139.222, 32.194]  # spec §3.1, mire.1.data line 1
    assert scene.photos[2].point(128).tolist() == [388.775, 396.871]
    assert scene.map.point(215).tolist() == [285.0, 284.5]
    g = scene.geometry
    assert g.counts() == {"V": 3, "S": 3, "H": 2, "o": 3, "p": 2, "O": 3}
    assert str(g[663]) == "663 o 401 215 315" and str(g[807]) == "807 O 307 315"
    text = "\n".join(scene.warnings)
    assert "duplicate of line 20" in text  # the id 700 printed twice
    assert text.count("record type '0' read as 'O'") == 3
    assert "header names 'mire.3.data'" in text  # the map file's mislabelled header
    # references into the elided ranges (202..214, points 6..125) are listed, not silently accepted
    assert (400, 202) in scene.unresolved and (200, 17) in scene.unresolved


def test_printed_records_agree_with_the_complete_mire_description():
    full = sf.mire_geometry()
    printed = sf.read_geometry(DATA / "Geom.data")
    for r in printed.records.values():
        assert (full[r.id].kind, full[r.id].args) == (r.kind, r.args)
    assert full.counts() == {"V": 16, "S": 16, "H": 2, "o": 128, "p": 14, "O": 8}


@pytest.mark.parametrize(
    "name, message",
    [
        ("Geom.data", "elided lines"),
        ("mire.1.data", "elided lines"),
        ("mire.map.data", "header names 'mire.3.data'"),
    ],
)
def test_strict_mode_rejects_each_printed_file(name, message):
    reader = sf.read_geometry if name.startswith("Geom") else sf.read_points
    with pytest.raises(sf.SceneFileError, match=message):
        reader(DATA / name, strict=True)


def test_strict_mode_rejects_zero_for_o_and_the_repeated_700():
    with pytest.raises(sf.SceneFileError, match=r"g:3: record '800 0 300 301': unknown record type '0'"):
        sf.parse_geometry("300 S 1 2\n301 S 3 4\n800 0 300 301", "g", strict=True)
    text = "300 S 1\n301 S 2\n400 H 200\n200 V 1\n700 p 400 300 301\n700 p 400 300 301"
    with pytest.raises(sf.SceneFileError, match=r"g:6: .*id 700 already defined on line 5"):
        sf.parse_geometry(text, "g", strict=True)
    assert len(sf.parse_geometry(text, "g").of_kind("p")) == 1


def test_duplicate_id_with_other_content_is_an_error_even_when_tolerant():
    with pytest.raises(sf.SceneFileError, match=r"a.data:2: record '1 3 4': id 1 .* different content"):
        sf.parse_points("1 2 3\n1 3 4", "a.data")


def test_non_numeric_field_and_bad_shapes_name_file_line_record():
    with pytest.raises(sf.SceneFileError, match=r"a.data:2: record '2 1,5 3': x '1,5' is not a number"):
        sf.parse_points("1 2 3\n2 1,5 3", "a.data")
    with pytest.raises(sf.SceneFileError, match=r"a.data:1: record '1 2': expected 3 fields"):
        sf.parse_points("1 2", "a.data")
    with pytest.raises(sf.SceneFileError, match=r"g:1: record '200 V 1 x': argument 2 'x' is not"):
        sf.parse_geometry("200 V 1 x", "g")
    with pytest.raises(sf.SceneFileError, match=r"g:1: record '500 o 400 200': a o record takes 3"):
        sf.parse_geometry("500 o 400 200", "g")
    with pytest.raises(sf.SceneFileError, match=r"unknown record type 'Q'"):
        sf.parse_geometry("500 Q 400 200", "g")


def test_reference_errors():
    with pytest.raises(sf.SceneFileError, match=r"g:2: record '400 H 200 201': argument 2 \(201\) is not"):
        sf.parse_geometry("200 V 1 2\n400 H 200 201", "g")
    with pytest.raises(sf.SceneFileError, match=r"argument 2 \(300\) is a S record, expected V"):
        sf.parse_geometry("200 V 1\n300 S 1 2\n400 H 200\n500 o 400 300 300", "g")
    with pytest.raises(sf.SceneFileError, match=r"segment 201 is not in plane 400"):
        sf.parse_geometry("200 V 1\n201 V 2\n300 S 1 2\n400 H 200\n500 o 400 201 300", "g")


def test_missing_point_names_the_geometry_record(tmp_path):
    (tmp_path / "g.data").write_text("200 V 1 2 3\n")
    (tmp_path / "a.data").write_text("1 0 0\n2 1 1\n")
    with pytest.raises(
        sf.SceneFileError, match=r"g.data:1: record '200 V 1 2 3': point 3 is in no photograph"
    ):
        sf.read_scene(tmp_path / "g.data", [tmp_path / "a.data"])
    (tmp_path / "m.data").write_text("7 1 1\n")
    (tmp_path / "a.data").write_text("1 0 0\n2 1 1\n3 2 2\n")
    with pytest.raises(sf.SceneFileError, match=r"m.data:1: record '7': object 7 is neither"):
        sf.read_scene(tmp_path / "g.data", [tmp_path / "a.data"], tmp_path / "m.data")


def test_python_code_is_rejected_never_run(tmp_path):
    marker = tmp_path / "ran"
    code = f"import pathlib\npathlib.Path({str(marker)!r}).write_text('x')\n"
    (tmp_path / "evil.data").write_text(code)
    for reader in (sf.read_points, sf.read_map, sf.read_geometry):
        with pytest.raises(sf.SceneFileError, match=r"evil.data:1: record 'import pathlib'"):
            reader(tmp_path / "evil.data")
    assert not marker.exists()


def test_round_trip_is_exact_and_strict(tmp_path):
    scene = sf.read_scene(DATA / "Geom.data", PHOTOS, DATA / "mire.map.data")
    for k, photo in enumerate(scene.photos):
        again = sf.read_points(sf.write_points(tmp_path / f"p{k}.data", photo))  # keeps the "⋮" mark
        assert np.array_equal(again.ids, photo.ids) and np.array_equal(again.xy, photo.xy)
        assert again.elided == photo.elided == [(5, 126)]
    plan = sf.read_map(sf.write_points(tmp_path / "map.data", scene.map))
    assert plan.as_dict() == scene.map.as_dict()
    geom = sf.read_geometry(sf.write_geometry(tmp_path / "printed.data", scene.geometry))
    assert [str(r) for r in geom.records.values()] == [str(r) for r in scene.geometry.records.values()]
    full = sf.mire_geometry()
    again = sf.read_geometry(sf.write_geometry(tmp_path / "Geom.data", full), strict=True)
    assert [(r.id, r.kind, r.args) for r in again.records.values()] == [
        (r.id, r.kind, r.args) for r in full.records.values()
    ]
    noisy = sf.PointFile("x", np.array([3]), np.array([[0.1 + 0.2, 1 / 3]]), np.array([1]))
    assert sf.read_points(sf.write_points(tmp_path / "x.data", noisy)).xy.tolist() == [[0.1 + 0.2, 1 / 3]]


def test_observations_gather_pixels_by_id():
    scene = sf.read_scene(DATA / "Geom.data", PHOTOS, DATA / "mire.map.data")
    obs = scene.observations([1, 128, 64])
    assert obs.shape == (3, 3, 2) and obs[1, 0].tolist() == [98.323, 122.015] and np.isnan(obs[:, 2]).all()
