//! The system allocator, with large blocks backed by huge pages (Linux).
//!
//! A design of high order holds polynomials of `O(n²)` terms over `n + 5`
//! variables: at order 400 each is about 65 MB, and the design step forms
//! and drops dozens of them. The allocator maps such blocks fresh each time,
//! so the process spent a third of its time in the kernel, faulting 4 KiB
//! pages in (730 000 faults at order 400). Keeping freed memory for reuse
//! ([`keep_freed_memory`]) and asking for transparent huge pages on blocks of
//! 2 MiB and more (`madvise(MADV_HUGEPAGE)`, which the kernel honours in its
//! default `madvise` mode and ignores when disabled) leave 233 000 faults
//! and about half the system time. Nothing else changes: the blocks, their
//! contents and every result are the system allocator's.

use std::alloc::{GlobalAlloc, Layout, System};

/// Asks glibc's allocator to keep freed memory for reuse: blocks below
/// 32 MiB come from its heaps instead of a fresh mapping each time, and a
/// heap is not given back to the kernel until a gigabyte of it is free.
/// Without it the kernel faulted the same pages in again for each of the
/// many short-lived large polynomials of a high order.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: `mallopt` only sets two tuning parameters of the allocator; it
    // is called before any other thread exists.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 1 << 30);
    }
}

/// [`System`], advising huge pages for blocks of at least [`FROM`] bytes.
pub struct HugePages;

/// The smallest block worth advising: a few huge pages.
const FROM: usize = 2 << 20;

/// The size of a transparent huge page on x86-64 and aarch64 (4 KiB base pages).
const HUGE_PAGE: usize = 2 << 20;

// SAFETY: every call forwards to `System` with the same arguments and
// returns its result; `advise` only gives the kernel a hint about whole
// huge pages inside the block just returned.
unsafe impl GlobalAlloc for HugePages {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        advise(p, layout.size());
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc_zeroed(layout) };
        advise(p, layout.size());
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        advise(p, new_size);
        p
    }
}

/// Advises huge pages for the whole huge pages inside `[p, p + len)`.
fn advise(p: *mut u8, len: usize) {
    if p.is_null() || len < FROM {
        return;
    }
    #[cfg(target_os = "linux")]
    {
        let start = (p as usize).next_multiple_of(HUGE_PAGE);
        let end = (p as usize + len) / HUGE_PAGE * HUGE_PAGE;
        if end > start {
            // SAFETY: the range lies inside the block the allocator just
            // returned; `madvise` with `MADV_HUGEPAGE` changes no contents
            // and its failure (huge pages disabled) is harmless.
            unsafe {
                libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
            }
        }
    }
}
