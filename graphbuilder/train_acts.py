"""Train the dialogue-act classifier (a spaCy `textcat`) from `dialogue_acts/train.yaml`.

    python -m graphbuilder.train_acts          # train, save to dialogue_acts/model, score the held-out split

It is a bag-of-words text classifier over words and word pairs, small enough to keep in the
repository (about a megabyte) and trained on CPU in seconds; the rules in `acts.py` read step
references and values, and this reads what rules do not generalise to: the many ways of
saying "take that back" or "that'll be all".  Training is seeded, so the same data gives the
same weights.
"""

from __future__ import annotations

import argparse
import random
from pathlib import Path

from .act_data import ACTS, FOLDER, LabelledTurn, load_turns

MODEL = FOLDER / "model"
CONFIG = {"threshold": 0.5, "model": {"@architectures": "spacy.TextCatBOW.v3", "exclusive_classes": True,
                                       "ngram_size": 2, "no_output_layer": False, "length": 2**14}}


def featurise(text: str) -> str:
    """What the classifier reads: the turn in lower case, apostrophes made plain."""
    return " ".join(text.lower().replace("’", "'").split())


def train(turns: list[LabelledTurn], epochs: int = 30, seed: int = 0) -> object:
    import spacy
    from spacy.training import Example
    from spacy.util import fix_random_seed, minibatch

    fix_random_seed(seed)
    nlp = spacy.blank("en")
    textcat = nlp.add_pipe("textcat", config=CONFIG)
    for act in ACTS:
        textcat.add_label(act)  # type: ignore[attr-defined]
    examples = [Example.from_dict(nlp.make_doc(featurise(t.text)),
                                  {"cats": {a: float(a == t.act) for a in ACTS}}) for t in turns]
    optimizer = nlp.initialize(lambda: examples)
    rng = random.Random(seed)
    for _ in range(epochs):
        rng.shuffle(examples)
        for batch in minibatch(examples, size=16):
            nlp.update(batch, sgd=optimizer, drop=0.1)
    return nlp


def score(nlp: object, turns: list[LabelledTurn]) -> dict[str, dict[str, float]]:
    """Per-act precision, recall and F1, and the accuracy over all turns."""
    predicted = [max((doc.cats.items()), key=lambda kv: kv[1])[0]  # type: ignore[attr-defined]
                 for doc in nlp.pipe([featurise(t.text) for t in turns])]  # type: ignore[attr-defined]
    table: dict[str, dict[str, float]] = {}
    for act in ACTS:
        tp = sum(p == act and t.act == act for p, t in zip(predicted, turns, strict=True))
        fp = sum(p == act and t.act != act for p, t in zip(predicted, turns, strict=True))
        fn = sum(p != act and t.act == act for p, t in zip(predicted, turns, strict=True))
        precision = tp / (tp + fp) if tp + fp else 0.0
        recall = tp / (tp + fn) if tp + fn else 0.0
        f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
        table[act] = {"precision": precision, "recall": recall, "f1": f1, "support": float(tp + fn)}
    table["all"] = {"accuracy": sum(p == t.act for p, t in zip(predicted, turns, strict=True)) / len(turns)}
    return table


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Train the dialogue-act classifier and score the held-out split.")
    parser.add_argument("--out", type=Path, default=MODEL)
    args = parser.parse_args(argv)
    nlp = train(load_turns("train"))
    nlp.to_disk(args.out)  # type: ignore[attr-defined]
    for split in ("train", "heldout"):
        table = score(nlp, load_turns(split))  # type: ignore[arg-type]
        print(f"{split}: accuracy {table['all']['accuracy']:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
