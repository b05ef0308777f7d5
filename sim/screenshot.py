"""A screenshot of a rerun recording as rerun's own viewer shows it to a person, on a machine with no display.

    python -m sim.screenshot RECORDING.rrd OUT.png [--at SECONDS|end] [--size 1600x1000] [--frames 60]
    python -m sim.screenshot --find-driver      # the software Vulkan driver it renders with, or why there is none

Why the real viewer and not a drawing of our own: the screenshots in the README are there to show
what a person sees when they open a run, so they must come from the same viewer, layout and
blueprint.  How: the viewer of the installed rerun-sdk (its `rerun` binary) runs `--headless` on
Mesa's software Vulkan driver (lavapipe), listening on 127.0.0.1 only; `rerun viewer-mcp`, the
viewer's own remote control (JSON-RPC over its stdin and stdout), moves the time cursor and saves
the shot.  Both are stopped afterwards, and the viewer's home is a scratch folder, so nothing is
left behind.  rerun's OpenGL backend does not start headless (rerun 0.41 panics "Failed to get
render context" on Mesa's llvmpipe), which is why lavapipe, a Debian package
(`mesa-vulkan-drivers`), is needed: `make screenshots` installs it when it is missing.
"""

from __future__ import annotations

import argparse
import contextlib
import glob
import importlib.util
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

PROG = "python -m sim.screenshot"
ICD_FOLDERS = ("/usr/share/vulkan/icd.d", "/etc/vulkan/icd.d", "/usr/local/share/vulkan/icd.d")
INSTALL = "apt-get install mesa-vulkan-drivers (Debian/Ubuntu; `make screenshots` does it)"
PNG = b"\x89PNG\r\n\x1a\n"
SHOT_TRIES = 5
"""Screenshots asked for before giving up when the viewer says it did not answer in time (a busy machine:
software rendering under `stress --cpu 4` missed the viewer's own deadline once in a whole suite)."""
START_UP = 120.0  # seconds for the viewer to load the recording: minutes of software rendering on a busy machine


class ShotError(Exception):
    """A reason the shot cannot be taken, said in one line."""


def find_driver() -> Path:
    """The ICD file of Mesa's lavapipe: the viewer is pinned to it, so every machine renders the same pixels."""
    for folder in ICD_FOLDERS:
        for found in sorted(glob.glob(os.path.join(folder, "lvp_icd*.json"))):
            return Path(found)
    raise ShotError(f"no software Vulkan driver (Mesa's lavapipe) in {', '.join(ICD_FOLDERS)}; install it with "
                    f"{INSTALL}")


def rerun_binary() -> Path:
    """The viewer that ships inside the rerun-sdk this Python has: the same version that wrote the recording."""
    spec = importlib.util.find_spec("rerun_cli")
    if spec is None or spec.origin is None:
        raise ShotError(f"{sys.executable} has no rerun-sdk; install the project (make) first")
    binary = Path(spec.origin).with_name("rerun")
    if not binary.is_file():
        raise ShotError(f"the rerun-sdk of {sys.executable} has no viewer binary at {binary}")
    return binary


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Remote:
    """The viewer's remote control, `rerun viewer-mcp`: one JSON-RPC request a line, one answer a line."""

    def __init__(self, binary: Path, port: int, log: IO[str]) -> None:
        self.proc = subprocess.Popen([str(binary), "viewer-mcp", "--endpoint", f"http://127.0.0.1:{port}"],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=log, text=True,
                                     bufsize=1)
        self.sent = 0
        self.call("initialize", {"protocolVersion": "2025-03-26", "capabilities": {},
                                 "clientInfo": {"name": "igl-screenshot", "version": "1"}})
        self._send({"jsonrpc": "2.0", "method": "notifications/initialized", "params": {}})

    def _send(self, message: dict[str, Any]) -> None:
        assert self.proc.stdin is not None
        try:
            self.proc.stdin.write(json.dumps(message) + "\n")
            self.proc.stdin.flush()
        except OSError as err:
            raise ConnectionError(f"viewer-mcp stopped: {err}") from None

    def call(self, method: str, params: dict[str, Any]) -> dict[str, Any]:
        self.sent += 1
        self._send({"jsonrpc": "2.0", "id": self.sent, "method": method, "params": params})
        assert self.proc.stdout is not None
        while True:
            line = self.proc.stdout.readline()
            if not line:
                raise ConnectionError("viewer-mcp closed its output")
            try:
                answer = json.loads(line)
            except json.JSONDecodeError:
                continue  # not an answer: a line of its own
            if answer.get("id") == self.sent:
                if "error" in answer:
                    raise ConnectionError(f"{method}: {answer['error']}")
                result: dict[str, Any] = answer.get("result", {})
                return result

    def tool(self, name: str, **arguments: Any) -> str:
        """A tool's text answer; an answer flagged as an error is raised, so nothing fails quietly."""
        result = self.call("tools/call", {"name": name, "arguments": arguments})
        text = "".join(str(c.get("text", "")) for c in result.get("content", []))
        if result.get("isError"):
            raise ConnectionError(f"{name}: {text.strip()[:300]}")
        return text

    def close(self) -> None:
        if self.proc.stdin is not None:
            with contextlib.suppress(OSError):
                self.proc.stdin.close()
        _stop(self.proc)


