"""The dialogue-act classifier is shipped trained, and is the model its data and code make (issue 19 item 33).

It used to be trained on first use: a fresh install's first chat reply took 42-47 s with no notice.
Now the trained model is package data (`graphbuilder/dialogue_acts/model`), and these tests keep
it honest: when the labelled turns, the lexicon the made instructions come from, or the trainer
change, the digest stored beside the model no longer matches and `make acts` retrains it.
"""

from __future__ import annotations

import glob
import tomllib
from pathlib import Path

import pytest
from paths import ROOT

from graphbuilder import acts, train_acts


def test_the_shipped_act_model_is_the_one_its_training_data_and_code_make() -> None:
    stored = train_acts.saved_digest()
    assert stored is not None, f"no {train_acts.DIGEST} in {train_acts.MODEL}; train it with {train_acts.RETRAIN}"
    assert stored == train_acts.training_digest(), (
        f"{train_acts.MODEL} was trained from other data or code than what is here now (the labelled turns in "
        f"graphbuilder/dialogue_acts/train.yaml, the lexicon, or graphbuilder/train_acts.py changed): retrain it "
        f"with {train_acts.RETRAIN} and commit the model it writes")


def test_the_act_model_is_package_data() -> None:
    package = ROOT / "graphbuilder"
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    patterns = config["tool"]["setuptools"]["package-data"]["graphbuilder"]
    shipped = {Path(p) for pattern in patterns for p in glob.glob(pattern, root_dir=package)}
    model = {p.relative_to(package) for p in train_acts.MODEL.rglob("*") if p.is_file()}
    assert model and model <= shipped, sorted(map(str, model - shipped))
    assert {p.relative_to(package) for p in (package / "dialogue_acts").glob("*.yaml")} <= shipped


def test_the_first_turn_reads_the_shipped_model_and_trains_nothing(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_training(*args: object, **kwargs: object) -> None:
        raise AssertionError("the act classifier was trained at use time")

    monkeypatch.setattr(train_acts, "train", no_training)
    monkeypatch.setattr(train_acts, "train_ensemble", no_training)
    acts.classifier.cache_clear()
    try:
        scores = acts.score_text("undo that")
    finally:
        acts.classifier.cache_clear()
    assert max(scores, key=lambda act: scores[act]) == "undo"
    assert sum(scores.values()) == pytest.approx(1.0, abs=1e-3)


def test_a_missing_act_model_says_how_to_train_it(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setattr(acts, "MODEL", tmp_path / "model")
    acts.classifier.cache_clear()
    try:
        with pytest.raises(acts.ModelMissing, match=r"make acts"):
            acts.classifier()
    finally:
        acts.classifier.cache_clear()


def test_the_classifier_reads_with_the_tokens_and_scores_it_was_trained_on() -> None:
    # the shipped classifier borrows the chat pipeline's compiled tokenizer rules instead of building
    # English's again; its tokens, word norms and so its scores must be what a plain load gives
    import spacy
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from graphbuilder.act_data import load_turns
    from graphbuilder.acts import classifier
    from graphbuilder.train_acts import MODEL, Ensemble, featurise

    shared, plain = classifier(), Ensemble.from_disk(MODEL)
    english = spacy.blank("en")

    def same(text: str) -> None:
        words = featurise(text)
        got = shared.nlp.make_doc(words)
        assert [(t.text, t.norm_) for t in got] == [(t.text, t.norm_) for t in english.make_doc(words)]
        a, b = shared.scores(words), plain.scores(words)
        assert a.keys() == b.keys() and all(abs(a[k] - b[k]) < 1e-9 for k in a), text

    for text in [t.text for t in load_turns("train")[::5]] + ["colour it in, don't gonna", "cos I realise it"]:
        same(text)

    @settings(max_examples=60, deadline=None)
    @given(st.text(alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=40))
    def any_text(text: str) -> None:
        same(text)

    any_text()
