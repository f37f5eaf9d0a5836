# Top-level entry points (README.md). The build itself is CMake's; this file
# names the jobs: build, test, the quick preset, the benchmark.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
BIN := $(BUILD)/experiments

.PHONY: build deps test test-slow bench quick clean

build: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)
	@cmake --build $(BUILD) -j $(JOBS)

deps:
	@scripts/install-deps

# The default suite: unit, oracle, validation and hard-case tests (minutes).
test: build
	cd $(BUILD) && ctest -L fast --output-on-failure -j $(JOBS) --timeout 900

# The long validations, opt-in.
test-slow: build
	cd $(BUILD) && ctest -L slow --output-on-failure --timeout 7200

# The quick preset: Figure 1 scene (b) at reduced scale, resumed if interrupted.
quick: build
	$(BIN)/granular run configs/quick/scene_b.toml --out data/quick/scene_b --resume

bench: build
	cd $(BUILD) && bench/engine_bench $(BENCH_FLAGS)

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
