"""`igl worlds`, `igl world show` and the map behind it, as a person uses them."""

from __future__ import annotations

import struct
import subprocess
import sys
from pathlib import Path

import pytest

from dialogue.cli import main
from sim.map import draw_map, landmark_table
from sim.planner import plan_to
from sim.world import load_world

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def igl(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE
    assert data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def test_landmark_table_has_every_nameable_thing() -> None:
    office = load_world("office")
    rows = landmark_table(office)
    assert [r["name"] for r in rows] == office.landmark_names()
    by_name = {r["name"]: r for r in rows}
    assert by_name["barista"] == {"name": "barista", "kind": "body", "shape": "cylinder", "colour": "green",
                                  "position": (1.5, 8.5), "aliases": ["the barista", "the person in the kitchen"]}
    assert by_name["kitchen"]["kind"] == "place" and by_name["kitchen"]["position"] == (2.75, 8.25)
    assert by_name["kitchen door"]["kind"] == "doorway" and by_name["kitchen door"]["position"] == (4.0, 6.5)
    assert "the kitchen doorway" in by_name["kitchen door"]["aliases"]
    assert by_name["charging dock"]["kind"] == "marker"


def test_draw_map_writes_a_png_with_a_path(tmp_path: Path) -> None:
    office = load_world("office")
    path = plan_to(office, (office.start.x, office.start.y), "kitchen")
    out = draw_map(office, tmp_path / "deep" / "office.png", path)
    width, height = _png_size(out)
    assert out == tmp_path / "deep" / "office.png"
    assert 800 < width < 3000 and 500 < height < 2000 and width > height  # 16 m x 10 m: landscape
    assert out.stat().st_size > 20_000


def test_igl_worlds_lists_office_and_coffee(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = igl(capsys, "worlds")
    assert code == 0 and err == ""
    assert "office: 16 x 10 m; 16 landmarks (9 bodies, 1 marker, 6 places), 3 doorways" in out
    assert "coffee: 10 x 7 m; 7 landmarks (3 bodies, 2 markers, 2 places), 0 doorways" in out
    assert load_world("office").description in out


def test_igl_world_show_writes_the_map_and_prints_the_table(capsys: pytest.CaptureFixture[str],
                                                           tmp_path: Path) -> None:
    png = tmp_path / "tmp" / "x.png"
    code, out, err = igl(capsys, "world", "show", "office", "--png", str(png))
    assert code == 0 and err == ""
    assert out.splitlines()[0] == f"wrote {png}"
    width, height = _png_size(png)
    assert width > 800 and height > 500
    for text in ("barista", "kitchen door", "the kitchen doorway", "(1.5, 8.5)", "doorway", "marker", "place"):
        assert text in out, text


def test_igl_world_show_defaults_to_name_map_png_here(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    code, out, _ = igl(capsys, "world", "show", "coffee")
    assert code == 0 and out.splitlines()[0] == "wrote coffee-map.png"
    assert _png_size(tmp_path / "coffee-map.png")[0] > 800
    assert "landmark[3]" in out and "the barista" in out


def test_a_broken_world_file_exits_1_with_the_reason(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    broken = tmp_path / "broken.yaml"
    broken.write_text("name: broken\nfloor: {max: [4, 4]}\nstart: {x: 1, y: 1}\n"
                      "landmarks:\n  - {kind: body, name: crate, colour: mauve, pose: {x: 2, y: 2}}\n")
    code, out, err = igl(capsys, "world", "show", str(broken), "--png", str(tmp_path / "never.png"))
    assert code == 1 and out == ""
    assert err.startswith(f"igl: {broken}: not a valid world:")
    assert "landmarks[0] (crate).colour: unknown colour 'mauve'" in err
    assert "landmarks[0] (crate).size: Field required" in err
    assert "Traceback" not in err and not (tmp_path / "never.png").exists()
    code, _, err = igl(capsys, "world", "show", "atlantis")
    assert code == 1 and "there is no world called 'atlantis'" in err


def test_world_commands_have_help_with_an_example(capsys: pytest.CaptureFixture[str]) -> None:
    for argv in (["worlds", "--help"], ["world", "--help"], ["world", "show", "--help"]):
        with pytest.raises(SystemExit):
            main(argv)
        out = capsys.readouterr().out
        assert "example:" in out and "igl world" in out, argv


def test_the_installed_command_reports_a_broken_world_without_a_traceback(tmp_path: Path) -> None:
    broken = tmp_path / "broken.yaml"
    broken.write_text("name: [unclosed\n")
    igl_bin = Path(sys.executable).with_name("igl")
    done = subprocess.run([str(igl_bin), "world", "show", str(broken)], capture_output=True, text=True,
                          check=False, cwd=tmp_path)
    assert done.returncode == 1 and done.stdout == ""
    assert f"{broken}: not valid YAML" in done.stderr and "Traceback" not in done.stderr
