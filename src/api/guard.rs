//! Surviving a JavaScript exception that flies through the module.
//!
//! A JavaScript exception thrown while Rust code is running (from JavaScript the
//! Rust code called, or a `RangeError` when the JS stack runs out) does not
//! unwind the Rust frames: with `panic = "abort"` (the only choice on stable
//! Rust for wasm32) they have no unwinding code, so the exception passes through
//! them to the caller in JavaScript, and whatever the frames held stays held:
//!
//! - the **wasm shadow stack**: each Rust frame moves the `__stack_pointer`
//!   global down on entry and back on return. Frames an exception abandons never
//!   move it back, so every such exception leaks the frames' part of the 1 MiB
//!   stack; after a thousand or two, calls run off its end (`memory access out
//!   of bounds`, `unreachable`) and the module is dead, for every `Robot`;
//! - **wasm-bindgen's borrow** of the object (0.2.130 keeps each exported object
//!   in an `Rc<WasmRefCell<_>>`; a method borrows it for the call, `&mut self`
//!   exclusively): left borrowed, the object answers every later `&mut self`
//!   call with "recursive use of an object detected which would lead to unsafe
//!   aliasing in rust", and `free()` with "attempted to take ownership of Rust
//!   value while it was borrowed";
//! - anything the frames owned on the heap (it leaks).
//!
//! wasm-bindgen 0.2.130 rewinds the shadow stack at its export boundary only
//! for builds with `panic = "unwind"` (nightly Rust, `-Zbuild-std`), where its
//! `export_sp_restore` transform wraps each export in a `catch_all`.
//!
//! The kit defends at three depths:
//!
//! 1. **No exception of the caller's making reaches Rust**: the argument readers
//!    ([`super::input`]) call JavaScript only through bindings that catch, and
//!    read everything before a method computes; a throwing getter, a revoked
//!    `Proxy`, a `toJSON` that throws all become `Error`s.
//! 2. **Nothing stays borrowed**: the methods take `&self` (a shared borrow,
//!    which a later call can share), and the scratch space a computation writes is
//!    taken out of the `Robot` for the call and put back after
//!    ([`super::Robot`]'s `scratch`); an abandoned call loses its scratch, and
//!    the next call makes a fresh one.
//! 3. **The shadow stack is rewound** by the guard below, around every method of
//!    the module's classes in JavaScript (`Robot` and, with the `check` feature,
//!    `Exercise` from the start; `Viewer` from the first one made, as making one
//!    needs a canvas and a GPU): it notes `__stack_pointer` before the call
//!    and puts it back if an exception comes out. It catches what no Rust code
//!    can: a `RangeError` from the JS stack running out inside the module (a call
//!    made near the JS stack limit), and the exceptions wasm-bindgen's own glue
//!    throws through the module (a call on a freed `Robot`: "null pointer passed
//!    to rust").
//!
//! The build exports `__stack_pointer` for the guard (`scripts/build-wasm.sh`
//! links with `--export=__stack_pointer`); without it the guard does nothing.
//!
//! What remains, after an exception that abandons Rust frames (only the JS stack
//! running out inside the module, or a bug): the heap memory those frames owned
//! leaks (a call's scratch, a few KiB); wasm-bindgen's shared borrow of that
//! `Robot` stays counted, so its `free()` reports "attempted to take ownership of
//! Rust value while it was borrowed" and its memory is not reclaimed, though the
//! `Robot` keeps answering; and if the stack runs out while wasm-bindgen's own
//! runtime holds one of its borrows (its table of JS values, its string cache),
//! that stays taken and every later call of the module traps (`unreachable`).
//! The last is rare: 200 runs down to the stack limit calling `ik` at every
//! depth (some 2,000 calls abandoned inside the module) met it once, `fk` and
//! `rne` never (tests/node/stack.test.mjs runs those). Preventing it would take a
//! probe of the JS stack before each call, and the cheapest found (a 200-deep JS
//! recursion) cost microseconds per call and still missed calls whose code V8
//! compiled on first use. Calling the kit with the JS stack nearly spent is the
//! one way left to break it.

use wasm_bindgen::prelude::*;

use super::Robot;

// The guard. `guardClass` wraps every method, getter and static method of the
// class of `instance` (one of wasm-bindgen's generated classes), once per class,
// then frees `instance` if asked (it was made only to reach the class). Names
// starting with `__` are wasm-bindgen's internals and are left alone. It costs a
// read of the stack pointer and a `try` per call: some 10 ns.
#[wasm_bindgen(module = "/src/api/glue.js")]
extern "C" {
    /// Wraps the methods of `instance`'s class (see above), once; frees
    /// `instance` when `free`. `false` if the module does not export its stack
    /// pointer. Catches, so a failure leaves the class as it was.
    #[wasm_bindgen(js_name = guardClass, catch)]
    fn guard_class(instance: &JsValue, exports: &JsValue, free: bool) -> Result<bool, JsValue>;
}

/// Guards the class of `instance`, an object of one of the module's classes that
/// the caller goes on using (the first `Viewer`: one cannot be made without a
/// canvas and a GPU, so its class is guarded when the first one is made, before
/// JavaScript sees it). A later call for the same class does nothing.
#[cfg(feature = "view")]
pub(crate) fn guard_class_of(instance: &JsValue) {
    // A failure leaves the class unguarded, as at start.
    let _ = guard_class(instance, &wasm_bindgen::exports(), false);
}

/// Installs the guard on the `Robot` class (and `Exercise`, with the `check`
/// feature) when the module starts.
#[wasm_bindgen(start)]
fn install() {
    super::install_panic_hook();
    let exports = wasm_bindgen::exports();
    // The smallest preset, only to reach the class.
    if let Ok(model) = crate::model::presets::preset("planar2r") {
        // A failure (a JavaScript without `Reflect`?) leaves the class unguarded.
        let _ = guard_class(&JsValue::from(Robot::of(model)), &exports, true);
    }
    #[cfg(feature = "check")]
    if let Ok(exercise) = super::exercise::Exercise::smallest() {
        let _ = guard_class(&JsValue::from(exercise), &exports, true);
    }
}
