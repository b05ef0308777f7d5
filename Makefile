# Quick start: `make chat` (the main job) and `make test` (all tests).
# Both create .venv and install the project into it on first use.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: chat test lint typecheck bench clean

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

# Until the chat exists (issue 5), `make chat` runs what exists end to end on the default
# (office) world: an instruction in English -> `igl translate` -> a program -> `igl run` in the
# simulator, with a rerun recording; then the seed's get-coffee program in its own world.
SAY ?= uh go to the kitchen and take a picture of the barista, then come back to the hallway and say I'm back
chat: $(STAMP)
	@echo "The teaching chat is not built yet (issue 5); running what exists, end to end."
	@mkdir -p runs
	$(BIN)/igl translate --world office "$(SAY)" > runs/chat-demo.ig
	@cat runs/chat-demo.ig
	$(BIN)/igl run runs/chat-demo.ig --world office
	$(BIN)/igl run corpus/programs/getcoffee.ig --world coffee --quiet

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy
	$(BIN)/python -m pytest -q

bench: $(STAMP)
	$(BIN)/python -m benchmarks

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis
