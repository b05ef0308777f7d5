# Quick start: `make chat` (the main job) and `make test` (all tests).
# Both create .venv and install the project into it on first use.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: chat demo test bench clean screenshots screenshot-driver acts

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

# The main job: teach the robot a task in conversation, in the default (office) world.
chat: $(STAMP)
	$(BIN)/igl chat --world office

# What runs end to end without a person: English -> igl translate -> igl run, then get-coffee.
SAY ?= uh go to the kitchen and take a picture of the barista, then come back to the hallway and say I'm back
demo: $(STAMP)
	@mkdir -p runs
	$(BIN)/igl translate --world office "$(SAY)" > runs/demo.ig
	@cat runs/demo.ig
	$(BIN)/igl run runs/demo.ig --world office
	$(BIN)/igl run corpus/programs/getcoffee.ig --world coffee --quiet

# The recordings as a person sees them in rerun's own viewer (1600x1000, headless, software rendering):
# a shot mid-run and one at the end of the README's demo, of the get-coffee program and of a 13-step task with an
# if and a while (docs/screenshots/inputs/morning_round.ig), and two of the chat's teaching recording (a lesson
# read from docs/screenshots/inputs/lesson.txt: the task with its while loop, and the view after the save), in
# docs/screenshots.
# The tool is the project's own: sim/screenshot.py (`$(BIN)/python -m sim.screenshot --help`).
# It needs one thing that is not a Python package: Mesa's software Vulkan driver (lavapipe), the Debian
# package mesa-vulkan-drivers, because rerun's viewer does not start headless on OpenGL.  When the driver
# is missing, `make screenshots` installs it with apt-get (as root) and says so before it does.
SHOT  := $(BIN)/python -m sim.screenshot
SHOTS := docs/screenshots
screenshot-driver: $(STAMP)
	@$(SHOT) --find-driver >/dev/null 2>&1 || { \
	  echo "make screenshots: installing Mesa's software Vulkan driver, the Debian package mesa-vulkan-drivers (apt-get, as root)"; \
	  apt-get update -qq && apt-get install -y -qq mesa-vulkan-drivers >/dev/null; }
	@echo "make screenshots: rendering with $$($(SHOT) --find-driver)"

screenshots: $(STAMP) screenshot-driver
	@mkdir -p runs $(SHOTS)
	$(BIN)/igl translate --world office "$(SAY)" > runs/demo.ig
	$(BIN)/igl run runs/demo.ig --world office --quiet --rrd runs/demo.rrd
	$(BIN)/igl run corpus/programs/getcoffee.ig --world coffee --quiet --rrd runs/getcoffee.rrd
	$(SHOT) runs/demo.rrd $(SHOTS)/demo-mid.png --at 14
	$(SHOT) runs/demo.rrd $(SHOTS)/demo-end.png --at end
	$(SHOT) runs/getcoffee.rrd $(SHOTS)/getcoffee-mid.png --at 12
	$(SHOT) runs/getcoffee.rrd $(SHOTS)/getcoffee-end.png --at end
	$(BIN)/igl run $(SHOTS)/inputs/morning_round.ig --world office --quiet --rrd runs/round.rrd
	$(SHOT) runs/round.rrd $(SHOTS)/round-mid.png --at 30
	$(SHOT) runs/round.rrd $(SHOTS)/round-end.png --at end
	rm -rf runs/teach-home
	IGL_HOME=$(CURDIR)/runs/teach-home $(BIN)/igl chat --world office --script $(SHOTS)/inputs/lesson.txt > runs/teach.txt
	cp runs/teach-home/sessions/*.rrd runs/teach.rrd
	$(SHOT) runs/teach.rrd $(SHOTS)/teach-mid.png --at 8
	$(SHOT) runs/teach.rrd $(SHOTS)/teach-end.png --at end

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy
	$(BIN)/python -m pytest -q -n 2 --dist loadgroup --durations=12

# Retrain the dialogue-act classifier after changing its data (graphbuilder/dialogue_acts/train.yaml, the
# lexicon) or its trainer; the model is shipped in graphbuilder/dialogue_acts/model, so commit what this writes.
# `make test` fails (tests/test_acts_model.py) while the shipped model is not the one they make.
acts: $(STAMP)
	$(BIN)/python -m graphbuilder.train_acts

bench: $(STAMP)
	$(BIN)/python -m benchmarks

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis
