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

# Until the chat exists (issue 5), `make chat` runs the seed's get-coffee
# program end to end through what exists: check, canonical print, trace.
chat: $(STAMP)
	@echo "The teaching chat is not built yet; running the get-coffee program through the language tools."
	$(BIN)/igl check corpus/programs/getcoffee.ig
	$(BIN)/igl fmt corpus/programs/getcoffee.ig
	$(BIN)/igl trace corpus/programs/getcoffee.ig --input 1,1,1

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy
	$(BIN)/python -m pytest -q

bench: $(STAMP)
	$(BIN)/python -m benchmarks

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis
