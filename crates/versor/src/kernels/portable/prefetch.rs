//! Cache prefetch hints: none in portable code, so these do nothing.

/// A hint to bring the cache line holding `x` closer for reading: nothing here.
#[inline(always)]
pub(crate) fn prefetch_read<T>(x: &T) {
    let _ = x;
}

/// A hint to bring the cache line holding `x` closer for writing: nothing here.
#[inline(always)]
pub(crate) fn prefetch_write<T>(x: &T) {
    let _ = x;
}
