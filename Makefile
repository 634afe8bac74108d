# The kit's commands. `make serve` builds and serves the page; `make test` runs
# every test. Each installs what it needs on a fresh machine.

.PHONY: test test-native bench lint build test-wasm

## Every test: the native core, the lessons, the JavaScript API (wasm-bindgen-test
## in Chromium, and Node), the page, the widget and the lessons' figures in a
## browser. The packages are built once and every suite after uses them; at the end
## (or at the first failure) scripts/timed.sh prints how long each suite took.
## tests/README.md maps what you change to the suite that tests it.
test:
	scripts/timed.sh native:test-native lessons:test-lessons build:build-all \
		wasm-bindgen-test:wasm-suites node:node-suites browser:browser-suites

## The core's tests, natively: unit, integration and doc tests.
test-native:
	cargo test --all-targets
	cargo test --doc

.PHONY: test-lessons

## The lessons against the kit (scripts/lessons/test_lessons.py): the committed
## web/lessons/ is what build.py writes from the kit's numbers now
## (examples/lesson_numbers.rs, lesson4_numbers.rs, lesson5_numbers.rs), the lessons' claims hold, and the English and
## Chinese pages quote the same numbers.
test-lessons:
	cd scripts/lessons && python3 -m unittest -v test_lessons

## Speed of the core, one line per preset (see README).
bench:
	cargo run --release --example bench

## Formatting and lints, as CI checks them.
lint:
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
	scripts/setup.sh build
	cargo clippy --target wasm32-unknown-unknown --lib --tests -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --features webgl -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --tests --features check -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --tests --features motion -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --tests --features urdf -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --tests --features simulate -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --no-default-features --features extra -- -D warnings

# The WebAssembly packages `make build` writes (scripts/build-wasm.sh builds one:
# OUT_DIR [FEATURES]); their sizes are printed at the end.
WASM_PACKAGES = web/pkg web/pkg-webgl web/pkg-extra

## The WebAssembly packages: web/pkg (littlera.js, littlera_bg.wasm, littlera.d.ts;
## the API and the 3D view on WebGPU), web/pkg-webgl (the same with the WebGL2
## backend, which the page loads only where WebGPU is missing) and web/pkg-extra
## (the API with the `extra` features: the answer checker's arm.check and Exercise,
## trajectories' arm.trajectory and arm.trajectoryBreakdown, the simulation's
## arm.simulate and arm.statics, the URDF importer's Robot.fromUrdf; no 3D view; loaded the
## first time a panel needs it), with their sizes.
## Installs the wasm32 target and the wasm-bindgen CLI if missing.
build:
	scripts/setup.sh build
	scripts/build-wasm.sh web/pkg
	scripts/build-wasm.sh web/pkg-webgl webgl
	scripts/build-wasm.sh web/pkg-extra extra --no-default-features
	scripts/build-wasm.sh --sizes $(WASM_PACKAGES)

## The JavaScript API: in headless Chromium (wasm-bindgen-test: tests/wasm_api.rs,
## tests/wasm_check.rs and tests/wasm_urdf.rs, built once with the `simulate`,
## `check` and `urdf` features; scripts/wasm-test.sh runs them, again if the browser
## has not begun within a minute) and, as built by `make build`, in Node: every
## tests/node/*.test.mjs on web/pkg, then on web/pkg-extra (one call of each
## method, JavaScript exceptions at the boundary, the guard, and a seeded-mutation
## fuzz test of a fixed 20,000 calls; see the README).
.PHONY: wasm-suites node-suites
test-wasm: build
	$(MAKE) --no-print-directory wasm-suites node-suites
wasm-suites:
	scripts/setup.sh test
	scripts/wasm-test.sh simulate,check,urdf wasm_api wasm_check wasm_urdf
node-suites:
	node --test tests/node/
	LITTLERA_PKG=web/pkg-extra node --test tests/node/

# mdBook, pinned; installed with cargo into $(CARGO_HOME)/bin if missing or another version.
MDBOOK_VERSION = 0.5.4
MDBOOK = $(or $(CARGO_HOME),$(HOME)/.cargo)/bin/mdbook

.PHONY: book

## The mdBook sample (book/) built into web/book/: the widget inside a documentation
## tool's output, loading ../widget/littlera-widget.js relative to its pages.
book:
	@$(MDBOOK) --version 2>/dev/null | grep -qx 'mdbook v$(MDBOOK_VERSION)' || \
		cargo install mdbook --version $(MDBOOK_VERSION) --locked --no-default-features --features search
	$(MDBOOK) build book

.PHONY: serve test-browser test-page test-widget

## Builds the kit (and the mdBook sample the page links to) and serves the page,
## web/index.html, at http://127.0.0.1:8000/ (Python's server sends .wasm as
## application/wasm). Ctrl+C stops it.
serve: build book
	@echo "The kit's page: http://127.0.0.1:8000/"
	python3 -m http.server 8000 --bind 127.0.0.1 --directory web

.PHONY: build-all browser-setup browser-suites

## What the suites after the native ones read: the packages and the mdBook sample.
build-all: build book

## Chromium (Debian's package) and npm if missing, a Chinese font
## (fonts-wqy-microhei) if the machine has none (so the zh-CN screenshots show the
## text), and the npm packages of package-lock.json.
browser-setup:
	@command -v npm >/dev/null && [ -x /usr/bin/chromium ] || \
		{ apt-get update && apt-get install -y chromium npm; }
	@fc-list :lang=zh family 2>/dev/null | grep -q . || \
		{ apt-get update && apt-get install -y fonts-wqy-microhei; }
	npm ci --no-audit --no-fund

## The page, the widget and the lessons' figures in a real browser
## (tests/browser/: page/, widget/, lessons/, sharing lib/): playwright-core from npm
## driving Debian's Chromium, one browser per backend in each file, on WebGPU
## (SwiftShader) and on WebGL2; two files at a time (a file waits on the GPU's
## frames about half the time). Screenshots and the measured sizes and times go to
## test-artifacts/. BROWSER_TESTS=tests/browser/page/ (a folder or a file) runs
## fewer.
BROWSER_TESTS ?= tests/browser/
browser-suites: browser-setup
	node --test --test-concurrency=2 $(BROWSER_TESTS)

## The browser suites after `make build book`: all of them, the page's alone, the widget's alone.
test-browser: build-all
	$(MAKE) --no-print-directory browser-suites
test-page: build
	$(MAKE) --no-print-directory browser-suites BROWSER_TESTS=tests/browser/page/
test-widget: build-all
	$(MAKE) --no-print-directory browser-suites BROWSER_TESTS="tests/browser/widget/ tests/browser/lessons/"
