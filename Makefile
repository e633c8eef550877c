PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: test plates gallery bench clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[dev]'
	$(BIN)/python -m compileall -q drafting constructions plates
	touch $(STAMP)

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/lint-imports
	$(BIN)/pytest -n auto

plates: $(STAMP)
	$(BIN)/monge build --all --format svg,pdf,png --out plates/out

gallery: $(STAMP)
	$(BIN)/monge build --all --jobs 2 --format png --dpi 40 --out plates/gallery
	$(BIN)/python tools/worksheet_preview.py plates/gallery 40
	$(BIN)/python tools/legibility_gallery.py plates/gallery/legibility

bench: $(STAMP)
	for b in benchmarks/bench_*.py; do $(BIN)/python $$b; done

clean:
	rm -rf $(VENV) plates/out
