# Top-level entry points (README.md). The build itself is CMake's; this file
# names the jobs: build, test, the figures at paper scale (all) and their quick
# preset, the benchmark. Every run resumes what is already computed.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
BIN := $(BUILD)/experiments

# The claims judged by a sweep of their own (configs/claims.csv, the one place
# a claim is registered), as CLAIM:TARGET:FIGURE. For each, make TARGET
# reprints the verdict from the recorded points of DATA in seconds (and redraws
# figures/FIGURE.gp, where it has one); make TARGET-run runs the points of its
# sweep not yet recorded in OUT (hours at paper scale; JOBS at a time, each
# resuming its checkpoint), then does the same for OUT. What each runs, and its
# cost: configs/sweeps/CLAIM.toml, scripts/plan-all, the report.
SWEEP_CLAIMS := $(shell . scripts/claims.sh && sweep_claim_rows configs/claims.csv)
# The claims judged from other claims' points (an empty sweep), as
# CLAIM:TARGET: make TARGET recomputes the verdict from DATA in seconds.
DERIVED_CLAIMS := $(shell . scripts/claims.sh && derived_claim_rows configs/claims.csv)
claim_driver = $(word 1,$(subst :, ,$(1)))
claim_target = $(word 2,$(subst :, ,$(1)))
claim_figure = $(word 3,$(subst :, ,$(1)))

.PHONY: build deps drivers test verify figures compare paper fig4-run fig1-quick-panels test-slow test-clang test-sanitize compare-compilers bench bench-sweep bench-scenes bench-b bench-gas bench-gas-sweep bench-gas-sectors bench-memory all quick fig1 fig1-quick fig2-quick cost-error fig4 fig4-quick one-ball report clean

build: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)
	@cmake --build $(BUILD) -j $(JOBS)

deps:
	@scripts/install-deps

# The default suite: unit, oracle, validation and hard-case tests (minutes),
# make verify among them (the CTest test verify_detects_a_changed_result runs
# it on a copy of what git tracks, then checks that it names a changed file).
test: build
	cd $(BUILD) && ctest -L fast --output-on-failure -j $(JOBS) --timeout 900

# Every summary, verdict and the report recomputed from the committed data
# alone (no simulation; 2 minutes of a core): fails if any differs from what is committed.
verify: build
	scripts/verify $(BUILD)

# The reproduction paper, paper/reproduction.pdf, of the committed data: its
# numbers from data/ (build/experiments/paper_tex writes paper/generated.tex),
# then LaTeX with a fixed date (the PDF shows none), so that the same sources
# give the same file whenever it is built. Installs LaTeX first
# (scripts/install-deps --paper).
paper: drivers
	@scripts/install-deps --paper
	$(BIN)/paper_tex --root data
	cd paper && SOURCE_DATE_EPOCH=0 FORCE_SOURCE_DATE=1 \
	  latexmk -pdf -interaction=nonstopmode -halt-on-error -silent reproduction.tex
	cd paper && latexmk -c reproduction.tex

# Every figure redrawn from the committed data (seconds).
figures:
	gnuplot -e "data='data/fig1'; out='figures/fig1'" figures/fig1.gp
	gnuplot -e "data='data/fig2'; out='figures/fig2'" figures/fig2.gp
	gnuplot -e "data='data/phase_diagram'; out='figures/fig3'" figures/fig3.gp
	gnuplot -e "data='data/fig4'; out='figures/fig4'" figures/fig4.gp

# The long validations, opt-in.
test-slow: build
	cd $(BUILD) && ctest -L slow --output-on-failure --timeout 7200

# Sweeps as Slurm job arrays against a real Slurm (docs/cluster.md): installs
# Slurm and MUNGE (scripts/slurm-install; make deps leaves them out), builds
# fig2 and runs tests/slurm/run-slurm-test, which starts a one-node Slurm of
# its own (as root) and runs fig2's quick preset through it (about a minute).
.PHONY: test-slurm
test-slurm: deps
	@scripts/slurm-install
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)
	@cmake --build $(BUILD) -j $(JOBS) --target fig2
	BUILD=$(BUILD) tests/slurm/run-slurm-test

