"""The dialogue act of a turn, as a spaCy component: `doc.cats` holds a score for each act.

`igl_dialogue_act` runs first in the pipeline, on the teacher's words as typed (before
normalisation drops "no," and "actually", which are what a correction is made of), and its
scores travel with the Doc through the components that rewrite it.  The scores come from a
small trained `textcat` (see `train_acts.py`); which act the chat then takes, with the pending
question and the task in view, is the dialogue's decision (`dialogue/understand.py`).

The classifier is trained from `dialogue_acts/train.yaml` on first use (three seeds, about half a minute) and
kept in the user's cache folder under a key made of the data and spaCy's version, so a
changed training file or a new spaCy retrains it and nothing stale is ever read.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
from functools import cache
from pathlib import Path

from spacy.language import Language
from spacy.tokens import Doc

from .act_data import FOLDER
from .train_acts import Ensemble, featurise, train_ensemble

SCORES = "igl_act_scores"


def _key() -> str:
    from spacy import about

    digest = hashlib.sha256((FOLDER / "train.yaml").read_bytes())
    digest.update(about.__version__.encode())
    digest.update(Path(__file__).with_name("train_acts.py").read_bytes())
    digest.update(Path(__file__).with_name("lexicon.yaml").read_bytes())  # the made instructions use its verbs
    return digest.hexdigest()[:16]


def _cache_dir() -> Path:
    if os.environ.get("IGL_CACHE"):
        return Path(os.environ["IGL_CACHE"])
    from platformdirs import user_cache_dir

    return Path(user_cache_dir("igl-robot"))


@cache
def classifier() -> Ensemble:
    """The trained textcat ensemble: from the cache, or trained now and cached (atomically)."""
    from .act_data import load_turns

    target = _cache_dir() / f"dialogue-acts-{_key()}"
    if (target / "meta.json").exists():
        try:
            return Ensemble.from_disk(target)
        except Exception:  # a broken cache entry is retrained, not trusted
            shutil.rmtree(target, ignore_errors=True)
    model = train_ensemble(load_turns("train"))
    target.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(dir=target.parent, prefix=".training-"))
    model.to_disk(scratch)
    try:
        scratch.rename(target)
    except OSError:  # another process got there first: theirs is the same model
        shutil.rmtree(scratch, ignore_errors=True)
    return model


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
