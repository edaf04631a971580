# Every target creates the virtual environment first when it is missing.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
# RESCO's simulator, SUMO 1.9.2 (its programs and its TraCI client), beside the venv:
# TUNER_SUMO_HOME=$(SUMO_192) runs tuner on it
SUMO_192 := .sumo/1.9.2/sumo

.PHONY: run test postgres-server xvfb smoke calibrate paper peers bench bench-tuning bench-cluster \
	bench-batches bench-resco bench-network resco resco-networks corridor main-and-5th mutation lint \
	sumo-1.9.2 resco-1.9.2 clean distclean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev,cluster]'
	touch $(STAMP)

run: $(STAMP)  ## the main job: studies/quick.toml end to end
	$(BIN)/tuner run studies/quick.toml

test: $(STAMP) postgres-server xvfb $(SUMO_192)  ## lint, format, types, unit and integration tests, the smoke experiment
	$(BIN)/mypy tuner
	$(BIN)/ruff format --check tuner tests benchmarks
	$(BIN)/ruff check tuner tests benchmarks
	$(BIN)/pytest -q -n auto --dist loadgroup

# The storage tests start their own PostgreSQL server from Debian's binaries, which
# Debian keeps off PATH (/usr/lib/postgresql/<major>/bin); installed here when missing.
postgres-server:
	@command -v initdb >/dev/null || ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1 || { \
	  [ "$$(id -u)" = 0 ] || { echo "make: PostgreSQL is missing: run 'sudo apt-get install postgresql'" >&2; exit 1; }; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends postgresql >/dev/null; }

# tests/test_gui.py shows runs in sumo-gui on a virtual display: Debian's Xvfb.
xvfb:
	@command -v xvfb-run >/dev/null || { \
	  [ "$$(id -u)" = 0 ] || { echo "make: Xvfb is missing: run 'sudo apt-get install xvfb'" >&2; exit 1; }; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends xvfb xauth >/dev/null; }

$(SUMO_192): $(STAMP)
	$(BIN)/python -m pip install --quiet --no-deps --target .sumo/1.9.2 eclipse-sumo==1.9.2
	touch $@

sumo-1.9.2: $(SUMO_192)  ## RESCO's simulator, SUMO 1.9.2, into .sumo/ (TUNER_SUMO_HOME=.sumo/1.9.2/sumo)

resco-1.9.2: $(SUMO_192)  ## make resco on RESCO's own SUMO 1.9.2 through TraCI, under results/sumo-1.9.2/
	mkdir -p results/sumo-1.9.2
	TUNER_SUMO_HOME=$(abspath $(SUMO_192)) $(BIN)/tuner run studies/cologne1.toml --root results/sumo-1.9.2
	TUNER_SUMO_HOME=$(abspath $(SUMO_192)) $(BIN)/tuner run studies/ingolstadt1.toml --root results/sumo-1.9.2

smoke: $(STAMP)
	$(BIN)/tuner run studies/smoke.toml

calibrate: $(STAMP)  ## regenerate scenarios/intersections/calibrated.toml (about 8 min)
	$(BIN)/tuner calibrate scenarios/calibration/paper.toml --jobs 2

paper: $(STAMP)  ## the full reproduction (hours)
	$(BIN)/tuner run studies/paper.toml

peers: $(STAMP)  ## the league: every registered controller on the paper's three profiles
	$(BIN)/tuner run studies/peers.toml

bench: $(STAMP)  ## evaluation speed against bare sumo; robustness-stage scaling; TraCI's cost
	$(BIN)/python benchmarks/bench_evaluation.py
	$(BIN)/python benchmarks/bench_robustness.py
	$(BIN)/python benchmarks/bench_simulator.py

bench-tuning: $(STAMP)  ## Optuna with pruning against the full grid, all trials and until converged
	$(BIN)/python benchmarks/bench_tuning.py --replay 8
	$(BIN)/python benchmarks/bench_tuning.py --stop converged --trials 60 --replay 8

bench-network: $(STAMP)  ## tuner's loop on ingolstadt21's programs against bare sumo; cost per light
	$(BIN)/python benchmarks/bench_network.py

bench-resco: $(STAMP)  ## bare sumo on RESCO's cologne1 and ingolstadt1 under their own programs
	$(BIN)/python benchmarks/bench_resco_fixed.py

resco: $(STAMP)  ## RESCO's cologne1 and ingolstadt1: tune, held-out seeds, report (about 45 min)
	$(BIN)/tuner run studies/cologne1.toml
	$(BIN)/tuner run studies/ingolstadt1.toml

resco-networks: $(STAMP)  ## RESCO's cologne8, ingolstadt7, ingolstadt21, grid4x4: every light tuned
	$(BIN)/tuner run studies/cologne8.toml
	$(BIN)/tuner run studies/ingolstadt7.toml
	$(BIN)/tuner run studies/grid4x4.toml
	$(BIN)/tuner run studies/ingolstadt21.toml

corridor: $(STAMP)  ## the paper's site coordinated with its upstream light under platoons: tune, held-out seeds, report
	$(BIN)/tuner run studies/corridor.toml

main-and-5th: $(STAMP)  ## the four-leg example from counts: tune, held-out seeds, report (about 11 min)
	$(BIN)/tuner run studies/main-and-5th.toml

bench-batches: $(STAMP)  ## reproducible (batched) tuning against asynchronous workers
	$(BIN)/python benchmarks/bench_batches.py

bench-cluster: $(STAMP) postgres-server  ## the stage on Dask against the pool; tuning on PostgreSQL
	$(BIN)/python benchmarks/bench_cluster.py

$(VENV)/.mutation: $(STAMP) pyproject.toml
	$(BIN)/python -m pip install --quiet -e '.[dev,cluster,mutation]'
	touch $@

mutation: $(VENV)/.mutation  ## mutation score of the pure modules on the fast tests (about 9 min on 2 cores)
	rm -rf mutants
	$(BIN)/mutmut run
	$(BIN)/python benchmarks/mutation_score.py

clean:  ## generated files, never studies or results
	rm -rf .pytest_cache .ruff_cache build *.egg-info mutants
	find . -name __pycache__ -type d -prune -exec rm -rf {} +

distclean: clean  ## also studies, results, reports, the venv and .sumo/
	rm -rf $(VENV) .sumo studies/*.db studies/*.db-journal scenarios/calibration/*.db results reports/*/
