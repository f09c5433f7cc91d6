//! Heap measurement: a counting global allocator and a scoped measurement API.
//!
//! The planner benchmark reports every byte D* Lite allocates (its cost map included), at the
//! peak, per cell. Only an allocator sees all of those bytes, so the binary that runs the
//! benchmark declares, once:
//!
//! ```
//! #[global_allocator]
//! static ALLOC: wmr_nav_bench::alloc::CountingAlloc = wmr_nav_bench::alloc::CountingAlloc;
//!
//! # fn main() {
//! let (v, memory) = wmr_nav_bench::alloc::measure(|| vec![7u8; 1000]);
//! assert!(memory.expect("counting").peak_bytes >= v.len());
//! # }
//! ```
//!
//! and the benchmark wraps what it measures in [`measure`]. Counting is switched on only inside
//! [`measure`], and only for the thread that calls it: while no measurement runs anywhere, the
//! allocator forwards every call to the system allocator after one relaxed load of a global
//! counter, so every other command of the binary, and every timing the benchmarks take, runs on
//! what is in effect the system allocator. While a measurement runs, each allocation also reads a
//! thread-local flag, and the measuring thread's allocations update two thread-local counters.
//! The benchmarks measure memory in their own step, never inside a timed section.
//!
//! What a measurement sees is what its thread allocates and frees: it suits single-threaded
//! sections (D* Lite's construction and first plan); work handed to other threads is not
//! counted, and neither is noise from them. A program whose global allocator is not
//! [`CountingAlloc`] gets `None` from [`measure`] instead of wrong numbers.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Measurements running in the process (the allocator looks at its thread only if some are).
static RUNNING: AtomicUsize = AtomicUsize::new(0);

/// A thread's counters: bytes allocated minus bytes freed since its measurement started
/// (negative if it freed more than it allocated), and their highest value.
#[derive(Debug, Clone, Copy, Default)]
struct Counters {
    on: bool,
    live: isize,
    peak: isize,
}

thread_local! {
    // Const-initialised and without a destructor: usable from inside the allocator, at any
    // point of a thread's life.
    static COUNTERS: Cell<Counters> = const { Cell::new(Counters { on: false, live: 0, peak: 0 }) };
}

/// The system allocator, counting what a thread allocates while it runs a [`measure`].
#[derive(Debug, Clone, Copy, Default)]
pub struct CountingAlloc;

#[allow(unsafe_code)]
// SAFETY: every call is forwarded unchanged to the system allocator; only counters are added.
unsafe impl GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded with the caller's layout.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            count(layout.size(), 0);
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded with the caller's layout.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            count(layout.size(), 0);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded with the caller's pointer and layout.
        unsafe { System.dealloc(ptr, layout) };
        count(0, layout.size());
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: forwarded with the caller's arguments.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            count(new_size, layout.size());
        }
        p
    }
}

/// Counts `added` bytes allocated and `freed` bytes freed, if this thread is measuring.
#[inline]
fn count(added: usize, freed: usize) {
    if RUNNING.load(Ordering::Relaxed) == 0 {
        return;
    }
    let _ = COUNTERS.try_with(|c| {
        let mut k = c.get();
        if k.on {
            let bytes = |n: usize| isize::try_from(n).unwrap_or(isize::MAX);
            k.live = k.live.saturating_add(bytes(added)).saturating_sub(bytes(freed));
            k.peak = k.peak.max(k.live);
            c.set(k);
        }
    });
}

/// What a measured section allocated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Memory {
    /// The peak of the bytes allocated and not yet freed, above the level at the start.
    pub peak_bytes: usize,
    /// Bytes allocated minus bytes freed by the end (negative if the section freed memory it had
    /// not allocated).
    pub net_bytes: isize,
}

/// Runs `f` with counting on for this thread and returns its result and what this thread
/// allocated meanwhile; `None` if the global allocator is not [`CountingAlloc`]. Measurements may
/// run on several threads at once, and may nest (the outer one includes the inner one).
pub fn measure<T>(f: impl FnOnce() -> T) -> (T, Option<Memory>) {
    let scope = Scope::start();
    let out = f();
    let inner = COUNTERS.with(Cell::get);
    // The counters move only if this allocator is the global one.
    let probe = std::hint::black_box(Box::new(0u64));
    let counting = COUNTERS.with(Cell::get).live != inner.live;
    drop(probe);
    COUNTERS.with(|c| c.set(inner));
    drop(scope);
    let memory =
        Memory { peak_bytes: usize::try_from(inner.peak).unwrap_or(0), net_bytes: inner.live };
    (out, counting.then_some(memory))
}

/// A running measurement; dropping it (also when the measured code panics) gives the thread its
/// outer measurement back, with this one's bytes added.
struct Scope {
    outer: Counters,
}

impl Scope {
    fn start() -> Self {
        RUNNING.fetch_add(1, Ordering::SeqCst);
        Self { outer: COUNTERS.with(|c| c.replace(Counters { on: true, live: 0, peak: 0 })) }
    }
}

impl Drop for Scope {
    fn drop(&mut self) {
        let (o, inner) = (self.outer, COUNTERS.with(Cell::get));
        COUNTERS.with(|c| {
            c.set(Counters {
                on: o.on,
                live: o.live.saturating_add(inner.live),
                peak: o.peak.max(o.live.saturating_add(inner.peak)),
            })
        });
        RUNNING.fetch_sub(1, Ordering::SeqCst);
    }
}
