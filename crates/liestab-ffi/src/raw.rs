//! Every pointer the C caller passes is read or written here, and nowhere else: each is
//! checked for NULL and for its type's alignment first (a refusal is a status, never a
//! dereference). What cannot be checked (that the pointer is valid for the length the
//! header states, and not aliased during the call) is the caller's contract, stated in the
//! `# Safety` section of every entry point in `entry.rs`, the only callers of these
//! functions.
#![allow(unsafe_code)]

use core::ffi::{c_char, c_void};
use core::fmt::{self, Write};
use core::mem::{align_of, size_of};
use core::ptr;

use crate::status::Status;

/// Refuses a NULL or misaligned pointer.
fn check<T>(p: *const T) -> Result<(), Status> {
    if p.is_null() {
        Err(Status::NullPointer)
    } else if !(p as usize).is_multiple_of(align_of::<T>()) {
        Err(Status::MisalignedPointer)
    } else {
        Ok(())
    }
}

/// Copies `K` values from `p`.
pub(crate) fn read<T: Copy, const K: usize>(p: *const T) -> Result<[T; K], Status> {
    check(p)?;
    // SAFETY: `p` is non-null and aligned (checked); the caller's contract is that it points
    // to `K` initialised values of `T` (`T` is a float, an integer or a `#[repr(C)]` struct of
    // them, valid for every bit pattern), alive for the call. `[T; K]` has `T`'s alignment.
    Ok(unsafe { ptr::read(p.cast::<[T; K]>()) })
}

/// Copies one value from `p`.
pub(crate) fn read_one<T: Copy>(p: *const T) -> Result<T, Status> {
    read::<T, 1>(p).map(|[v]| v)
}

/// Writes `K` values to `p`.
pub(crate) fn write<T: Copy, const K: usize>(p: *mut T, values: [T; K]) -> Result<(), Status> {
    check(p)?;
    // SAFETY: `p` is non-null and aligned (checked); the caller's contract is that it points
    // to room for `K` values of `T`, writable and not read by anyone else during the call.
    // `T: Copy` has no drop glue, so overwriting needs no read of the old bits.
    unsafe { ptr::write(p.cast::<[T; K]>(), values) };
    Ok(())
}

/// Writes `R` rows of `C` values to `p`, row after row.
pub(crate) fn write_nested<T: Copy, const R: usize, const C: usize>(
    p: *mut T,
    rows: [[T; C]; R],
) -> Result<(), Status> {
    // `[T; C]` has `T`'s alignment and no padding, so `p` as `*mut [T; C]` is checked alike.
    write(p.cast::<[T; C]>(), rows)
}

/// The handle behind `p`, for the duration of the call.
pub(crate) fn handle<'a, H>(p: *mut H) -> Result<&'a mut H, Status> {
    check(p)?;
    // SAFETY: `p` is non-null and aligned (checked); the caller's contract is that it came
    // from `init` or `create` (so it points to an initialised `H`), is not freed, and is not
    // used by another thread during the call, so this is the only reference to it.
    Ok(unsafe { &mut *p })
}

/// Moves `value` into the caller's storage of `size` bytes.
pub(crate) fn init<H>(storage: *mut c_void, size: usize, value: H) -> Result<(), Status> {
    let p = storage.cast::<H>();
    check(p)?;
    if size < size_of::<H>() {
        return Err(Status::StorageTooSmall);
    }
    // SAFETY: `p` is non-null and aligned for `H` (checked) and the caller gives `size`
    // writable bytes there, at least `size_of::<H>()` (checked). What was there before is
    // overwritten without being dropped: the caller's bytes are not an `H` yet (a handle
    // initialised again leaks nothing, its types own no memory).
    unsafe { ptr::write(p, value) };
    Ok(())
}

