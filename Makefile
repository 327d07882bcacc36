# Shadelab: every set-up step on a fresh Debian 12 machine lives here.
#   make run    install what is missing, build, open the editor
#   make test   install what is missing, build release, ASan+UBSan and TSan, run every
#               test in each, then each libFuzzer target for 20 s
SHELL := /bin/bash
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
JOBS ?= $(shell nproc)
# The compiler cache names files relative to the checkout, so that every checkout shares it.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1

# Debian packages building and running need (help2man writes the man pages at build time;
# ccache keeps the objects of earlier builds).
PACKAGES := build-essential cmake ninja-build pkg-config ccache \
  libglm-dev nlohmann-json3-dev libpng-dev libopenimageio-dev libcli11-dev \
  libtinygltf-dev libtinyobjloader-dev libimgui-dev libglfw3-dev libgl-dev fonts-dejavu-core \
  help2man pybind11-dev python3-dev python3-numpy
# The tests: GoogleTest, Xvfb and its drivers, clang for libFuzzer, man for the man
# pages, dpkg-shlibdeps (dpkg-dev) for the package test, OpenImageIO's oiiotool and Python
# bindings to read --aov's EXR channels by name, independently of Shadelab's writer.
TEST_PACKAGES := libgtest-dev libosmesa6-dev xvfb xauth xdotool imagemagick clang libclang-rt-14-dev man-db dpkg-dev python3-pytest python3-distributed openimageio-tools python3-openimageio
# bench/: Google Benchmark and OSMesa (the llvmpipe reference).
BENCH_PACKAGES := libbenchmark-dev libosmesa6-dev time
# make look: Blender, the glTF client the exports are measured in (docs/gltf.md).
LOOK_PACKAGES := blender
# make deb: dpkg-shlibdeps (dpkg-dev) computes Depends; lintian checks the package.
DEB_PACKAGES := dpkg-dev lintian
# make install: where to. DESTDIR, when set, is prepended (staged installs).
PREFIX ?= /usr/local
# Node.js runs the independent checkers (Ajv, the Khronos glTF validator); take
# Debian's only where the machine has no node of its own.
NODE_PACKAGES := $(if $(shell command -v node 2>/dev/null),,nodejs npm)

.PHONY: look all deps test-deps test-packages bench-deps deb-deps build run install deb test test-release test-asan test-tsan test-fuzz tsan fuzz debug bench clean

# ThreadSanitizer covers the code that runs on worker threads.
TSAN_TARGETS := core_tests
TSAN_TESTS := ThreadPool|Renderer|Properties
# The sanitizers of g++ 12 and clang 14 predate kernels that randomise 32 address
# bits (vm.mmap_rnd_bits = 32): TSan stops with "unexpected memory mapping", ASan
# loops on "DEADLYSIGNAL". The sanitized builds (whose test discovery runs the
# binaries) and their tests run with address randomisation off, a personality
# every child process inherits, so they work on any kernel.
NO_ASLR := $(shell setarch $$(uname -m) -R true 2>/dev/null && echo setarch $$(uname -m) -R)
# Seconds each libFuzzer target runs: `make fuzz` (default 5 minutes), `make test` (20 s).
FUZZ_SECONDS ?= 300

all: build

# Installs only what dpkg does not already list as installed (idempotent).
define apt_install
	@missing=""; for p in $(1); do \
	  dpkg-query -W -f='$${Status}\n' "$$p" 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	fi
endef

deps:
	$(call apt_install,$(PACKAGES))

# npm projects of the test suite, the independent checkers: Ajv for
# docs/preset.schema.json and the Khronos glTF validator. Each has its lock file
# committed; `npm ci` installs exactly the locked versions, again only when the
# lock file changes (the stamp is npm's own node_modules/.package-lock.json).
NPM_PROJECTS := tests/schema tests/gltf
NPM_STAMPS := $(NPM_PROJECTS:%=%/node_modules/.package-lock.json)

test-deps: deps test-packages $(NPM_STAMPS)

test-packages: deps
	$(call apt_install,$(TEST_PACKAGES) $(NODE_PACKAGES))

bench-deps: deps
	$(call apt_install,$(BENCH_PACKAGES))

