"""The regression corpus (corpus/dialogues, corpus/programs), one test per case, and the runner itself."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree

import pytest
import yaml
from paths import ROOT

from dialogue.corpus_runner import CaseResult, all_cases, run_case, run_cases, to_junit

CASES = all_cases()
IGL = str(Path(sys.executable).with_name("igl"))


def case_id(path: Path) -> str:
    return f"{path.parent.name}/{path.stem}"


@pytest.mark.parametrize("path", CASES, ids=[case_id(p) for p in CASES])
def test_case(path: Path) -> None:
    result = run_case(str(path))
    assert result.passed, f"{result.kind} {result.name!r}:\n" + "\n".join(result.differences)


def test_the_seed_and_the_issue_sessions_are_in_the_corpus() -> None:
    names = {p.stem for p in CASES}
    assert {"getcoffee", "hello", "missing_vertex", "teach_crate_photo"} <= names


def broken_copy(tmp_path: Path) -> Path:
    folder = tmp_path / "dialogues"
    folder.mkdir()
    case = yaml.safe_load((ROOT / "corpus" / "dialogues" / "teach_crate_photo.yaml").read_text())
    case["program"] = case["program"].replace("Photo()", 'Say("cheese")')
    case["replies"][0]["match"] = "How far"
    path = folder / "broken.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path


def test_a_broken_expectation_fails_with_a_readable_diff(tmp_path: Path) -> None:
    result = run_case(str(broken_copy(tmp_path)))
    assert not result.passed
    [reply, program] = result.differences
    assert reply.startswith("reply to turn 1 ('go forward until you see the crate'):\n  - expected /How far/\n"
                            "  + actual   'Added step 1: move forward until I see the crate. What should I do next?'")
    assert program.splitlines()[1] == '  - expected P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),'
    assert 'V(2, do Say("cheese") then 3)' in program and "do Photo() then 3" in program


def test_a_broken_case_file_is_a_failure_that_names_the_field(tmp_path: Path) -> None:
    folder = tmp_path / "dialogues"
    folder.mkdir()
    (folder / "bad.yaml").write_text("name: bad\ntags: [x]\nturns: [hello]\nreplies: [{turn: 5, match: x}]\n")
    result = run_case(str(folder / "bad.yaml"))
    assert not result.passed and "turn 5 is past the last turn (1)" in result.differences[0]


@pytest.mark.parametrize(("run", "field"), [
    ("{max_time: .nan}", "run.max_time: Input should be a finite number"),
    ("{max_time: .inf}", "run.max_time: Input should be a finite number"),
    ("{max_time: -5}", "run.max_time: Input should be greater than 0"),
    ("{max_time: 1e12}", "run.max_time: Input should be less than or equal to 3600"),
    ("{tells: [[.nan, stop]]}", "run.tells.0.0: Input should be a finite number"),
    ("{tells: [[-1, stop]]}", "run.tells.0.0: Input should be greater than or equal to 0"),
])
def test_a_run_that_could_never_end_is_a_broken_case_file(tmp_path: Path, run: str, field: str) -> None:
    # issue 19 item 15: `max_time: .nan` made a budget that never runs out, and the case never finished
    folder = tmp_path / "programs"
    folder.mkdir()
    (folder / "p.ig").write_text('P(V(1, do Wait(1) then 1), nil)\n')
    (folder / "p.yaml").write_text(f"about: a loop\nprogram: p.ig\ncheck: {{warnings: []}}\nrun: {run}\n")
    result = run_case(str(folder / "p.yaml"))
    assert not result.passed and result.kind == "case file"
    assert field in result.differences[0]


def test_a_case_that_runs_too_long_is_stopped_at_the_per_case_bound(tmp_path: Path,
                                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    # issue 19 item 15: no case may hold up the corpus for ever; the case here spins (for at most a minute)
    import time

    from dialogue import corpus_runner

    monkeypatch.setattr(corpus_runner, "CASE_SECONDS", 0.5)

    def endless(path: Path) -> CaseResult:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            pass
        return CaseResult(path.stem, "program", str(path), [], True)

    monkeypatch.setattr(corpus_runner, "run_program_case", endless)
    result = run_case(str(tmp_path / "programs" / "slow.yaml"))
    assert not result.passed and result.tags == ["timeout"]
    assert "per-case bound" in result.differences[0]


def test_igl_corpus_writes_json_and_junit_and_exits_non_zero_on_a_failure(tmp_path: Path) -> None:
    broken = broken_copy(tmp_path)
    good = ROOT / "corpus" / "programs" / "hello.yaml"
    (tmp_path / "programs").mkdir()
    shutil.copy(good, tmp_path / "programs" / "hello.yaml")
    shutil.copy(good.with_suffix(".ig"), tmp_path / "programs" / "hello.ig")
    report, junit = tmp_path / "r.json", tmp_path / "r.xml"
    done = subprocess.run([IGL, "corpus", str(broken), str(tmp_path / "programs" / "hello.yaml"), "--jobs", "2",
                           "--json", str(report), "--junit", str(junit)], capture_output=True, text=True,
                          timeout=300, check=False)
    assert done.returncode == 1
    assert "1 passed, 1 failed" in done.stdout and "program differs" in done.stdout
    data = json.loads(report.read_text())
    assert (data["passed"], data["failed"]) == (1, 1)
    suite = ElementTree.fromstring(junit.read_text())
    assert suite.get("tests") == "2" and suite.get("failures") == "1"
    assert [c.get("name") for c in suite.iter("testcase")] == ["teach crate photo", "hello"]


def test_update_rewrites_the_expectations_from_what_happens(tmp_path: Path) -> None:
    broken = broken_copy(tmp_path)
    subprocess.run([IGL, "corpus", str(broken), "--update", "--jobs", "1"], capture_output=True, timeout=300,
                   check=False)
    assert run_case(str(broken)).passed


def test_parallel_runs_give_the_same_results_as_serial_ones() -> None:
    some = CASES[:: max(1, len(CASES) // 12)]
    serial = [(r.name, r.passed, r.differences) for r in run_cases(some, jobs=1)]
    parallel = [(r.name, r.passed, r.differences) for r in run_cases(some, jobs=2)]
    assert serial == parallel


def test_junit_escapes_what_it_quotes() -> None:
    xml = to_junit([CaseResult('a "quoted" <case>', "dialogue", "x", ["t"], False, ["expected <a> & got 'b'"])])
    case = next(ElementTree.fromstring(xml).iter("testcase"))
    assert case.get("name") == 'a "quoted" <case>'
    assert case.find("failure").text == "expected <a> & got 'b'"  # type: ignore[union-attr]


def test_update_rewrites_a_program_cases_check_result(tmp_path: Path) -> None:
    folder = tmp_path / "programs"
    folder.mkdir()
    shutil.copy(ROOT / "corpus" / "programs" / "missing_vertex.ig", folder / "missing_vertex.ig")
    case = yaml.safe_load((ROOT / "corpus" / "programs" / "missing_vertex.yaml").read_text())
    case["check"]["errors"][0]["column"] = 99
    (folder / "missing_vertex.yaml").write_text(yaml.safe_dump(case))
    path = folder / "missing_vertex.yaml"
    assert not run_case(str(path)).passed
    subprocess.run([IGL, "corpus", str(path), "--update", "--jobs", "1"], capture_output=True, timeout=300,
                   check=False)
    assert run_case(str(path)).passed
    assert yaml.safe_load(path.read_text())["check"]["errors"][0]["column"] == 36


def test_update_goes_past_a_broken_case_and_still_writes_the_summary_and_json(tmp_path: Path) -> None:
    folder = tmp_path / "programs"
    folder.mkdir()
    (folder / "a_gone.yaml").write_text("about: its program file is gone\nprogram: gone.ig\ntags: [x]\n"
                                        "check: {errors: []}\n")  # first in order: it used to end the run
    shutil.copy(ROOT / "corpus" / "programs" / "missing_vertex.ig", folder / "missing_vertex.ig")
    case = yaml.safe_load((ROOT / "corpus" / "programs" / "missing_vertex.yaml").read_text())
    case["check"]["errors"][0]["column"] = 99
    (folder / "missing_vertex.yaml").write_text(yaml.safe_dump(case))
    out = tmp_path / "results.json"
    done = subprocess.run([IGL, "corpus", str(folder), "--update", "--jobs", "1", "--json", str(out)],
                          capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    assert f"couldnotupdate{folder / 'a_gone.yaml'}" in "".join(done.stdout.split())  # however rich wraps it
    assert "Updated 1 case file(s)" in done.stdout and "0 passed, 2 failed" in done.stdout
    assert json.loads(out.read_text())["failed"] == 2
    assert run_case(str(folder / "missing_vertex.yaml")).passed  # the case after the broken one was rewritten
