# dlcrunner: `make run` and `make test` each work alone on a fresh machine.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
OUT ?= results/demo

.PHONY: run study test bench bench-scale lint docs clean clean-cache

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev,docs]'
	@# compile the numba kernel once for this machine (a minute or two; cached by the kernel's source)
	$(BIN)/dlc sim --wind-speed 8 --duration 2 -o $(VENV)/warm-up.parquet
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/dlc run dlc_tables/demo.csv -o $(OUT)
	$(BIN)/dlc report $(OUT) -o $(OUT)/report.html --markdown $(OUT)/summary.md
	@echo "demo campaign results: $(OUT)/ (jobs, stats, ldd, del, kpi, paired_kpi, event_*, lifetime, extremes, comparison .parquet)"
	@echo "report: $(OUT)/report.html (summary for CI: $(OUT)/summary.md)"

study: $(STAMP)  # the study's Figs. 9-11 case and its design levers: 240 jobs
	$(BIN)/dlc run dlc_tables/study.csv -o results/study
	$(BIN)/dlc report results/study -o results/study/report.html --markdown results/study/summary.md
	@echo "study results: results/study/ (report: results/study/report.html)"

test: $(STAMP)
	$(BIN)/python -m pytest -q

bench: $(STAMP)
	$(BIN)/python benchmarks/run.py

bench-scale: $(STAMP)  # the dlc process per job at 10 000 and 100 000 jobs (hours): DLC_BENCH_SCALE_JOBS=1000 for less;
	@# SYNTHETIC=100000: the aggregation alone of 100 000 synthetic parts (minutes) instead of the campaigns
	DLC_BENCH_SCALE_SYNTHETIC=$(SYNTHETIC) $(BIN)/python benchmarks/run.py scale

lint: $(STAMP)
	$(BIN)/ruff check dlcrunner tests tools benchmarks

docs: $(STAMP)  # the site from docs/ into site/; a broken link or a stale generated page fails
	$(BIN)/python tools/generated_docs.py --check
	$(BIN)/mkdocs build --strict

clean-cache:  # compiled kernels (keyed by the kernel source) and __pycache__
	rm -rf "$${DLCRUNNER_CACHE_DIR:-$${XDG_CACHE_HOME:-$$HOME/.cache}/dlcrunner}"
	find dlcrunner -name __pycache__ -type d -prune -exec rm -rf {} +

clean: clean-cache
	rm -rf $(VENV) results site .pytest_cache
