# `make demo` and `make test` do all the set-up themselves on a fresh machine.
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.setup-done
DEMO_SCENE := examples/merom_1_ep0.json

.PHONY: setup demo video test lint bench clean

$(STAMP): pyproject.toml scripts/setup.sh
	bash scripts/setup.sh

setup: $(STAMP)

demo: $(STAMP)
	$(BIN)/tidyscene tidy $(DEMO_SCENE) -o out/demo_plan.json --report out/demo_report.html --plot out/demo_plan.png

# The demo plan carried out by the simulated robot: out/demo_run/ with run.mp4 and report.html.
video: demo
	$(BIN)/tidyscene execute out/demo_plan.json -o out/demo_run --video

test: $(STAMP)
	$(BIN)/ruff check src tests scripts
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff check src tests scripts
	$(BIN)/ruff format --check src tests scripts

clean:
	rm -rf out .pytest_cache
