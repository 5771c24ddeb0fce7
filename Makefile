# `make demo` and `make test` do all the set-up themselves on a fresh machine: demo only what
# the default path needs (wheels, about a minute), test everything (every extra, ~10 min).
VENV := .venv
BIN := $(VENV)/bin
BASE := $(VENV)/.setup-base
STAMP := $(VENV)/.setup-done
DEMO_SCENE := examples/merom_1_ep0.json

.PHONY: setup setup-full demo video test lint bench clean

$(BASE): pyproject.toml scripts/setup.sh
	bash scripts/setup.sh

$(STAMP): pyproject.toml scripts/setup.sh
	bash scripts/setup.sh --full

setup: $(BASE)

setup-full: $(STAMP)

demo: $(BASE)
	$(BIN)/tidyscene tidy $(DEMO_SCENE) -o out/demo_plan.json --report out/demo_report.html --plot out/demo_plan.png

# The demo plan carried out by the simulated robot: out/demo_run/ with run.mp4 and report.html
# (the simulator is an extra: the full set-up installs it).
video: $(STAMP) demo
	$(BIN)/tidyscene execute out/demo_plan.json -o out/demo_run --video

test: $(STAMP)
	$(BIN)/ruff check src tests scripts benchmarks
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff check src tests scripts benchmarks
	$(BIN)/ruff format --check src tests scripts benchmarks

clean:
	rm -rf out .pytest_cache
