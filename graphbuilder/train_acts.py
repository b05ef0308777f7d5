"""Train the dialogue-act classifier (a spaCy `textcat`) from `dialogue_acts/train.yaml`.

    python -m graphbuilder.train_acts          # train, save to dialogue_acts/model, score both splits (make acts)
    python -m graphbuilder.train_acts --check  # is the saved model the one its data and this code make?

It is spaCy's ensemble text classifier (words and word pairs, plus a small CNN over word
shapes and affixes), trained on CPU in about ten seconds a seed; three seeds are averaged
(`Ensemble`).  The trained model is shipped with the package (`dialogue_acts/model`), so no
one waits for training when they first talk to the robot; beside it, `trained-from.json`
holds the digest of what made it (the labelled turns, the made instructions, this file), and
a test fails when they drift apart.  The rules in `dialogue/understand.py` read step
references and values; this reads what rules do not generalise to: the many ways of saying
"take that back" or "that'll be all".  Training is seeded, so the same data gives the same weights.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import random
import shutil
import sys
from pathlib import Path
from typing import Any

from .act_data import ACTS, FOLDER, LabelledTurn, load_turns

MODEL = FOLDER / "model"
WIDTH = 64
CONFIG = {"threshold": 0.5, "model": {
    "@architectures": "spacy.TextCatEnsemble.v2",
    # words and word pairs ...
    "linear_model": {"@architectures": "spacy.TextCatBOW.v3", "exclusive_classes": True, "ngram_size": 2,
                     "no_output_layer": False, "length": 2**14},
    # ... and a small CNN over word shapes and affixes, so "finished" reads like "finish" and "undoo" like "undo"
    "tok2vec": {"@architectures": "spacy.Tok2Vec.v2",
                "embed": {"@architectures": "spacy.MultiHashEmbed.v2", "width": WIDTH,
                          "attrs": ["NORM", "PREFIX", "SUFFIX", "SHAPE"], "rows": [5000, 1000, 2500, 500],
                          "include_static_vectors": False},
                "encode": {"@architectures": "spacy.MaxoutWindowEncoder.v2", "width": WIDTH, "window_size": 1,
                           "maxout_pieces": 3, "depth": 2}}}}


def featurise(text: str) -> str:
    """What the classifier reads: the turn in lower case, apostrophes made plain."""
    return " ".join(text.lower().replace("’", "'").split())


PLACES = ["kitchen", "lab", "office", "hallway", "door", "desk", "window", "elevator", "lobby", "printer", "stairs",
          "fridge", "sofa", "reception", "meeting room", "front door", "charging station", "corner", "table", "wall"]
SAYINGS = ["hello", "good morning", "I'm here", "excuse me", "coffee is ready", "all clear", "see you later",
           "watch out", "thank you", "on my way", "the meeting starts now", "sorry"]
FILLERS = ["", "", "", "uh ", "um ", "ok ", "so ", "now ", "please ", "could you ", "can you please ", "and then ",
           "then ", "next ", "alright ", "right so ", "i want you to ", "go ahead and "]


def synthetic_instructions(count: int = 300, seed: int = 0) -> list[LabelledTurn]:
    """Instructions made from the builder's own lexicon: every verb it knows, in the shapes people use.

    The hand-written turns have few instructions for the variety of them (any verb, any place,
    any number); these give the classifier the prior that a turn led by an action verb is an
    instruction.  They are made, not collected, so they cannot leak the held-out split.
    """
    from .lexicon import lexicon

    lex = lexicon()
    rng = random.Random(seed)
    moves = sorted(lex.verbs["move"] - {"back", "reverse", "return", "follow", "keep", "get", "run", "come"})
    turns = sorted(lex.verbs["turn"])
    waits = sorted(lex.verbs["wait"] - {"sit", "idle", "hold"})
    says = sorted(lex.verbs["say"] - {"ask", "greet"})
    photo = sorted(lex.photo_nouns)
    units = ["feet", "meters", "metres", "foot", "meter", "yards", "steps"]
    shapes = [
        lambda: f"{rng.choice(moves)} {rng.choice(['forward', 'ahead', 'straight', 'back', 'left', 'right'])} "
                f"{rng.choice(['two', 'three', '1', '5', 'ten', 'a couple of', 'four'])} {rng.choice(units)}",
        lambda: f"{rng.choice(moves)} to the {rng.choice(PLACES)}",
        lambda: f"{rng.choice(turns)} {rng.choice(['left', 'right', 'around'])}",
        lambda: f"{rng.choice(turns)} {rng.choice(['left', 'right'])} {rng.choice(['30', '45', 'ninety', '180', '15'])}"
                f" degrees",
        lambda: f"take a {rng.choice(photo)}" + rng.choice(["", " of the " + rng.choice(PLACES)]),
        lambda: f"{rng.choice(says)} {rng.choice(SAYINGS)}",
        lambda: f"{rng.choice(waits)} {rng.choice(['five', '10', 'two', 'thirty', 'a few'])} seconds",
        lambda: f"face {rng.choice(['north', 'south', 'east', 'west'])}",
        lambda: f"{rng.choice(moves)} forward until you {rng.choice(['see', 'reach', 'spot'])} the "
                f"{rng.choice(PLACES)}",
        lambda: f"if you see the {rng.choice(PLACES)} {rng.choice(says)} {rng.choice(SAYINGS)}",
        lambda: f"{rng.choice(moves)} to the {rng.choice(PLACES)} and take a {rng.choice(photo)}",
        lambda: f"{rng.choice(turns)} {rng.choice(['left', 'right'])} then {rng.choice(moves)} forward "
                f"{rng.choice(['two', '3', 'six'])} {rng.choice(units)}",
        lambda: f"back up {rng.choice(['a bit', 'two feet', 'a meter', 'three steps'])}",
        lambda: f"keep {rng.choice(['going', 'driving', 'moving'])} until you hit the wall",
    ]
    out: dict[str, LabelledTurn] = {}
    while len(out) < count:
        text = rng.choice(FILLERS) + rng.choice(shapes)()
        out.setdefault(text, LabelledTurn(text=text, act="instruction"))
    return list(out.values())


def train(turns: list[LabelledTurn], epochs: int = 15, seed: int = 0) -> object:
    import spacy
    from spacy.training import Example
    from thinc.api import fix_random_seed

    fix_random_seed(seed)
    nlp = spacy.blank("en")
    textcat = nlp.add_pipe("textcat", config=CONFIG)
    for act in ACTS:
        textcat.add_label(act)  # type: ignore[attr-defined]
    examples = [Example.from_dict(nlp.make_doc(featurise(t.text)),
                                  {"cats": {a: float(a == t.act) for a in ACTS}}) for t in turns]
    examples += [Example.from_dict(nlp.make_doc(featurise(t.text)),
                                   {"cats": {a: float(a == t.act) for a in ACTS}}) for t in synthetic_instructions()]
    optimizer = nlp.initialize(lambda: examples)
    rng = random.Random(seed)
    for _ in range(epochs):
        rng.shuffle(examples)
        for start in range(0, len(examples), 16):
            nlp.update(examples[start:start + 16], sgd=optimizer, drop=0.2)
    return nlp


SEEDS = (0, 1, 2)
DIGEST = "trained-from.json"
RETRAIN = "make acts (or: python -m graphbuilder.train_acts)"


class Ensemble:
    """Classifiers trained alike from different seeds, their scores averaged.

    One seeded model is reproducible but not stable: adding a few lines of training data
    reshuffles it, and turns near a boundary ("forget it", "what do you have") flip act.  The
    mean of three is steadier and better on the held-out split (about 92% against 90%).
    The three are components of one pipeline (`seed-0`, ...), so a turn is tokenised once and
    loading builds one tokenizer, not three.
    """

    def __init__(self, nlp: Any) -> None:
        self.nlp = nlp
        self.members = [pipe for _, pipe in nlp.pipeline]

    @classmethod
    def of(cls, members: list[Any]) -> Ensemble:
        """The seeds' separately trained pipelines as one."""
        import spacy

        nlp = spacy.blank("en")
        for seed, member in zip(SEEDS, members, strict=True):
            nlp.add_pipe("textcat", name=f"seed-{seed}", source=member)
        return cls(nlp)

    def scores(self, text: str) -> dict[str, float]:
        doc = self.nlp.make_doc(text)
        total: dict[str, float] = {}
        for member in self.members:
            for act, value in member(doc).cats.items():
                total[act] = total.get(act, 0.0) + value / len(self.members)
        return total

    def to_disk(self, path: Path) -> None:
        """Saved with its weights in half precision: half the size in the repository, and no turn's act changes
        (the scores move by at most 0.001 on the 2,180 labelled and corpus turns)."""
        import numpy

        for _, pipe in self.nlp.pipeline:
            for node in pipe.model.walk():
                for name in node.param_names:
                    if node.has_param(name):
                        node.set_param(name, node.get_param(name).astype(numpy.float16))
        self.nlp.meta["spacy_version"] = ">=3.8,<3.9"  # what pyproject.toml allows: the textcat is the same
        self.nlp.to_disk(path, exclude=["tokenizer"])  # the tokenizer is English's own, built from the config
        _widen(self.nlp)

    @classmethod
    def from_disk(cls, path: Path) -> Ensemble:
        import spacy

        return cls(_widen(spacy.load(path, exclude=["tokenizer"])))


def _widen(nlp: Any) -> Any:
    """Weights back in single precision, the type thinc computes in."""
    import numpy

    for _, pipe in nlp.pipeline:
        for node in pipe.model.walk():
            for name in node.param_names:
                if node.has_param(name) and node.get_param(name).dtype != numpy.float32:
                    node.set_param(name, node.get_param(name).astype(numpy.float32))
    return nlp


def train_ensemble(turns: list[LabelledTurn]) -> Ensemble:
    return Ensemble.of([train(turns, seed=seed) for seed in SEEDS])


def training_digest() -> str:
    """What the model is made of: every labelled turn it learns (the written ones and the made instructions,
    so a change in the lexicon counts too), the acts it tells apart, and this file's code."""
    turns = [[t.text, t.act] for t in load_turns("train") + synthetic_instructions()]
    digest = hashlib.sha256(json.dumps([list(ACTS), turns], ensure_ascii=False).encode())
    digest.update(Path(__file__).read_bytes())
    return digest.hexdigest()


def saved_digest(path: Path = MODEL) -> str | None:
    try:
        return str(json.loads((path / DIGEST).read_text(encoding="utf-8"))["digest"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def save(model: Ensemble, path: Path, digest: str) -> None:
    """Written beside the old model and then swapped in, so an interrupted training leaves the old one whole."""
    from spacy import about

    fresh = path.with_name(f".{path.name}-new")
    old = path.with_name(f".{path.name}-old")
    for scratch in (fresh, old):
        shutil.rmtree(scratch, ignore_errors=True)
    model.to_disk(fresh)
    (fresh / DIGEST).write_text(json.dumps({"digest": digest, "spacy": about.__version__}, indent=1) + "\n",
                                encoding="utf-8")
    if path.exists():
        path.rename(old)
    fresh.rename(path)
    shutil.rmtree(old, ignore_errors=True)


def score(model: Ensemble, turns: list[LabelledTurn]) -> dict[str, dict[str, float]]:
    """Per-act precision, recall and F1, and the accuracy over all turns."""
    predicted = [max(model.scores(featurise(t.text)).items(), key=lambda kv: kv[1])[0] for t in turns]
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
    parser.add_argument("--out", type=Path, default=MODEL, help="where to save the trained pipeline")
    parser.add_argument("--check", action="store_true",
                        help="only say whether the saved model is the one its data and code make (exit 1 if not)")
    args = parser.parse_args(argv)
    digest = training_digest()
    if args.check:
        if saved_digest(args.out) == digest:
            print(f"{args.out}: made from the current training data and code")
            return 0
        print(f"{args.out}: not made from the current training data and code; retrain with {RETRAIN}",
              file=sys.stderr)
        return 1
    print(f"training the dialogue-act classifier: {len(SEEDS)} seeds, about ten seconds each", flush=True)
    save(train_ensemble(load_turns("train")), args.out, digest)
    model = Ensemble.from_disk(args.out)  # scored as it is shipped
    for split in ("train", "heldout"):
        table = score(model, load_turns(split))
        print(f"{split}: accuracy {table['all']['accuracy']:.3f}")
    print(f"saved to {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
