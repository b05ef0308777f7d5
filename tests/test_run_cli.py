"""`igl run` as a person runs it: live log, report, JSON, recording, Ctrl-C."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from paths import PROGRAMS

IGL = str(Path(sys.executable).with_name("igl"))
COFFEE = str(PROGRAMS / "getcoffee.ig")


def _env(cwd: Path) -> dict[str, str]:
    return {**os.environ, "IGL_HOME": str(cwd / "home")}  # runs go under $IGL_HOME/runs: the test's own


def igl(*args: str, cwd: Path, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([IGL, *args], cwd=cwd, input=stdin, capture_output=True, text=True, timeout=300,
                          check=False, env=_env(cwd))


def test_run_prints_a_live_log_and_a_report(tmp_path: Path) -> None:
    done = igl("run", COFFEE, "--world", "coffee", "--rrd", str(tmp_path / "coffee.rrd"), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "step 5: if see landmark[3]" in out and "see landmark[3]? yes" in out
    assert "Run in coffee: terminated at step 8" in out
    assert "said: 'Can I get a coffee please?'" in out
    assert f"recording: {tmp_path / 'coffee.rrd'}" in out and "rerun " in out
    assert (tmp_path / "coffee.rrd").stat().st_size > 1000
    assert done.stderr == ""  # no pybullet banners


def test_run_json_is_one_object_on_stdout(tmp_path: Path) -> None:
    done = igl("run", COFFEE, "--world", "coffee", "--json", cwd=tmp_path)
    report = json.loads(done.stdout)
    assert {"status", "vertex", "sim_time_s", "wall_time_s", "said", "photos", "pose"} <= set(report)
    assert report["status"] == "terminated" and report["vertex"] == 8
    assert report["said"] == ["Can I get a coffee please?"]
    assert Path(report["recording"]).exists()  # $IGL_HOME/runs/<stamp>-getcoffee/run.rrd by default
    assert Path(report["recording"]).is_relative_to(tmp_path / "home" / "runs")
    assert "step 8: end" in done.stderr  # the live log moves to stderr


def test_run_rejects_an_unknown_landmark_before_moving(tmp_path: Path) -> None:
    done = igl("run", "-", "--world", "coffee", cwd=tmp_path,
               stdin='P(V(1, do Navigate("landmark[4]") then 2), V(2, end)::nil)')
    assert done.returncode == 1
    assert "<stdin>:1:20: error: there is no landmark 'landmark[4]' in the coffee world" in done.stderr
    assert "Traceback" not in done.stderr


def test_tell_feeds_told_conditions(tmp_path: Path) -> None:
    prog = tmp_path / "spin.ig"
    prog.write_text('P(V(1, do Move(0, 0, 0.5, 0.5, 0.5) until Told("stop") then 2), V(2, end)::nil)\n')
    done = igl("run", str(prog), "--world", "coffee", "--tell", "2.5:stop", "--json", cwd=tmp_path)
    report = json.loads(done.stdout)
    assert report["status"] == "terminated" and 2.5 <= report["sim_time_s"] <= 3.0
    assert report["heard"] == ["stop"]


def test_a_budget_ends_a_run_with_exit_3(tmp_path: Path) -> None:
    prog = tmp_path / "forever.ig"
    prog.write_text('P(V(1, do Move(0, 0, 0.5, 0.5, 0.5) until Visible("nothing here") then 2), V(2, end)::nil)\n')
    done = igl("run", str(prog), "--world", "coffee", cwd=tmp_path)
    assert done.returncode == 1 and "there is no landmark 'nothing here'" in done.stderr
    prog.write_text('P(V(1, do Move(0, 0, 0.5, 0.5, 0.5) until Stop(0.1, "landmark[3]") then 2), V(2, end)::nil)\n')
    done = igl("run", str(prog), "--world", "coffee", "--max-time", "10", cwd=tmp_path)
    assert done.returncode == 3
    assert "stopped by a budget at step 1: 10 s of simulated time" in done.stdout


def test_ctrl_c_stops_the_robot_and_still_writes_report_and_recording(tmp_path: Path) -> None:
    prog = tmp_path / "long.ig"
    prog.write_text('P(V(1, do Move(0, 0, 0.5, 0.5, 0.5) until Stop(0.1, "landmark[3]") then 2), V(2, end)::nil)\n')
    rrd = tmp_path / "long.rrd"
    child = subprocess.Popen([IGL, "run", str(prog), "--world", "coffee", "--realtime", "--max-time", "120",
                              "--rrd", str(rrd)], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=_env(tmp_path))
    deadline = time.monotonic() + 60
    assert child.stdout is not None
    line = child.stdout.readline()  # the first live line: the run has started
    assert "step 1" in line
    while not rrd.exists():  # the recording has begun: the press lands in the run, whatever the machine's load
        assert time.monotonic() < deadline and child.poll() is None, "the run never started its recording"
        time.sleep(0.05)
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)
    assert "interrupted at step 1" in out, err
    assert "recording:" in out and rrd.stat().st_size > 0
    assert "Traceback" not in err
