//! Cache prefetch hints (`prefetcht0`, `prefetchw`): they change no result.

/// Asks the CPU to bring the cache line holding `x` closer, for reading (`prefetcht0`).
#[inline(always)]
pub(crate) fn prefetch_read<T>(x: &T) {
    safe_arch::prefetch_t0(x);
}

/// As [`prefetch_read`], for writing (`prefetchw`: the line arrives owned, so the store that
/// follows does not wait for it).
#[inline(always)]
pub(crate) fn prefetch_write<T>(x: &T) {
    safe_arch::prefetch_et0(x);
}
