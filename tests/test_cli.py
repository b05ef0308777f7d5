"""The `igl` command line as a person uses it: exit codes, stdout for results, stderr for errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from paths import PROGRAMS

from dialogue.cli import main

COFFEE = str(PROGRAMS / "getcoffee.ig")
MISSING = str(PROGRAMS / "missing_vertex.ig")


def igl(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_check_valid_and_invalid(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = igl(capsys, "check", COFFEE, str(PROGRAMS / "hello.ig"))
    assert code == 0 and "getcoffee.ig: ok (8 vertices)" in out and err == ""
    code, out, err = igl(capsys, "check", MISSING)
    assert code == 1 and out == ""
    assert "missing_vertex.ig:1:36: error: vertex 1 goes to vertex 2 (then), which does not exist" in err
    assert "^" in err


def test_check_prints_warnings_but_passes(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    prog = tmp_path / "loop.ig"
    prog.write_text('P(V(1, do Say("again") then 1), nil)\n')
    code, out, err = igl(capsys, "check", str(prog))
    assert code == 0 and "1 warning(s)" in out and "warning: this loop never ends" in err


def test_check_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = igl(capsys, "check", "--json", COFFEE, MISSING)
    data = json.loads(out)
    assert code == 1 and data[COFFEE]["ok"] is True
    assert data[MISSING]["diagnostics"][0]["line"] == 1 and data[MISSING]["diagnostics"][0]["vertex"] == 1


def test_fmt_and_fmt_check(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    messy = tmp_path / "messy.ig"
    messy.write_text("P( V(3, goto 1),\n   V(1,   end) :: nil)  # comment\n")
    code, out, _ = igl(capsys, "fmt", str(messy))
    assert code == 0 and out == "P(V(3, goto 1),\nV(1, end)  # comment\n::nil)\n"  # the comment is kept
    code, out, _ = igl(capsys, "fmt", "--canonical", str(messy))
    assert out == "P(V(1, goto 2),\nV(2, end)  # comment\n::nil)\n"
    code, _, err = igl(capsys, "fmt", "--check", str(messy))
    assert code == 1 and "not in standard form" in err
    assert igl(capsys, "fmt", "--check", COFFEE)[0] == 0


def test_fmt_canonical_refuses_an_invalid_graph(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = igl(capsys, "fmt", "--canonical", MISSING)
    assert code == 1 and out == "" and "does not exist" in err


def test_graph_formats(capsys: pytest.CaptureFixture[str]) -> None:
    assert "digraph" in igl(capsys, "graph", COFFEE)[1]
    assert igl(capsys, "graph", "--format", "mermaid", COFFEE)[1].startswith("flowchart TD")
    assert json.loads(igl(capsys, "graph", "--format", "json", COFFEE)[1])["start"] == 1


def test_trace_getcoffee_ends_terminated_at_vertex_8(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = igl(capsys, "trace", COFFEE, "--input", "1,1,1")
    lines = out.splitlines()
    assert code == 0 and lines[-1] == "terminated at step 8 after 6 machine steps"
    assert lines[0].startswith("(1, I=[111], O=[])")
    rules = [line.strip() for line in lines if line.strip().startswith("--")]
    assert rules == ["--until-true-->", "--until-true-->", "--do-->", "--do-->", "--if-true-->", "--do-->"]


def test_trace_waits_when_inputs_run_out(capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = igl(capsys, "trace", COFFEE, "--input", "0,1")
    assert out.splitlines()[-1] == "waiting at step 2 after 2 machine steps: no input left for its condition"
    assert "--until-false-->" in out


def test_trace_bad_input_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(["trace", COFFEE, "--input", "1,maybe"])
    assert info.value.code == 2
    assert "item 2 is 'maybe'" in capsys.readouterr().err


def test_missing_file_is_a_clear_error(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = igl(capsys, "check", "no/such.ig")
    assert code == 1 and err.strip() == "igl check: cannot read no/such.ig: No such file or directory"


def test_every_command_has_help_with_an_example(capsys: pytest.CaptureFixture[str]) -> None:
    for command in ("check", "fmt", "graph", "trace", "schema"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        out = capsys.readouterr().out
        assert "example:" in out and f"igl {command}" in out


def test_the_installed_command_reads_stdin() -> None:
    igl_bin = Path(sys.executable).with_name("igl")
    text = Path(COFFEE).read_text()
    done = subprocess.run([str(igl_bin), "check", "-"], input=text, capture_output=True, text=True, check=False)
    assert done.returncode == 0 and "<stdin>: ok (8 vertices)" in done.stdout
    done = subprocess.run([str(igl_bin), "trace", "-", "--input", "1,1,1"], input=text,
                          capture_output=True, text=True, check=False)
    assert done.stdout.splitlines()[-1] == "terminated at step 8 after 6 machine steps"
    done = subprocess.run([str(igl_bin), "check", "-"], input=b"\xff\xfe garbage", capture_output=True, check=False)
    assert done.returncode == 1 and b"not UTF-8" in done.stderr and b"Traceback" not in done.stderr
