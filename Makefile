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

.PHONY: install generate check-generated check-c test demo embed clean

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

# The generated C compiles clean as C99 (gcc and clang) and as C++.
check-c:
	@for f in generated/c/*.c; do \
	  gcc -std=c99 $(CWARN) -c $$f -o /dev/null || exit 1; \
	  clang -std=c99 $(CWARN) -c $$f -o /dev/null || exit 1; \
	  g++ -x c++ $(CWARN) -c $$f -o /dev/null || exit 1; \
	done; echo "generated/c compiles clean (gcc and clang -std=c99, g++) with $(CWARN)"

test: $(STAMP)
	$(PY) -m pytest

# The main job: adjust the bundled example (the paper's first strip, simulated) by the
# developed method and print the report.
demo: $(STAMP)
	$(VENV)/bin/phototri adjust examples/paper-1 -o build/demo-paper-1 --print-report

# The embedding example on the generated C kernels.
embed:
	$(MAKE) --no-print-directory -C examples/embed_c run

clean:
	rm -rf $(VENV) build *.egg-info examples/embed_c/embed