# The default suite built with clang, in its own folder: the tests must hold
# under either compiler (their bounds are derived from the arithmetic, not from
# one compiler's rounding). Builds the test executables only (target all_tests).
# Adds make verify with clang's drivers (label compiler: the committed rows,
# summaries and verdicts must follow under either compiler) and leaves out the
# tests labelled script, which test a script of the project's rather than
# compiled code (make verify naming a changed file): gcc's run is enough there.
CLANG := -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
define build-tests
	@cmake -S . -B $(1) $(2) > $(1).configure.log 2>&1 || (cat $(1).configure.log; exit 1)
	@cmake --build $(1) -j $(JOBS) --target $(3)
endef
test-clang: deps
	$(call build-tests,build-clang,-DCMAKE_BUILD_TYPE=Release $(CLANG),all_tests)
	cd build-clang && ctest -L '^(fast|compiler)$$' -LE script --output-on-failure -j $(JOBS) --timeout 900

# AddressSanitizer and UndefinedBehaviorSanitizer (clang, -O1 -g; any undefined
# behaviour stops the test) on the tests labelled "sanitize": the default suite
# less the few that run large scenes (tests/CMakeLists.txt names them and why),
# built alone (target sanitize_tests: no claim driver, and so no make verify).
# The build type "Sanitize" carries the flags, so no -O3 or -DNDEBUG is added.
SANITIZE := -O1 -g -fno-omit-frame-pointer -fsanitize=address -fsanitize=undefined -fno-sanitize-recover=undefined
SANITIZE_CMAKE := -DCMAKE_BUILD_TYPE=Sanitize $(CLANG) "-DCMAKE_C_FLAGS_SANITIZE=$(SANITIZE)" \
  "-DCMAKE_CXX_FLAGS_SANITIZE=$(SANITIZE)" "-DCMAKE_EXE_LINKER_FLAGS_SANITIZE=$(SANITIZE)" \
  "-DCMAKE_SHARED_LINKER_FLAGS_SANITIZE=$(SANITIZE)"
# Left out there besides, by name: the long validations whose code paths
# shorter tests take under the sanitizers too. The gas validations (pressure
# against Carnahan-Starling, energy over 10^6 collisions: 6 minutes of a core
# there) run the periodic gas that EngineOracle's brute-force test runs; the
# twenty-cycle restart (4 minutes) the checkpoint and resume of the mid-cycle
# restart and the runner-safety tests; the disordered rings' statistics
# (1 minute) the classifier of the other pattern tests; the dense column (4
# minutes, 13 times its Release time: millions of contacts in a chattering
# stack) the slow pair and plate contacts of a resting stack, which the
# layers of the mid-cycle restart and runner-safety tests make each time
# they land, and the plate's of the ball resting on it (HardCases).
SANITIZE_SKIP := ^Validation\.(CollisionalPressure|ElasticHardSpheres)|^Determinism\.TwentyCyclesStraight|^ClassifyPatternAt\.DisorderedRingsPass|^HardCases\.DenseColumn
test-sanitize: deps
	$(call build-tests,build-asan,$(SANITIZE_CMAKE),sanitize_tests)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest -L sanitize -E '$(SANITIZE_SKIP)' --output-on-failure -j $(JOBS) --timeout 1800

# Whether the gcc and the clang builds agree in distribution (their bits do
# not): three seeds of a short scene with each, collisions per sphere per cycle
# and the pattern contrast against the spread of seeds (scripts/compare-compilers,
# two minutes of runs after the builds). Writes data/compilers/summary.txt.
compare-compilers: build
	@$(MAKE) --no-print-directory build BUILD=build-clang CMAKE_FLAGS="-DCMAKE_BUILD_TYPE=Release $(CLANG)"
	scripts/compare-compilers $(BUILD) build-clang

# Figure 1: each panel runs until settled (experiments/fig1.cpp), JOBS at a
# time, then the table and the figure.
PANELS := a b c e f g h

# Where the runs write: OUT, a tree of its own (results/, git-ignored; run
# again, every run resumes there). The committed results in data/ are written
# only when asked: OUT=data. Where the verdict and figure targets read: DATA,
# the committed results unless named. Figures go beside a tree's data
# (OUT/figures), or to figures/ for data/.
OUT ?= results
DATA ?= data
figures_of = $(if $(filter data,$(1)),figures,$(1)/figures)

