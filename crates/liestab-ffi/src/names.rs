//! Names as C strings, built at compile time: the system's names are `&str` constants
//! without a NUL, so they are packed, each followed by a NUL, into one static byte array.

use core::ffi::c_char;

/// The bytes of `names` packed with a NUL after each.
pub const fn packed_len(names: &[&str]) -> usize {
    let mut total = 0;
    let mut k = 0;
    while k < names.len() {
        total += names[k].len() + 1;
        k += 1;
    }
    total
}

/// `names` packed, each followed by a NUL (`L` is [`packed_len`]).
pub const fn pack<const L: usize>(names: &[&str]) -> [u8; L] {
    let mut out = [0u8; L];
    let (mut k, mut at) = (0, 0);
    while k < names.len() {
        let bytes = names[k].as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            out[at] = bytes[i];
            at += 1;
            i += 1;
        }
        at += 1;
        k += 1;
    }
    out
}

/// Name `k` in a packed array (NUL-terminated, static), or NULL past the last.
pub fn name(packed: &'static [u8], k: usize) -> *const c_char {
    let mut rest = packed;
    for _ in 0..k {
        match rest.iter().position(|b| *b == 0) {
            Some(end) => rest = &rest[end + 1..],
            None => return core::ptr::null(),
        }
    }
    if rest.is_empty() {
        core::ptr::null()
    } else {
        rest.as_ptr().cast()
    }
}
