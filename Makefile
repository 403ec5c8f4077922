# The front door. `make run` and `make test` are the two commands a fresh machine needs.
JOBS ?= $(shell nproc)
EXSIM := build/release/bin/exsim

FUZZ_S ?= 60
# What the format and tidy checks read: every C++ file of ours.
FORMAT_FILES = $(shell find src tests bench fuzz -name '*.cpp' -o -name '*.h')

.PHONY: deps build build-cli build-asan build-fuzz test test-release test-asan test-fuzz fuzz \
        check-format check-tidy run bench format clean

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS)

# Only what the main job needs: the exsim CLI and its libraries (no tests, no benchmarks).
build-cli: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS) --target exsim

build-asan: deps
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)

build-fuzz: deps
	cmake --preset fuzz >/dev/null
	cmake --build --preset fuzz -j $(JOBS)

test-release: build
	ctest --preset release

test-asan: build-asan
	ctest --preset asan

# A few seconds of each fuzz target over its seeds and regression corpus (clang).
test-fuzz: build-fuzz
	ctest --preset fuzz

# Every fuzz target for FUZZ_S seconds (default 60); see scripts/fuzz.sh.
fuzz: build-fuzz
	bash scripts/fuzz.sh $(FUZZ_S)

# CI checks: no clang-format differences, no clang-tidy findings for the checks in .clang-tidy
# (over src/, using the asan build's compile_commands.json: a unity build, so one parse covers
# several files; see scripts/check-tidy.sh).
check-format: deps
	clang-format --dry-run --Werror $(FORMAT_FILES)

check-tidy: build-asan
	bash scripts/check-tidy.sh build/asan $(JOBS)

# The whole suite: the release and the sanitizer build, the fuzz smoke, format and tidy.
# A test run leaves a core idle much of the time (serial fixtures, the slurm cluster, the last
# long test), so the parts run two at a time where one of them is a test run (sub-makes with
# -j2, output kept per part): the release tests beside the asan build, the asan tests beside
# the fuzz build, the fuzz smoke, format and tidy. Two ctest runs with viewer tests never
# overlap (xvfb-run -a would race for a display). Each part is the same as alone.
test:
	$(MAKE) --no-print-directory build
	$(MAKE) --no-print-directory -j2 --output-sync=target test-release build-asan
	$(MAKE) --no-print-directory -j2 --output-sync=target test-asan build-fuzz test-fuzz \
	  check-format check-tidy

# The main job: the paper's experiment on the bundled maps, with figures and a report.
run: build-cli
	$(EXSIM) bench configs/paper.yaml --out results/paper
	$(EXSIM) report results/paper
	@echo "exsim: results in results/paper (figures in results/paper/figures, report in results/paper/report.md)"

bench: build
	./build/release/bin/exsim_bench

format:
	clang-format -i $(FORMAT_FILES)

clean:
	rm -rf build
