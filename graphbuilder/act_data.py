"""The dialogue-act classifier's labelled turns, as data: what it trains on and what it is held to.

`dialogue_acts/train.yaml` is what the classifier learns from; `dialogue_acts/heldout.yaml`
was written apart from it (by another author, never tuned on) and is only ever scored.
Neither is the regression corpus: the corpus's dialogues test the whole chat.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, TypeAdapter

from interpreter.datafile import read_yaml

FOLDER = Path(__file__).resolve().parent / "dialogue_acts"

Act = Literal["instruction", "answer", "correct", "undo", "delete", "replace", "insert", "move", "restart",
              "finish", "run", "readback", "show", "save", "use_task", "query_task", "repeat", "help", "yes",
              "no", "smalltalk", "not_instruction"]
ACTS: tuple[str, ...] = Act.__args__  # type: ignore[attr-defined]


class LabelledTurn(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    text: str
    act: Act


def load_turns(split: Literal["train", "heldout"]) -> list[LabelledTurn]:
    path = FOLDER / f"{split}.yaml"
    return TypeAdapter(list[LabelledTurn]).validate_python(read_yaml(path, ValueError, "labelled turns"))
