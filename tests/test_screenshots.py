"""`make screenshots` works in any clone: its tool is the project's own (`sim/screenshot.py`), issue 19 item 32.

It once called a script outside the repository and failed everywhere else with error 127.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from paths import PROGRAMS, ROOT

TOOL = [sys.executable, "-m", "sim.screenshot"]
IGL = str(Path(sys.executable).with_name("igl"))


def shot(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    done = subprocess.run([*TOOL, *args], cwd=cwd, capture_output=True, text=True, timeout=300, check=False,
                          env={**os.environ, "PYTHONPATH": os.pathsep.join(
                              p for p in (str(ROOT), os.environ.get("PYTHONPATH")) if p)})
    assert "Traceback" not in done.stderr, done.stderr
    return done


def test_the_screenshot_tool_is_in_the_repository_and_says_how_it_works() -> None:
    assert (ROOT / "sim" / "screenshot.py").is_file()
    done = shot("--help")
    assert done.returncode == 0, done.stderr
    assert "--headless" in done.stdout and "lavapipe" in done.stdout and "--at" in done.stdout


@pytest.mark.skipif(shutil.which("make") is None, reason="make is not installed, so there is no Makefile to read")
def test_make_screenshots_runs_only_what_the_repository_has() -> None:
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert "../" not in makefile and "shared/" not in makefile
    planned = subprocess.run(["make", "-n", "-B", "screenshots"], cwd=ROOT, capture_output=True, text=True,
                             timeout=60, check=False)
    assert planned.returncode == 0, planned.stderr
    shots = [line for line in planned.stdout.splitlines() if "-m sim.screenshot runs/" in line]
    assert len(shots) == 8, planned.stdout  # demo, get-coffee, the 13-step round (mid, end); the teaching
    assert "mesa-vulkan-drivers" in planned.stdout  # the one Debian package, installed only when missing


def test_bad_arguments_get_one_line_each(tmp_path: Path) -> None:
    missing = shot(str(tmp_path / "none.rrd"), str(tmp_path / "out.png"))
    assert missing.returncode == 1 and missing.stderr.count("\n") == 1 and "none.rrd" in missing.stderr
    recording = tmp_path / "run.rrd"
    recording.write_bytes(b"not really")
    over = shot(str(recording), str(recording))
    assert over.returncode == 1 and "never over the recording" in over.stderr
    assert recording.read_bytes() == b"not really"
    when = shot(str(recording), str(tmp_path / "out.png"), "--at", "soon")
    assert when.returncode == 2 and "'soon'" in when.stderr


def test_a_screenshot_is_rerun_s_viewer_showing_the_run(tmp_path: Path) -> None:
    driver = shot("--find-driver")
    if driver.returncode != 0:
        assert "mesa-vulkan-drivers" in driver.stderr  # says what to install
        pytest.skip(f"no software Vulkan driver here ({driver.stderr.strip()}); `make screenshots` installs it")
    from PIL import Image

    recording = tmp_path / "getcoffee.rrd"
    ran = subprocess.run([IGL, "run", str(PROGRAMS / "getcoffee.ig"), "--world", "coffee", "--quiet", "--rrd",
                          str(recording)], cwd=tmp_path, capture_output=True, text=True, timeout=300, check=False,
                         env={**os.environ, "IGL_HOME": str(tmp_path / "home")})
    assert ran.returncode == 0, ran.stderr
    out = tmp_path / "end.png"
    done = shot(str(recording), str(out), "--at", "end", "--size", "800x500")
    assert done.returncode == 0, done.stderr
    with Image.open(out) as image:
        assert image.size[0] >= 800 and image.size[1] >= 500
        colours = image.convert("RGB").resize((80, 50)).getcolors(maxcolors=4000)
    assert colours is None or len(colours) > 20, "the shot is blank"  # the map, the graph, the camera, text
    assert not list(tmp_path.glob(".*.partial.png"))


def test_a_screenshot_the_viewer_was_too_busy_for_is_asked_again_and_other_failures_are_not(tmp_path: Path) -> None:
    # issue 19 item 31: under `stress --cpu 4` the viewer once missed its own deadline for a screenshot
    import pytest

    from sim.screenshot import PNG, SHOT_TRIES, Shot, save

    class Busy:
        def __init__(self, late: int, error: str = "viewer did not answer in time") -> None:
            self.late, self.error, self.calls = late, error, []  # type: list[str]

        def tool(self, name: str, **arguments: object) -> str:
            self.calls.append(name)
            if name == "rerun_save_screenshot":
                if self.late > 0:
                    self.late -= 1
                    raise ConnectionError(f"rerun_save_screenshot: save_screenshot failed: {self.error}")
                Path(str(arguments["file_path"])).write_bytes(PNG + b"rest")
            return ""

    shot = Shot(tmp_path / "r.rrd", tmp_path / "out.png", None, "800x600", 4)
    busy = Busy(late=2)
    save(busy, shot)
    assert shot.out.read_bytes().startswith(PNG)
    assert busy.calls == ["rerun_save_screenshot", "wait_for"] * 2 + ["rerun_save_screenshot"]
    never = Busy(late=SHOT_TRIES)
    with pytest.raises(ConnectionError):
        save(never, Shot(tmp_path / "r.rrd", tmp_path / "never.png", None, "800x600", 4))
    assert not (tmp_path / "never.png").exists() and never.calls.count("rerun_save_screenshot") == SHOT_TRIES
    other = Busy(late=1, error="no such store")
    with pytest.raises(ConnectionError):
        save(other, Shot(tmp_path / "r.rrd", tmp_path / "other.png", None, "800x600", 4))
    assert other.calls == ["rerun_save_screenshot"]  # only lateness is asked again
