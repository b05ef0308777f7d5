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
from typing import Any

import spacy
from spacy.language import Language
from spacy.tokenizer import Tokenizer
from spacy.tokens import Doc
from spacy.util import registry

from .train_acts import MODEL, RETRAIN, Ensemble, _widen, featurise

SCORES = "igl_act_scores"


class ModelMissing(RuntimeError):
    """A model the pipeline needs is not installed; the message says how to get it."""


@cache
def classifier() -> Ensemble:
    """The trained textcat ensemble, as shipped: read, never trained here.

    Its tokenizer is English's own, as in training, but made from the chat pipeline's compiled rules:
    building English's tokenizer again from its defaults (compiling its affix patterns, adding its
    special cases) was 0.25-0.45 s of every chat's first turn.  The tokenizer keeps the classifier's own
    vocabulary, whose word norms are the ones it was trained on (the English model's differ).
    """
    from .pipeline import load_pipeline

    if not (MODEL / "meta.json").is_file():
        raise ModelMissing(f"the dialogue-act model is missing from {MODEL}; train it with: {RETRAIN}")
    nlp = spacy.load(MODEL, exclude=["tokenizer"], config={"nlp": {"tokenizer": {"@tokenizers": _PLACEHOLDER}}})
    nlp.tokenizer = tokenizer_like(load_pipeline().tokenizer, nlp.vocab)
    return Ensemble(_widen(nlp))


_PLACEHOLDER = "igl.tokenizer_replaced_on_load.v1"


def _placeholder_tokenizer() -> Any:
    """A tokenizer with no rules, cheap to build, replaced as soon as the pipeline is loaded."""
    return lambda nlp: Tokenizer(nlp.vocab)


registry.tokenizers.register(_PLACEHOLDER, func=_placeholder_tokenizer)


def tokenizer_like(model: Tokenizer, vocab: Any) -> Tokenizer:
    """A tokenizer with `model`'s rules and compiled patterns, on another vocabulary."""
    return Tokenizer(vocab, rules=model.rules, prefix_search=model.prefix_search, suffix_search=model.suffix_search,
                     infix_finditer=model.infix_finditer, token_match=model.token_match, url_match=model.url_match)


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