# Every figure and claim at paper scale from nothing into OUT, one step after
# the other (a -j here would run two sets side by side), after printing what it
# will run and its measured cost (scripts/plan-all); then the report of OUT
# (OUT/report.md) and make compare.
all: drivers
	@BUILD=$(BUILD) scripts/plan-all $(OUT) $(JOBS)
	@$(MAKE) --no-print-directory fig1
	@$(MAKE) --no-print-directory fig4-run
	@$(foreach c,$(SWEEP_CLAIMS),$(MAKE) --no-print-directory $(call claim_target,$(c))-run &&) true
	$(BIN)/cost_error --data $(OUT) > /dev/null
	$(BIN)/one_ball --out $(OUT)/one_ball > /dev/null
	@$(foreach c,$(DERIVED_CLAIMS),$(BIN)/$(call claim_driver,$(c)) --root $(OUT) &&) true
	$(BIN)/report --root $(OUT)
	@$(if $(filter $(DATA),$(OUT)),echo "make compare: skipped (OUT is the committed tree itself)",$(MAKE) --no-print-directory compare)

# The regenerated tree beside the committed one, claim by claim, with each
# claim's tolerance (experiments/compare.cpp): statistics and verdicts, not bits.
compare: drivers
	$(BIN)/compare --committed $(DATA) --regenerated $(OUT)

# Figure 1: each panel runs until settled (experiments/fig1.cpp) into OUT, JOBS
# at a time, then the table and the figure.
fig1: drivers
	@$(MAKE) --no-print-directory -j $(JOBS) $(PANELS:%=fig1-paper-%)
	$(BIN)/fig1 table --preset paper --root $(OUT)
	@mkdir -p $(call figures_of,$(OUT))
	gnuplot -e "data='$(OUT)/fig1'; out='$(call figures_of,$(OUT))/fig1'" figures/fig1.gp

# The quick preset (minutes): the paper's scenes (a), (b) and (g) at full size
# for their first 12 cycles (configs/quick; the wavelength and the period, not
# the class), Figure 4 from them, the one-ball claims, make verify, and
# data/quick/report.md, which sets each number beside the settled paper-scale
# run's. Builds the drivers only, not the tests.
QUICK_PANELS := a b g
quick: drivers
	@$(MAKE) --no-print-directory fig1-quick-panels
	$(BIN)/fig4 --preset quick
	gnuplot -e "data='data/quick/fig4'; out='figures/quick/fig4'" figures/fig4.gp
	$(BIN)/one_ball --out data/quick/one_ball > /dev/null
	scripts/verify $(BUILD)
	$(BIN)/report --preset quick

fig1-quick: drivers
	@$(MAKE) --no-print-directory fig1-quick-panels

fig1-quick-panels:
	@$(MAKE) --no-print-directory -j $(JOBS) $(QUICK_PANELS:%=fig1-quick-%)
	$(BIN)/fig1 table --preset quick
	gnuplot -e "data='data/quick/fig1'; out='figures/quick/fig1'" figures/fig1.gp

# The claim drivers and the runner, without the tests and benchmarks.
DRIVERS := granular fig1 fig4 cost_error one_ball report same_result compare paper_tex \
  $(foreach c,$(SWEEP_CLAIMS) $(DERIVED_CLAIMS),$(call claim_driver,$(c)))
drivers: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)
	@cmake --build $(BUILD) -j $(JOBS) --target $(DRIVERS)

# The reproduction report of DATA: paper/report.md for data/, else DATA/report.md.
report: drivers
	$(BIN)/report --preset paper --root $(DATA)

# Figure 4 and t_d, t_g: the layer's flights in panels (a), (b) and (g). fig4
# redraws it from the panels of DATA (seconds), and gives the same flights at
# half the depth where those panels were run (DATA/shallow/fig1, from
# fig1 run PANEL --preset shallow); fig4-run runs the paper's panels into OUT
# first, where they are not there yet (hours), then draws OUT's.
fig4: drivers
	$(BIN)/fig4 --from $(DATA)/fig1 --out $(DATA)/fig4
	@mkdir -p $(call figures_of,$(DATA))
	gnuplot -e "data='$(DATA)/fig4'; out='$(call figures_of,$(DATA))/fig4'" figures/fig4.gp
	if ls "$(DATA)"/shallow/fig1/panel_[abg].trace.csv > /dev/null 2>&1; then \
	  $(BIN)/fig4 --from "$(DATA)/shallow/fig1" --out "$(DATA)/shallow/fig4"; fi

fig4-run: drivers
	@$(MAKE) --no-print-directory -j $(JOBS) fig1-paper-a fig1-paper-b fig1-paper-g
	@$(MAKE) --no-print-directory fig4 DATA=$(OUT)

