# psl-harness: the commands a user types. CMake does the building; this file wraps it.
# See README.md for what each target does, experiments/README.md for how long the reproduce targets take on a
# 2-core machine.

BUILD_DIR ?= build
BUDGET    ?= quick
JOBS      ?= $(shell nproc)
PYTHON    ?= /usr/bin/python3
DB        ?= results/psl.db
BIN       := $(BUILD_DIR)/psl-harness

# The exact Debian 12 package list (cmake/README.md says why each one is here).
DEB_PACKAGES := \
  build-essential cmake pkg-config ccache git sqlite3 \
  libmujoco-dev libosmesa6-dev libompl-dev libpcl-dev libopencv-dev libtorch-dev libdnnl-dev \
  libopenblas0-openmp libeigen3-dev libcli11-dev libfmt-dev libyaml-cpp-dev \
  libsqlite3-dev libnanoflann-dev libgtest-dev libssl-dev nlohmann-json3-dev libcpp-httplib-dev \
  python3-matplotlib python3-numpy

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps configure build test ctest smoke grids-check test-slurm bench bench-peer peer-deps reproduce-table2 clean help

help:
	@echo "make deps | build | test | smoke | bench | reproduce-table2   (see README.md)"

# Idempotent: asks dpkg first, so it costs about a second when everything is installed.
deps:
	@missing=$$(for p in $(DEB_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing $$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $(DEB_PACKAGES); \
	else echo "make deps: all $(words $(DEB_PACKAGES)) Debian packages present"; fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD_DIR)/CMakeCache.txt

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

ctest: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The smoke grid runs every registered method on a few tasks at the `smoke` budget, in a scratch database.
smoke: build grids-check
	rm -rf $(BUILD_DIR)/smoke.db* $(BUILD_DIR)/checkpoints $(BUILD_DIR)/logs
	$(BIN) run experiments/smoke.yaml --budget smoke --db $(BUILD_DIR)/smoke.db
	$(BIN) run experiments/smoke.yaml --budget smoke --db $(BUILD_DIR)/smoke.db --expect-none
	$(BIN) status experiments/smoke.yaml --db $(BUILD_DIR)/smoke.db

# Every committed grid must load against the registries (names, keys, values); --dry-run writes nothing.
GRIDS := $(filter-out experiments/budgets.yaml,$(wildcard experiments/*.yaml))
grids-check: build
	@for g in $(GRIDS); do $(BIN) run $$g --dry-run --db $(BUILD_DIR)/grids-check.db > /dev/null || { echo "grid $$g does not load"; exit 2; }; done
	@echo "grids-check: all $(words $(GRIDS)) grids load"

test: deps ctest smoke

# The Slurm back end on a real one-node cluster (tests/slurm/README.md): installs slurm-wlm and munge from Debian
# when missing, starts munged, slurmctld and slurmd, runs the smoke grid and the fault tests through
# `run --backend slurm` and `collect`, and stops the cluster again (also on failure).
test-slurm: build
	BIN=$(BIN) tests/slurm/run_tests.sh

# Every speed figure at once (`bench all`, harness/bench/all.cc): the DrQ-v2 update beside PyTorch's (state and
# pixels), raw and env steps/s of RS-Lift / RS-Can / RS-NutAssembly, AIT* on RS-Can, vision pose errors; minutes.
bench: build peer-deps
	PSL_PYTHON=$(PYTHON) $(BIN) bench all

# Our DrQ-v2 state update against the PyTorch one (methods/rl/bench/drqv2_peer.py), alternating rounds, same
# machine and environment.
bench-peer: build peer-deps
	PSL_PYTHON=$(PYTHON) $(BIN) bench learn --peer --no-pixel --batches 256

# The PyTorch reference needs Debian's python3-torch; installed when $(PYTHON) cannot import torch.
peer-deps:
	@$(PYTHON) -c 'import torch' 2>/dev/null || { echo "make: installing python3-torch for the PyTorch reference"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq python3-torch; }

# Paper reproductions (owner: results). Each runs its grid at $(BUDGET) (quick by default; BUDGET=smoke for a
# minute-long check, BUDGET=paper needs GPUs or a cluster), then writes the table results/<grid>.md (ours beside
# the paper, with the max-over-evaluations column), the figures results/figures/<grid>/*.{png,pdf} and a page of
# first frames per method and task, results/figures/<grid>/rollouts/rollouts.md. The table and figures are written
# even when some cells failed; the exit status is then the run's.
.PHONY: reproduce-table1 reproduce-table3 reproduce-camera reproduce-timeout plots
define reproduce_grid
	@rc=0; $(BIN) run experiments/$(1).yaml --budget $(BUDGET) --db $(DB) || rc=$$?; \
	$(BIN) status experiments/$(1).yaml --budget $(BUDGET) --db $(DB) || true; \
	$(BIN) table experiments/$(1).yaml --budget $(BUDGET) --db $(DB) --max --out results/$(1).md || rc=$$?; \
	$(BIN) plot experiments/$(1).yaml --budget $(BUDGET) --db $(DB) --out results/figures/$(1) || rc=$$?; \
	$(BIN) rollouts experiments/$(1).yaml --budget $(BUDGET) --db $(DB) --out results/figures/$(1)/rollouts \
	  --width 240 --height 180 > /dev/null || rc=$$?; \
	echo "reproduce $(1) (budget $(BUDGET)): table results/$(1).md, figures results/figures/$(1)/, first frames" \
	  "results/figures/$(1)/rollouts/rollouts.md"; exit $$rc
endef

reproduce-table1: deps build
	$(call reproduce_grid,table1)

reproduce-table2: deps build
	$(call reproduce_grid,table2)

reproduce-table3: deps build
	$(call reproduce_grid,noise_ablation)

reproduce-camera: deps build
	$(call reproduce_grid,camera_ablation)

reproduce-timeout: deps build
	$(call reproduce_grid,timeout_ablation)

# Tables, figures and first frames again from what the store holds (no running), for every paper grid with results.
REPORT_GRIDS := table1 table2 noise_ablation camera_ablation timeout_ablation
plots: build
	@for g in $(REPORT_GRIDS); do \
	  $(BIN) table experiments/$$g.yaml --budget $(BUDGET) --db $(DB) --max --out results/$$g.md && \
	  $(BIN) plot experiments/$$g.yaml --budget $(BUDGET) --db $(DB) --out results/figures/$$g && \
	  $(BIN) rollouts experiments/$$g.yaml --budget $(BUDGET) --db $(DB) --out results/figures/$$g/rollouts \
	    --width 240 --height 180 > /dev/null \
	  || echo "plots: $$g skipped or incomplete (no results at budget $(BUDGET) in $(DB), or a replay failed)"; done

clean:
	rm -rf $(BUILD_DIR)
