"""Every program in corpus/programs/ checks and traces as its sidecar file says."""

from __future__ import annotations

from pathlib import Path

import pytest
from paths import PROGRAMS

from dialogue.corpus import CaseError, ProgramCase, compare_program_case, load_program_case, program_cases

CASES = program_cases()


def test_the_seed_programs_are_in_the_corpus() -> None:
    names = {p.stem for p in CASES}
    assert {"getcoffee", "hello", "missing_vertex"} <= names


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_program_case(path: Path) -> None:
    differences = compare_program_case(path)
    assert not differences, "\n".join(differences)


def test_a_broken_expectation_fails_with_a_readable_diff(tmp_path: Path) -> None:
    source = PROGRAMS / "getcoffee.ig"
    (tmp_path / "getcoffee.ig").write_text(source.read_text())
    case = load_program_case(PROGRAMS / "getcoffee.yaml")
    broken = case.model_copy(update={"traces": [case.traces[0].model_copy(update={"vertex": 7})]})
    path = tmp_path / "getcoffee.yaml"
    path.write_text(broken.model_dump_json())
    [difference] = compare_program_case(path)
    assert difference == "trace --input 111: expected terminated at vertex 7, got terminated at vertex 8"


def test_a_malformed_case_file_names_the_field(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("about: x\nprogram: x.ig\ntraces:\n  - {input: [1], ends: exploded, vertex: 1}\n")
    with pytest.raises(CaseError, match=r"bad.yaml: traces.0.ends: Input should be 'terminated' or 'waiting'"):
        load_program_case(path)
    assert ProgramCase.model_json_schema()["title"] == "ProgramCase"
