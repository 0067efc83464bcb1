# phototri -- every target builds on .venv, created from pinned versions (requirements.txt).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
# The generator's output must not depend on Python's string-hash seed; the seed is left
# free here (tests/test_generated.py regenerates with another one), so a hash-order
# dependence shows up instead of being pinned away.
GEN    := $(PY) -m phototri.templates.render
CWARN  := -Wall -Wextra -Wpedantic -Werror

.PHONY: install generate check-generated check-c test demo embed bench docs clean

install: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check -r requirements.txt
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	$(VENV)/bin/phototri build > /dev/null  # compile the C kernels for casadi.external now
	touch $@

generate: $(STAMP)
	$(GEN) --out generated

check-generated: $(STAMP)
	$(GEN) --check generated

# The generated C compiles clean as C99 (gcc and clang) and as C++, file by file and as one
# translation unit (a unity build: the shared helpers are defined once).
check-c:
	@for f in generated/c/*.c; do \
	  gcc -std=c99 $(CWARN) -c $$f -o /dev/null || exit 1; \
	  clang -std=c99 $(CWARN) -c $$f -o /dev/null || exit 1; \
	  g++ -x c++ $(CWARN) -c $$f -o /dev/null || exit 1; \
	  gcc -std=c99 -mavx $(CWARN) -c $$f -o /dev/null || exit 1; \
	  clang -std=c99 -mavx $(CWARN) -c $$f -o /dev/null || exit 1; \
	  g++ -x c++ -mavx $(CWARN) -c $$f -o /dev/null || exit 1; \
	done; \
	mkdir -p build && cat generated/c/*.c > build/unity.c; \
	for cc in "gcc -std=c99" "gcc -std=c99 -mavx" "clang -std=c99 -mavx" "g++ -x c++"; do \
	  $$cc $(CWARN) -I generated/c -c build/unity.c -o /dev/null || exit 1; \
	done; echo "generated/c compiles clean (gcc and clang -std=c99, g++; also with -mavx; also as one translation unit) with $(CWARN)"

test: $(STAMP)
	$(PY) -m pytest

# The main job: adjust the bundled example (the paper's first strip, simulated) by the
# developed method and print the report (its global test fails: the simulated lens distortion
# is not in the model, and the method holds the relative orientations exact); then the
# remedy for the first, the strip with its k1 self-calibrated by the bundle.
demo: $(STAMP)
	$(VENV)/bin/phototri adjust examples/paper-1 -o build/demo-paper-1 --print-report
	@echo "== the remedy: the same strip with the lens's k1 estimated (self-calibrating bundle) =="
	$(VENV)/bin/phototri adjust examples/paper-1-self-calibration -o build/demo-paper-1-self-calibration \
	  --method bundle --print-report

# The benchmarks (docs/benchmarks.md): installs the optional peers (the bench extra) into
# .venv, runs every script and writes their tables to build/bench/ as well as stdout.
# Slow (tens of minutes); no test depends on it.
BENCH_SIZES ?= 4,40,400,1600
bench: $(STAMP)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --no-build-isolation -e '.[bench]'
	mkdir -p build/bench
	$(PY) bench/kernels_c.py --reps 31 | tee build/bench/kernels_c.md
	$(PY) bench/trig_share.py | tee build/bench/trig_share.md
	$(PY) bench/kernels_py.py | tee build/bench/kernels_py.md
	$(PY) bench/adjust.py --sizes $(BENCH_SIZES) --reps 3 --reps-large 3 --ipopt-max 400 \
	  --json build/bench/adjust.json | tee build/bench/adjust.md
	$(PY) bench/factorisation.py | tee build/bench/factorisation.md
	$(PY) bench/self_calibration.py --seeds 10 | tee build/bench/self_calibration.md
	$(PY) bench/uav_block.py | tee build/bench/uav_block.md
	$(PY) bench/pycolmap_uav.py --reps 11 | tee build/bench/pycolmap_uav.md
	$(PY) bench/normal_route.py | tee build/bench/normal_route.md
	$(PY) bench/gnss.py | tee build/bench/gnss.md

# The embedding example on the generated C kernels.
embed:
	$(MAKE) --no-print-directory -C examples/embed_c run

# The documentation site (mkdocs.yml): MkDocs and Material from requirements-docs.txt into
# .venv, MathJax from the npm registry at the version of docs/site/package-lock.json (npm
# ci checks its hash), served from the site itself. README.md, docs/ and generated/docs/
# are laid out in build/site-src/ as in the repository, so their relative links hold on
# both; `--strict`: a broken link or anchor, or a page left out of the navigation, fails.
DOCS_STAMP := $(VENV)/.docs-installed
MATHJAX    := build/npm/node_modules/mathjax/es5

$(DOCS_STAMP): $(STAMP) requirements-docs.txt
	$(VENV)/bin/pip install --quiet --disable-pip-version-check -r requirements.txt -r requirements-docs.txt
	touch $@

$(MATHJAX)/tex-svg.js: docs/site/package.json docs/site/package-lock.json
	@command -v npm >/dev/null || { echo "make docs: npm is missing (Debian: apt-get install npm)"; exit 1; }
	mkdir -p build/npm && cp docs/site/package.json docs/site/package-lock.json build/npm/
	npm ci --prefix build/npm --no-audit --no-fund --ignore-scripts
	touch $@

docs: $(DOCS_STAMP) $(MATHJAX)/tex-svg.js
	rm -rf build/site-src build/site
	mkdir -p build/site-src/generated build/site-src/assets/mathjax
	cp README.md build/site-src/
	cp -R docs build/site-src/docs
	cp -R generated/docs build/site-src/generated/docs
	cp $(MATHJAX)/tex-svg.js build/site-src/assets/mathjax/
	cp -R $(MATHJAX)/input $(MATHJAX)/ui $(MATHJAX)/a11y $(MATHJAX)/sre \
	  build/site-src/assets/mathjax/
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --quiet --config-file mkdocs.yml
	@echo "the site is in build/site/ (open build/site/index.html)"

clean:
	rm -rf $(VENV) build *.egg-info examples/embed_c/embed