%/node_modules/.package-lock.json: %/package.json %/package-lock.json | test-packages
	cd $* && npm ci --no-audit --no-fund --loglevel=error
	touch $@

build/%/build.ninja: CMakeLists.txt CMakePresets.json
	cmake --preset $* > /dev/null

build: deps build/release/build.ninja
	cmake --build --preset release -j $(JOBS)

run: build
	./build/release/editor/shadelab

# The release build into $(DESTDIR)$(PREFIX) (docs/install.md).
install: build
	DESTDIR="$(DESTDIR)" cmake --install build/release --prefix "$(PREFIX)"

deb-deps: deps
	$(call apt_install,$(DEB_PACKAGES))

# A Debian package of the release build in build/release (CPack), then lintian's view of it.
deb: build deb-deps
	cd build/release && cpack -G DEB
	lintian --info build/release/shadelab_*.deb || true

test: export SHADELAB_REQUIRE_NODE_TOOLS = 1
test: test-deps
	$(MAKE) --no-print-directory test-release
	$(MAKE) --no-print-directory test-asan
	$(MAKE) --no-print-directory test-tsan
	$(MAKE) --no-print-directory test-fuzz FUZZ_SECONDS=20

# Configured again: packages installed since the last configure (GoogleTest,
# Google Benchmark) are found only then.
test-release: $(NPM_STAMPS) build/release/build.ninja
	cmake --preset release > /dev/null
	cmake --build --preset release -j $(JOBS)
	ctest --preset release -j $(JOBS)

test-asan: $(NPM_STAMPS) build/asan/build.ninja
	cmake --preset asan > /dev/null
	$(NO_ASLR) cmake --build --preset asan -j $(JOBS)
	$(NO_ASLR) ctest --preset asan -j $(JOBS)

test-tsan: build/tsan/build.ninja
	cmake --preset tsan > /dev/null
	$(NO_ASLR) cmake --build --preset tsan -j $(JOBS) --target $(TSAN_TARGETS)
	$(NO_ASLR) ctest --preset tsan -j $(JOBS) -R '$(TSAN_TESTS)'

test-fuzz: build/fuzz/build.ninja
	$(NO_ASLR) cmake --build --preset fuzz -j $(JOBS)
	SHADELAB_FUZZ_SECONDS=$(FUZZ_SECONDS) $(NO_ASLR) ctest --preset fuzz

tsan: test-deps
	$(MAKE) --no-print-directory test-tsan

fuzz: test-deps
	$(MAKE) --no-print-directory test-fuzz

# The benchmarks of docs/BENCHMARKS.md (release build; never run by `make test`):
# our renderer and Mesa's llvmpipe on the same scenes, then the 2048^2 peak memory.
bench: bench-deps build/release/build.ninja
	cmake --preset release > /dev/null
	cmake --build --preset release -j $(JOBS) --target shadelab_bench shadelab_peak_memory
	./build/release/bench/shadelab_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
	  --summary=build/release/bench/summary.md $(BENCH_ARGS)
	./build/release/bench/shadelab_peak_memory 2048
	cmake --build --preset release -j $(JOBS) --target shadelab shadelab_oiio && bench/startup.sh build/release/editor/shadelab
	cmake --build --preset release -j $(JOBS) --target shadelab_python && /usr/bin/python3 bench/python_overhead.py build/release

# How the 24 classic materials' glTF exports look in Blender's Cycles against Shadelab's
# own render, per mapping (docs/gltf.md, "Measured in Blender"; never run by `make test`,
# whose GltfLookInBlender test is its three-material version). About 6 minutes on 2 busy cores.
LOOK_ARGS ?= --mappings shadelab,present,obj2gltf,assimp
look: deps build/release/build.ninja
	$(call apt_install,$(LOOK_PACKAGES))
	cmake --build --preset release -j $(JOBS) --target shadelab
	set -o pipefail; nice blender -b --factory-startup --python-exit-code 2 -P tools/look/look.py -- \
	  --shadelab build/release/editor/shadelab --out build/release/look $(LOOK_ARGS) | grep '^look\|^|'

debug: deps build/debug/build.ninja
	cmake --build --preset debug -j $(JOBS)

clean:
	rm -rf build
