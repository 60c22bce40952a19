# hybrid_local_planner: the two commands of the README, and a few more.
#   make test    set up from nothing (idempotent) and run every test
#   make run     the main job: the paper's table, C1-C4 x planners x 10 seeds in the simulator, + figures
#   make reference  make run, then copy its table and the C3 figures into docs/reference/ (the README shows them)
#   make setup   only the setup: Debian packages, venv, catkin build
#   make bench   the benchmarks (figures, not pass/fail)
#   make sanitize  gtests + one simulator episode under AddressSanitizer/UBSan (separate build folder)
#   make fuzz-long the fuzz tests with the long hypothesis profile (>= 10 000 cases per target)
#   make soak    the soaks: 100 000 SAC service requests, 1000 simulator episodes each with DWA and the hybrid
.PHONY: test run reference setup bench sanitize fuzz-long soak help

SEEDS ?= 10
RESULTS ?= results/evaluation
# Planners that are not available yet are reported and skipped (the run goes on with the others).
PLANNERS ?= dwa sac hybrid
# Worker processes (default: one per core) and, optionally, a Ray cluster to run on.
WORKERS ?=
RAY ?=

help:
	@sed -n 's/^#   //p' Makefile

test:
	@bash tools/run_tests.sh

setup:
	@bash tools/setup.sh

run: setup
	@bash -c 'source tools/env.sh && python -m nav_sim evaluate \
		$(foreach p,$(PLANNERS),--planner $(p)) --seeds $(SEEDS) --out $(RESULTS) \
		$(if $(WORKERS),--workers $(WORKERS)) $(if $(RAY),--ray $(RAY))'

reference: run
	@mkdir -p docs/reference && cp $(RESULTS)/summary.md $(RESULTS)/C3_trajectories.png $(RESULTS)/C3_timeseries.png docs/reference/ \
		&& echo "docs/reference/ refreshed from $(RESULTS)"

bench: setup
	@bash -c 'source tools/env.sh && for b in bench/bench_*.py; do echo "== $$b"; python "$$b" || exit 1; done'

sanitize: setup
	@bash tools/run_sanitized.sh

fuzz-long: setup
	@bash -c 'source tools/env.sh && HLP_FUZZ_PROFILE=long nice -n 10 python -m pytest -q -p no:cacheprovider \
		--hypothesis-show-statistics test/python/fuzz'

soak: setup
	@bash -c 'source tools/env.sh && nice -n 10 python bench/soak_sac_service.py --requests 100000 && \
		nice -n 10 python bench/soak_episodes.py --episodes 1000 && \
		nice -n 10 python bench/soak_episodes.py --episodes 1000 --planner hybrid'
