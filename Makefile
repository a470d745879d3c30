# Thin wrappers around scripts/install-deps, CMake presets and ctest.
# `make run` and `make test` are the two commands a fresh Debian 12 machine needs.

SAMPLE ?= samples/15dof-humanoid
JOBS ?= $(shell nproc)
FUZZ_SECONDS ?= 60

.PHONY: deps build run test bench asan tsan fuzz clean

deps:
	@bash scripts/install-deps

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

run: build
	@bash scripts/run-main-job "$(SAMPLE)"

test: build
	@ctest --preset release

asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan

tsan: deps
	@cmake --preset tsan >/dev/null
	@cmake --build --preset tsan -j $(JOBS) --target gac_core_tests
	@build-tsan/bin/gac_core_tests --gtest_filter='EvolutionRunner*:TrajectoryRecorder*:WorkerPool*:GeneticAlgorithm*'

# Every reader under libFuzzer (clang, ASan + UBSan) for FUZZ_SECONDS each (scripts/run-fuzzers).
fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	@FUZZ_SECONDS=$(FUZZ_SECONDS) bash scripts/run-fuzzers

bench: build
	@bash scripts/run-benchmarks

clean:
	rm -rf build build-debug build-asan build-tsan build-fuzz
