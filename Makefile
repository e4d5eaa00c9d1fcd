# The two README commands and a few helpers. Every target installs missing Debian packages first.
BUILD_DIR ?= build
JOBS ?= 2
# Shards an experiment runs at once, each in its own process (README "Experiments as shards").
EXPERIMENT_JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release \
	-DNLopt_DIR=/usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx \
	-DPython3_EXECUTABLE=/usr/bin/python3
# What a target installs and configures: everything, but `make demo` only the command line tool
# and `make python` the tool and the Python module, so that they install and build less.
DEPS_OPTION =
TESTS = ON
PYTHON = ON
demo: DEPS_OPTION = --demo
demo: TESTS = OFF
demo: PYTHON = OFF
python: DEPS_OPTION = --python
python: TESTS = OFF

.PHONY: deps configure build python demo test sanitize clean format experiment-solvers \
	experiment-paper experiment-trials experiment-sensing paper bench fuzz

deps:
	@scripts/install-deps $(DEPS_OPTION)

configure: deps
	@cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS) -DPLACEGRASP_BUILD_TESTS=$(TESTS) \
	  -DPLACEGRASP_BUILD_PYTHON=$(PYTHON) > $(BUILD_DIR).configure.log 2>&1 || \
	(cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

# The Python package (build/python/placegrasp/, which `make build` builds too), installed into
# the user site-packages of /usr/bin/python3 (PLACEGRASP_PYTHON_SITE in CMake sets another).
python: configure
	cmake --build $(BUILD_DIR) -j$(JOBS) --target placegrasp_python
	cmake --install $(BUILD_DIR) --component python

# The command line tool alone, then the built-in task end to end.
demo: configure
	cmake --build $(BUILD_DIR) -j$(JOBS) --target placegrasp
	$(BUILD_DIR)/cli/placegrasp demo --out demo_out

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer, in its own
# build folder; any report fails the run. The Python module's tests are left out: an
# instrumented module cannot load into Debian's uninstrumented python3.
SANITIZE_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
sanitize: deps
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DNLopt_DIR=/usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx -DPython3_EXECUTABLE=/usr/bin/python3 \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" \
	  > build-sanitize.configure.log 2>&1 || (cat build-sanitize.configure.log; exit 1)
	cmake --build build-sanitize -j$(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan_suppressions.txt \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j$(JOBS) -E '^(python|notebooks)\.'

# libFuzzer on the scene, grasps (JSON, CSV, .npy) and mesh parsers, built with clang, ASan and UBSan
# in build-fuzz, FUZZ_SECONDS each (default 60), from tests/fuzz/seeds and the kept regressions.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS = scene grasps_json grasps_csv grasps_npy mesh
FUZZ_FLAGS = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined \
	-fno-omit-frame-pointer
fuzz:
	@scripts/install-deps --fuzz
	@cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DNLopt_DIR=/usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx -DPython3_EXECUTABLE=/usr/bin/python3 \
	  -DPLACEGRASP_BUILD_TESTS=OFF -DPLACEGRASP_BUILD_FUZZERS=ON -DCMAKE_CXX_FLAGS="$(FUZZ_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
	  > build-fuzz.configure.log 2>&1 || (cat build-fuzz.configure.log; exit 1)
	cmake --build build-fuzz -j$(JOBS) --target $(FUZZ_TARGETS:%=%_fuzzer)
	scripts/run-fuzzers build-fuzz $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The benchmark suite of notebooks_data/bench (about 3 minutes on 2 cores): the filter, then
# physics trials.
bench: build
	@mkdir -p notebooks_data/bench
	$(BUILD_DIR)/bench/placegrasp_bench --out notebooks_data/bench/latest.json \
	  --commit $$(git rev-parse --short HEAD)
	$(BUILD_DIR)/bench/placegrasp_trial_bench --out notebooks_data/bench/trials.json \
	  --commit $$(git rev-parse --short HEAD)

# The solver comparison of notebooks_data/solver_comparison (about 7 minutes on 2 cores), one shard
# at a time: its tables are times, which shards running side by side would distort.
experiment-solvers: build
	$(BUILD_DIR)/cli/placegrasp experiment experiments/configs/solver_comparison.yaml \
	  --out-dir notebooks_data/solver_comparison --commit $$(git rev-parse --short HEAD)

# Decisions from simulated depth cameras against the true meshes (notebooks_data/sensing,
# about 15 minutes on 2 cores).
experiment-sensing: build
	$(BUILD_DIR)/cli/placegrasp experiment experiments/configs/sensing.yaml \
	  --out notebooks_data/sensing --commit $$(git rev-parse --short HEAD) --jobs $(EXPERIMENT_JOBS)

# The geometric tables and the d_safe x step sweep (notebooks_data/paper_tables,
# notebooks_data/sweeps), judged by the exact clearance check rather than by trials. Every
# experiment runs as shards and resumes a killed run; after a new commit, remove the old shards/
# folder, as the refusal says.
experiment-paper: build
	$(BUILD_DIR)/cli/placegrasp experiment experiments/configs/paper.yaml \
	  --out notebooks_data/paper_tables --commit $$(git rev-parse --short HEAD) \
	  --jobs $(EXPERIMENT_JOBS)
	$(BUILD_DIR)/cli/placegrasp sweep experiments/configs/paper.yaml \
	  --out notebooks_data/sweeps --commit $$(git rev-parse --short HEAD) --jobs $(EXPERIMENT_JOBS)

# The paper's protocol on physics trials (notebooks_data/paper_trials_full; README "The paper's
# protocol on trials"): 360 shards of 2 (procedural insertion) to 17 (real placing) minutes each
# two at a time, so about 24 hours (README "Cost"); it resumes.
# TRIALS_CONFIG=experiments/configs/paper_trials_pilot.yaml runs the 30-shard pilot; TRIALS_OUT
# names the output folder (notebooks_data/paper_trials for it, notebooks_data/solver_trials for
# solver_trials.yaml).
TRIALS_CONFIG ?= experiments/configs/paper_trials.yaml
TRIALS_OUT ?= notebooks_data/paper_trials_full
experiment-trials: build
	$(BUILD_DIR)/cli/placegrasp experiment $(TRIALS_CONFIG) \
	  --out $(TRIALS_OUT) --commit $$(git rev-parse --short HEAD) \
	  --jobs $(EXPERIMENT_JOBS)

# paper/'s LaTeX tables and figures from the trial tables (the full run's, else the pilots').
paper:
	/usr/bin/python3 paper/make_paper.py

format:
	clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log build-sanitize build-sanitize.configure.log \
	  build-fuzz build-fuzz.configure.log demo_out
