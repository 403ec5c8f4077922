# The front door. `make run` and `make test` are the two commands a fresh machine needs.
JOBS ?= $(shell nproc)
EXSIM := build/release/bin/exsim

.PHONY: deps build build-asan test test-release test-asan run bench format clean

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS)

build-asan: deps
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)

test-release: build
	ctest --preset release

test-asan: build-asan
	ctest --preset asan

# The whole suite, in the release and the sanitizer build.
test: test-release test-asan

# The main job: the paper's experiment on the bundled maps, with figures and a report.
run: build
	$(EXSIM) bench configs/paper.yaml --out results/paper
	$(EXSIM) report results/paper
	@echo "exsim: results in results/paper (figures in results/paper/figures, report in results/paper/report.md)"

bench: build
	./build/release/bin/exsim_bench

format:
	find src tests bench -name '*.cpp' -o -name '*.h' | xargs clang-format -i

clean:
	rm -rf build
