# The two commands of the README: `make run` sets everything up and runs the main job,
# `make test` runs the tests. Both create .venv on first use.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: run test setup system-deps clean

$(BIN)/hilbench: pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -c constraints.txt -e ".[dev]"
	touch $@

setup: $(BIN)/hilbench

# Debian packages of the firmware, QEMU and rig tests (root or sudo; otherwise those tests skip).
system-deps:
	@bash tools/install-system-deps.sh

run: setup
	$(BIN)/hilbench run

# `make test` runs the suite on every core (pytest-xdist) and leaves out the tests marked slow;
# CI (.ci/run) sets HILBENCH_SLOW_TESTS=1 and runs those too.
TEST_MARKS := $(if $(filter 1,$(HILBENCH_SLOW_TESTS)),,-m "not slow")

test: setup system-deps
	$(BIN)/python -m pytest -n auto --dist worksteal $(TEST_MARKS)

clean:
	rm -rf $(VENV) build *.egg-info