/// Moves `value` to the heap and writes the pointer to `*out`.
#[cfg(feature = "std")]
pub(crate) fn create<H>(out: *mut *mut H, value: H) -> Result<(), Status> {
    check(out)?;
    let p = std::boxed::Box::into_raw(std::boxed::Box::new(value));
    // SAFETY: `out` is non-null and aligned (checked); the caller gives room for one pointer.
    unsafe { ptr::write(out, p) };
    Ok(())
}

/// Frees what [`create`] allocated; NULL is ignored (as `free(NULL)` is in C).
#[cfg(feature = "std")]
pub(crate) fn free<H>(p: *mut H) {
    if p.is_null() {
        return;
    }
    // SAFETY: the caller's contract is that a non-null `p` came from `create` (so from
    // `Box::into_raw` of an `H`) and is freed once; nothing uses it afterwards.
    drop(unsafe { std::boxed::Box::from_raw(p) });
}

/// Writes `message` to `buf` (`capacity` bytes), truncated at a character boundary and
/// always NUL-terminated when `capacity > 0`; returns the message's full length in bytes
/// (without the NUL), as `snprintf` does. A NULL `buf` with `capacity` 0 only measures.
pub(crate) fn write_message(
    buf: *mut c_char,
    capacity: usize,
    message: impl fmt::Display,
) -> Result<usize, Status> {
    let mut sink = Sink { buf, room: 0, len: 0 };
    if capacity > 0 {
        check(buf)?;
        sink.room = capacity - 1;
    }
    // Sink's `write_str` never fails, and the messages' Display impls only write.
    let _ = write!(sink, "{message}");
    if capacity > 0 {
        let end = sink.len.min(sink.room);
        // SAFETY: `buf` is non-null (checked) and the caller gives `capacity` writable bytes;
        // `end <= capacity - 1`.
        unsafe { ptr::write(buf.add(end), 0) };
    }
    Ok(sink.len)
}

/// Copies what fits of a message into the caller's buffer and counts all of it.
struct Sink {
    buf: *mut c_char,
    /// Bytes that may be written (the capacity less the NUL).
    room: usize,
    /// Bytes of the message so far (written or not).
    len: usize,
}

impl Write for Sink {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let free = self.room.saturating_sub(self.len);
        // Never split a character: the C side may print the buffer as UTF-8.
        let mut take = s.len().min(free);
        while !s.is_char_boundary(take) {
            take -= 1;
        }
        if self.len < self.room && take > 0 {
            // SAFETY: `buf` is non-null when `room > 0` (checked by `write_message`), and
            // `len + take <= room < capacity`: the bytes lie in the caller's buffer, which
            // does not overlap `s` (a Rust string).
            unsafe {
                ptr::copy_nonoverlapping(s.as_ptr().cast::<c_char>(), self.buf.add(self.len), take)
            };
        }
        // Once a character did not fit, nothing after it is written either.
        if take < s.len() {
            self.room = self.room.min(self.len + take);
        }
        self.len += s.len();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::write_message;

    /// The bytes written for `message` into `capacity` bytes, and the length returned.
    fn written(message: &str, capacity: usize) -> (Vec<u8>, usize) {
        let mut buf = vec![0x7f as core::ffi::c_char; capacity + 2];
        let len = write_message(buf.as_mut_ptr(), capacity, message).expect("a valid buffer");
        (buf.iter().map(|b| *b as u8).collect(), len)
    }

    #[test]
    fn a_truncated_message_keeps_whole_characters_and_its_full_length() {
        // "é" is two bytes: with room for 2 bytes after "a" only "a" fits whole.
        let (buf, len) = written("aé b", 3);
        assert_eq!((&buf[..3], len), (&b"a\0\x7f"[..], 5));
        let (buf, len) = written("aé b", 4);
        assert_eq!((&buf[..4], len), ("aé\0".as_bytes(), 5));
        let (buf, len) = written("aé b", 6);
        assert_eq!((&buf[..8], len), ("aé b\0\x7f\x7f".as_bytes(), 5));
        // Nothing is written with no capacity, even through NULL.
        assert_eq!(write_message(core::ptr::null_mut(), 0, "abc"), Ok(3));
    }
}
