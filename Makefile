# The kit's commands. `make serve` builds and serves the page; `make test` runs
# every test. Each installs what it needs on a fresh machine.

.PHONY: test test-native bench lint build test-wasm

## Every test: the native core, the JavaScript API, the page and the widget in a browser.
test: test-native test-lessons test-wasm test-browser test-widget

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

## The JavaScript API: in headless Chromium (wasm-bindgen-test, tests/wasm_api.rs with
## the `simulate` feature, which takes `motion` along: trajectories and the simulation
## too, tests/wasm_check.rs with the `check` feature: the answer checker,
## tests/wasm_urdf.rs with the `urdf` feature: the URDF importer; scripts/wasm-test.sh
## runs each, again if the browser has not begun it within a minute) and, as built by
## `make build`, in Node: one call of each method (tests/node/smoke.mjs), JavaScript
## exceptions at the boundary (exceptions.mjs, stack.mjs; guard.mjs on web/pkg-extra:
## the guard on `Exercise` too) and a seeded-mutation fuzz test of 20,000 calls (fuzz.mjs; see
## the README).
NODE_TESTS = tests/node/smoke.mjs tests/node/exceptions.mjs tests/node/stack.mjs tests/node/fuzz.mjs
test-wasm: build
	scripts/setup.sh test
	scripts/wasm-test.sh simulate wasm_api
	scripts/wasm-test.sh check wasm_check
	scripts/wasm-test.sh urdf wasm_urdf
	node --test $(NODE_TESTS)
	LITTLERA_PKG=web/pkg-extra node --test tests/node/guard.mjs tests/node/fuzz.mjs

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

.PHONY: serve test-browser test-widget

## Builds the kit (and the mdBook sample the page links to) and serves the page,
## web/index.html, at http://127.0.0.1:8000/ (Python's server sends .wasm as
## application/wasm). Ctrl+C stops it.
serve: build book
	@echo "The kit's page: http://127.0.0.1:8000/"
	python3 -m http.server 8000 --bind 127.0.0.1 --directory web

## The page in a real browser (tests/page/): playwright-core from npm driving
## Debian's Chromium, one browser per backend, on WebGPU (SwiftShader) and on WebGL2;
## the checks it shares with the widget (tests/page/checks.js: no overflow, labels
## apart, the focus ring, the theme, axe-core) at 1280x800 and 390x844. Screenshots
## and the measured sizes and times go to test-artifacts/. Installs Chromium (Debian's
## package) and npm if missing, a Chinese font (fonts-wqy-microhei) if the machine
## has none (so the zh-CN screenshots show the text), and the npm packages of
## package-lock.json.
test-browser: build
	@command -v npm >/dev/null && [ -x /usr/bin/chromium ] || \
		{ apt-get update && apt-get install -y chromium npm; }
	@fc-list :lang=zh family 2>/dev/null | grep -q . || \
		{ apt-get update && apt-get install -y fonts-wqy-microhei; }
	npm ci --no-audit --no-fund
	node --test --test-concurrency=1 tests/page/

## The embeddable widget (tests/widget/): a page of 9 widgets (one wasm download,
## all drawn once scrolled into view), the checks it shares with the page at both
## sizes, attributes and the change event, the theme (mdBook's dark themes), the
## widget served from another folder, a strict Content-Security-Policy, zh-CN, the
## lessons and the mdBook sample, on WebGPU and WebGL2. Installs what test-browser does.
test-widget: build book
	@command -v npm >/dev/null && [ -x /usr/bin/chromium ] || \
		{ apt-get update && apt-get install -y chromium npm; }
	@fc-list :lang=zh family 2>/dev/null | grep -q . || \
		{ apt-get update && apt-get install -y fonts-wqy-microhei; }
	npm ci --no-audit --no-fund
	node --test --test-concurrency=1 tests/widget/
