# Thin wrappers around scripts/install-deps, CMake presets and ctest.
# `make run` and `make test` are the two commands a fresh Debian 12 machine needs.

SAMPLE ?= samples/15dof-humanoid
JOBS ?= $(shell nproc)
FUZZ_SECONDS ?= 60

.PHONY: deps build run test bench asan tsan fuzz tidy clean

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

# Every test that runs threads, under ThreadSanitizer: the evolution runner, worker pool and the
# optimisers driving it, the trajectory recorder, per-thread physics, and the editor's evolution
# workspace with its preview worker. A data race or lock-order report fails the test.
TSAN_CORE_TESTS ?= EvolutionRunner.*:WorkerPool.*:GeneticAlgorithm.*:Cmaes.*:TrajectoryRecorder.*:Determinism.*:RunEnding.*
TSAN_EDITOR_TESTS ?= EvolutionWorkspace.*
TSAN_OPTIONS ?= halt_on_error=1:second_deadlock_stack=1

tsan: deps
	@cmake --preset tsan >/dev/null
	@cmake --build --preset tsan -j $(JOBS) --target gac_core_tests gac_editor_tests
	@TSAN_OPTIONS=$(TSAN_OPTIONS) build-tsan/bin/gac_core_tests --gtest_filter='$(TSAN_CORE_TESTS)'
	@TSAN_OPTIONS=$(TSAN_OPTIONS) build-tsan/bin/gac_editor_tests --gtest_filter='$(TSAN_EDITOR_TESTS)'

# Every reader under libFuzzer (clang, ASan + UBSan) for FUZZ_SECONDS each (scripts/run-fuzzers).
fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	@FUZZ_SECONDS=$(FUZZ_SECONDS) bash scripts/run-fuzzers

# clang-tidy (.clang-tidy) on every translation unit of the release build (scripts/check-tidy).
tidy: deps
	@TIDY_JOBS=$(JOBS) bash scripts/check-tidy

bench: build
	@bash scripts/run-benchmarks

clean:
	rm -rf build build-debug build-asan build-tsan build-fuzz
