//! Entering a call: the handle check (a raw read of the magic word, then
//! the one reference), the mode check and the error and panic handling, and
//! the borrowing of the C arrays a call passes.

use super::*;

/// The live instance of `M` behind `ptr`, or `None`.
///
/// # Safety
/// `ptr` must be NULL or point to memory at least as large as an
/// `Instance<M>` header that is readable (by the FMI contract: a pointer
/// that our fmi3Instantiate* returned and fmi3FreeInstance has not freed).
/// The magic word, read before any reference to the instance is formed,
/// refuses NULL, the instances of our other FMUs, and freed instances whose
/// memory still holds the cleared word; it cannot make reading memory that
/// was returned to the allocator defined.
#[inline(always)]
pub unsafe fn live<'a, M: Model>(ptr: *mut c_void) -> Option<&'a mut Instance<M>> {
    if ptr.is_null() {
        return None;
    }
    let inst = ptr as *mut Instance<M>;
    // SAFETY: non-NULL and readable for a header by the contract above;
    // `magic` is the first field of the repr(C) struct, read without
    // forming a reference.
    let magic_word = unsafe { std::ptr::addr_of!((*inst).magic).read() };
    if magic_word != magic::<M>() {
        return None;
    }
    // SAFETY: the magic word says this is a live instance of `M`, which
    // only our Box::into_raw made; the importer calls it from one thread
    // at a time (FMI contract), so this is the only reference.
    Some(unsafe { &mut *inst })
}

/// Runs `body` on the instance if [`Call::allowed`] has its mode (`None`, a handle
/// [`live`] refused, is fmi3Error without a log line: there is no logger to
/// use). Any error or panic becomes fmi3Error with one log line; a panic
/// also poisons the instance (see [`Mode::Poisoned`]).
#[inline(always)]
pub fn run<M: Model>(
    inst: Option<&mut Instance<M>>,
    function: &str,
    call: Call,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, String>,
) -> Status {
    let Some(inst) = inst else {
        return ffi::ERROR;
    };
    if !call.allowed().contains(&inst.core.mode) {
        inst.log(
            ffi::ERROR,
            &format!("{function}: not allowed in {:?} mode", inst.core.mode),
        );
        return ffi::ERROR;
    }
    let result = catch_unwind(AssertUnwindSafe(|| body(inst)));
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            inst.log(ffi::ERROR, &format!("{function}: {message}"));
            ffi::ERROR
        }
        Err(_) => {
            inst.core.mode = Mode::Poisoned;
            let recovery = if inst.is_fmi2() {
                "fmi2Reset, fmi2SetFMUstate and fmi2FreeInstance"
            } else {
                "fmi3Reset, fmi3SetFMUState and fmi3FreeInstance"
            };
            inst.log(
                ffi::ERROR,
                &format!(
                    "{function}: internal error (panic); the instance is poisoned: only \
                     {recovery} are allowed"
                ),
            );
            ffi::ERROR
        }
    }
}

/// Borrows a C array; NULL is allowed only for an empty one.
///
/// # Safety
/// `ptr` must point to `n` valid elements, as the FMI contract requires.
#[inline]
pub(super) unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(is_null(what));
    }
    // SAFETY: non-NULL and, by the caller's contract, n elements long.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// Borrows a mutable C array; NULL is allowed only for an empty one.
///
/// # Safety
/// `ptr` must point to `n` writable elements.
#[inline]
pub(super) unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(is_null(what));
    }
    // SAFETY: non-NULL and, by the caller's contract, n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

// The error messages are built out of line: inlined, their formatting
// made every call's frame larger and slower.
#[cold]
#[inline(never)]
pub(super) fn is_null(what: &str) -> String {
    format!("{what} is NULL")
}

#[inline]
pub(super) fn counts(nvr: usize, nv: usize) -> Result<(), String> {
    #[cold]
    #[inline(never)]
    fn mismatch(nvr: usize, nv: usize) -> String {
        format!(
            "nValues = {nv} does not match nValueReferences = {nvr} (all variables are scalars)"
        )
    }
    if nvr == nv {
        Ok(())
    } else {
        Err(mismatch(nvr, nv))
    }
}