def _stop(proc: subprocess.Popen[Any]) -> None:
    if proc.poll() is None:
        proc.terminate()
    try:
        proc.wait(10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


@dataclass(frozen=True)
class Shot:
    recording: Path
    out: Path
    at: float | None  # seconds on the recording's timeline; None: its end
    size: str
    frames: int


@contextlib.contextmanager
def _viewer(shot: Shot, driver: Path) -> Iterator[tuple[Remote, dict[str, Any]]]:
    """A headless viewer showing the recording, and its remote once the recording is loaded."""
    binary = rerun_binary()
    port = free_port()
    scratch = Path(tempfile.mkdtemp(prefix="igl-shot-"))
    log_path = scratch / "viewer.log"
    env = {**os.environ, "HOME": str(scratch), "XDG_RUNTIME_DIR": str(scratch), "XDG_CONFIG_HOME": str(scratch),
           "XDG_DATA_HOME": str(scratch), "XDG_CACHE_HOME": str(scratch),
           "VK_ICD_FILENAMES": str(driver), "VK_DRIVER_FILES": str(driver), "WGPU_BACKEND": "vulkan"}
    with log_path.open("w", encoding="utf-8") as log:
        viewer = subprocess.Popen([str(binary), "--headless", "--bind", "127.0.0.1", "--port", str(port),
                                   "--window-size", shot.size, str(shot.recording)],
                                  stdout=log, stderr=log, stdin=subprocess.DEVNULL, env=env)
        remote: Remote | None = None
        try:
            remote, state = _connect(binary, port, log, viewer, log_path)
            yield remote, state
        finally:
            if remote is not None:
                remote.close()
            _stop(viewer)
    shutil.rmtree(scratch, ignore_errors=True)


def _connect(binary: Path, port: int, log: IO[str], viewer: subprocess.Popen[bytes],
             log_path: Path) -> tuple[Remote, dict[str, Any]]:
    """Waits until the viewer answers and has the recording open; says where its log is if it never does."""
    deadline = time.monotonic() + START_UP
    while True:
        remote = None
        try:
            remote = Remote(binary, port, log)
            state: dict[str, Any] = json.loads(remote.tool("rerun_get_state"))
            if state.get("active_store_id") and _recording(state).get("timelines"):
                return remote, state
        except (ConnectionError, json.JSONDecodeError):
            pass
        if remote is not None:
            remote.close()
        if viewer.poll() is not None:
            raise ShotError(f"the viewer stopped (exit code {viewer.returncode}); its log: {_tail(log_path)}")
        if time.monotonic() > deadline:
            raise ShotError(f"the viewer had not loaded the recording after {START_UP:.0f} s; its log: "
                            f"{_tail(log_path)}")
        time.sleep(0.5)  # polling a server that is still starting; the shot itself waits on frames, not time


def _tail(log_path: Path) -> str:
    lines = [line for line in log_path.read_text(encoding="utf-8", errors="replace").splitlines() if line.strip()]
    return " | ".join(re.sub(r"\x1b\[[0-9;]*m", "", line).strip() for line in lines[-3:]) or "(empty)"


def _recording(state: dict[str, Any]) -> dict[str, Any]:
    active = state.get("active_store_id")
    return next((r for r in state.get("recordings", []) if r.get("store_id") == active), {})


def take(shot: Shot) -> None:
    """Opens the recording in the viewer, puts the time cursor where asked, lets it draw, saves the PNG."""
    driver = find_driver()
    with _viewer(shot, driver) as (remote, state):
        store = str(state["active_store_id"])
        if shot.at is None:
            remote.tool("rerun_set_time_cursor", store_id=store, play_state="PLAY_STATE_FOLLOWING")
        else:
            timeline = _recording(state)["timelines"][0]
            kind = str(timeline.get("time_type", ""))
            value = int(shot.at * 1e9) if "DURATION" in kind or "TIMESTAMP" in kind else int(shot.at)
            remote.tool("rerun_set_time_cursor", store_id=store, timeline={"name": timeline["timeline"]["name"]},
                        time={"time": value}, play_state="PLAY_STATE_PAUSED")
        # Frames, not seconds: the views are drawn and their images uploaded over the first frames after a
        # change, however slow the machine is.
        remote.tool("wait_for", min_steps=shot.frames, timeout_secs=int(START_UP))
        save(remote, shot)


def save(remote: Any, shot: Shot) -> None:
    """The viewer's screenshot saved as `shot.out`, asked again (after more frames) when the viewer says it
    missed its own deadline; a failed shot never replaces a good one."""
    partial = shot.out.with_name(f".{shot.out.name}.partial.png")
    try:
        for attempt in range(SHOT_TRIES):
            try:
                remote.tool("rerun_save_screenshot", file_path=str(partial), max_size=0)
                break
            except ConnectionError as e:
                late = "did not answer in time" in str(e) or "Deadline expired" in str(e)
                if not late or attempt == SHOT_TRIES - 1:
                    raise
                remote.tool("wait_for", min_steps=shot.frames, timeout_secs=int(START_UP))
        if not partial.is_file() or partial.read_bytes()[:8] != PNG:
            raise ShotError("the viewer said it saved the screenshot, but wrote no PNG")
        partial.replace(shot.out)
    finally:
        partial.unlink(missing_ok=True)


def _seconds(text: str) -> float | None:
    if text == "end":
        return None
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is neither a number of seconds nor 'end'") from None
    if not 0 <= value < 1e9:
        raise argparse.ArgumentTypeError(f"{text!r} is not a time on the recording (0 or more seconds)")
    return value


def _size(text: str) -> str:
    match = re.fullmatch(r"(\d{2,5})x(\d{2,5})", text)
    if not match or not all(100 <= int(n) <= 8000 for n in match.groups()):
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT in points, each 100 to 8000, e.g. 1600x1000")
    return text


def _frames(text: str) -> int:
    if not text.isdigit() or not 1 <= int(text) <= 10_000:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of frames from 1 to 10000")
    return int(text)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("recording", nargs="?", type=Path, help="the .rrd file to show")
    parser.add_argument("out", nargs="?", type=Path, help="the PNG to write (replaced only by a whole new shot)")
    parser.add_argument("--at", type=_seconds, default=None, metavar="SECONDS|end",
                        help="where the time cursor stands, in seconds on the recording's timeline (default: end)")
    parser.add_argument("--size", type=_size, default="1600x1000", help="the viewer's window, in points")
    parser.add_argument("--frames", type=_frames, default=60,
                        help="frames the viewer draws after the cursor is set, before the shot (default 60)")
    parser.add_argument("--find-driver", action="store_true",
                        help="print the software Vulkan driver the viewer would use, or why there is none, and stop")
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        if args.find_driver:
            print(find_driver())
            return 0
        if args.recording is None or args.out is None:
            parser.error("give a RECORDING.rrd and an OUT.png")
        recording, out = args.recording.resolve(), args.out.resolve()
        if not recording.is_file():
            raise ShotError(f"cannot read {args.recording}: no such recording")
        if out == recording or out.suffix.lower() != ".png":
            raise ShotError(f"{args.out}: the shot is written as a .png file, and never over the recording")
        if not out.parent.is_dir():
            raise ShotError(f"cannot write {args.out}: no folder {out.parent}")
        take(Shot(recording, out, args.at, args.size, args.frames))
    except ShotError as err:
        print(f"{PROG}: {err}", file=sys.stderr)
        return 1
    except ConnectionError as err:  # the viewer said no (or went away): what it said, not a traceback
        print(f"{PROG}: the viewer failed: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