fig4-quick: drivers
	@$(MAKE) --no-print-directory fig1-quick-panels
	$(BIN)/fig4 --preset quick
	gnuplot -e "data='data/quick/fig4'; out='figures/quick/fig4'" figures/fig4.gp

define sweep_claim_targets
.PHONY: $(2) $(2)-run
$(2): drivers
	$$(BIN)/$(1) verdict --root $$(DATA)
$(if $(3),	@mkdir -p $$(call figures_of,$$(DATA))
	gnuplot -e "data='$$(DATA)/$(1)'; out='$$(call figures_of,$$(DATA))/$(3)'" figures/$(3).gp)

$(2)-run: drivers
	$$(BIN)/$(1) run --jobs $$(JOBS) --root $$(OUT)
$(if $(3),	@$$(MAKE) --no-print-directory $(2) DATA=$$(OUT))
endef
$(foreach c,$(SWEEP_CLAIMS),$(eval $(call sweep_claim_targets,$(call claim_driver,$(c)),$(call claim_target,$(c)),$(call claim_figure,$(c)))))

fig2-quick: drivers
	$(BIN)/fig2 run --preset quick --jobs $(JOBS)

# What a wavelength costs against its error, from the per-cycle states of the
# Figure 1 panels of DATA (experiments/cost_error.cpp; seconds).
cost-error: drivers
	$(BIN)/cost_error --data $(DATA)

# The claims judged from other claims' points (experiments/fss.cpp,
# gamma_c2.cpp; seconds, no runs of their own).
define derived_claim_target
.PHONY: $(2)
$(2): drivers
	$$(BIN)/$(1) --root $$(DATA)
endef
$(foreach c,$(DERIVED_CLAIMS),$(eval $(call derived_claim_target,$(call claim_driver,$(c)),$(call claim_target,$(c)))))

# The transition claims gamma-c, fss, gamma-c2 and fss2 on the one-ball model of
# the paper's heuristics (experiments/one_ball.cpp): builds only its driver and
# runs in milliseconds; writes OUT/one_ball/summary.csv and flights.csv (the
# committed ones with OUT=data).
one-ball: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)
	@cmake --build $(BUILD) -j $(JOBS) --target one_ball
	$(BIN)/one_ball --out $(OUT)/one_ball

fig1-paper-%:
	$(BIN)/fig1 run $* --preset paper --root $(OUT)

fig1-quick-%:
	$(BIN)/fig1 run $* --preset quick

# The whole benchmark (about an hour of one core): the size sweep of scene (b),
# then the Figure 1 scenes with the most contacts per cycle (a, f) and scene (b),
# whose lines close the output. bench-b is scene (b) alone (minutes).
bench: build
	@$(MAKE) --no-print-directory bench-sweep
	@$(MAKE) --no-print-directory bench-scenes

bench-sweep: build
	cd $(BUILD) && bench/engine_bench --sweep --warmup 3 --cycles 1

bench-scenes: build
	cd $(BUILD) && bench/engine_bench --scene $(CURDIR)/configs/scene_a.toml --scene $(CURDIR)/configs/scene_f.toml \
	  --scene $(CURDIR)/configs/scene_b.toml --cycles 2 $(BENCH_FLAGS)

bench-b: build
	cd $(BUILD) && bench/engine_bench $(BENCH_FLAGS)

# The elastic hard-sphere gas at phi = 0.45, N = 64000 (seconds), the workload
# other event-driven codes run; bench-gas-sweep takes it from N = 1e4 to 1e6
# (minutes): is its cost per collision flat?
bench-gas: build
	cd $(BUILD) && bench/engine_bench --gas $(BENCH_FLAGS)

bench-gas-sweep: build
	cd $(BUILD) && bench/engine_bench --gas --sweep $(BENCH_FLAGS)

# The floor of an event order local in space (minutes): 10^6 spheres as 94
# cubes of 22^3 taking turns, W mean free times each, beside one cube of 10^6
# in time order and one of 22^3 alone (bench/PERFORMANCE.md).
bench-gas-sectors: build
	cd $(BUILD) && for w in 0.01 0.1 1; do \
	  bench/engine_bench --gas --side 22 --sectors 94 --window $$w --melt 20 --timed 5 $(BENCH_FLAGS) || exit 1; done

# Nanoseconds per load from the caches and DRAM, one at a time and eight
# (a minute): what an event whose data miss every cache pays.
bench-memory: build
	cd $(BUILD) && bench/engine_bench --memory $(BENCH_FLAGS)

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
