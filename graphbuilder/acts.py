"""The dialogue act of a turn, as a spaCy component: `doc.cats` holds a score for each act.

`igl_dialogue_act` runs first in the pipeline, on the teacher's words as typed (before
normalisation drops "no," and "actually", which are what a correction is made of), and its
scores travel with the Doc through the components that rewrite it.  The scores come from a
small trained `textcat` (see `train_acts.py`); which act the chat then takes, with the pending
question and the task in view, is the dialogue's decision (`dialogue/understand.py`).

The classifier is shipped trained (`dialogue_acts/model`, package data), so the first reply of
a fresh install does not wait for training; `tests/test_acts_model.py` fails when the model no
longer matches its training data or code, and says how to retrain it (`make acts`).
"""

from __future__ import annotations

from functools import cache

from spacy.language import Language
from spacy.tokens import Doc

from .train_acts import MODEL, RETRAIN, Ensemble, featurise

SCORES = "igl_act_scores"


class ModelMissing(RuntimeError):
    """A model the pipeline needs is not installed; the message says how to get it."""


@cache
def classifier() -> Ensemble:
    """The trained textcat ensemble, as shipped: read, never trained here."""
    if not (MODEL / "meta.json").is_file():
        raise ModelMissing(f"the dialogue-act model is missing from {MODEL}; train it with: {RETRAIN}")
    return Ensemble.from_disk(MODEL)


class DialogueActs:
    """Sets `doc.user_data["igl_act_scores"]` (copied to `doc.cats` at the end of the pipeline)."""

    def __call__(self, doc: Doc) -> Doc:
        scored = classifier().scores(featurise(doc.text))
        doc.user_data[SCORES] = scored
        doc.cats = dict(scored)
        return doc


@Language.factory("igl_dialogue_act")
def make_dialogue_acts(nlp: Language, name: str) -> DialogueActs:
    return DialogueActs()


def score_text(text: str) -> dict[str, float]:
    """The act scores of words outside a pipeline run (a turn with its politeness taken off, say)."""
    return classifier().scores(featurise(text))


def act_scores(doc: Doc) -> dict[str, float]:
    """The act scores of a Doc that went through the pipeline (empty when the component was off)."""
    return dict(doc.user_data.get(SCORES, {}))
