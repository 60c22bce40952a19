# hybrid_local_planner: the two commands of the README, and a few more.
#   make test    set up from nothing (idempotent) and run every test
#   make setup   only the setup: Debian packages, venv, catkin build
.PHONY: test setup help

help:
	@sed -n 's/^#   //p' Makefile

test:
	@bash tools/run_tests.sh

setup:
	@bash tools/setup.sh
