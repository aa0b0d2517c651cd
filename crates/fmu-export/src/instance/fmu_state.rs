//! FMU states: snapshots of an instance's core behind handles, and their
//! serialized form.

use super::*;

impl<M: Model> Instance<M> {
    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            magic: snapshot_magic::<M>(),
            core: self.core.clone(),
        }
    }

    fn restore(&mut self, s: &Snapshot<M>) {
        self.core = s.core.clone();
    }
}

/// Borrows the snapshot behind an fmi3FMUState handle.
///
/// # Safety
/// A non-NULL handle must come from this FMU's fmi3GetFMUState or
/// fmi3DeserializeFMUState and not be freed (FMI contract); the magic word
/// rejects freed and foreign handles that still map memory.
unsafe fn snapshot_ref<'a, M: Model>(state: *mut c_void) -> Result<&'a Snapshot<M>, String> {
    if state.is_null() {
        return Err("FMUState is NULL".into());
    }
    let s = state as *const Snapshot<M>;
    // SAFETY: see the function's contract; `magic` is the first field of
    // the repr(C) struct, read raw before any reference exists.
    let magic_word = unsafe { std::ptr::addr_of!((*s).magic).read() };
    if magic_word != snapshot_magic::<M>() {
        return Err("FMUState is not a state of this FMU (or was freed)".into());
    }
    // SAFETY: the magic word says it is a live snapshot of `M`.
    Ok(unsafe { &*s })
}

/// Stores `snapshot` in `*slot`, reusing the snapshot already there.
///
/// # Safety
/// `slot` must be writable; `*slot` NULL or a live handle of this FMU.
unsafe fn store<M: Model>(slot: *mut *mut c_void, snapshot: Snapshot<M>) -> Result<(), String> {
    // SAFETY: slot checked non-NULL by the callers, writable by contract.
    let current = unsafe { *slot };
    if current.is_null() {
        // SAFETY: as above.
        unsafe { *slot = Box::into_raw(Box::new(snapshot)) as *mut c_void };
    } else {
        // SAFETY: a live handle of ours (checked by snapshot_ref).
        unsafe { snapshot_ref::<M>(current)? };
        // SAFETY: checked live above; overwritten in place as FMI allows.
        unsafe { *(current as *mut Snapshot<M>) = snapshot };
    }
    Ok(())
}

/// fmi3GetFMUState: a new state, or the one in `*state` overwritten.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` must be NULL or writable.
pub unsafe fn get_fmu_state<M: Model>(
    ptr: *mut c_void,
    function: &str,
    state: *mut *mut c_void,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::GetFmuState, |inst| {
        if state.is_null() {
            return Err("FMUState is NULL".into());
        }
        // SAFETY: non-NULL, writable by contract.
        unsafe { store::<M>(state, inst.snapshot())? };
        Ok(ffi::OK)
    })
}

/// fmi3SetFMUState: the instance continues exactly from the state.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` must be a live handle of this FMU or NULL.
pub unsafe fn set_fmu_state<M: Model>(
    ptr: *mut c_void,
    function: &str,
    state: *mut c_void,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::SetFmuState, |inst| {
        // SAFETY: see snapshot_ref.
        let s = unsafe { snapshot_ref::<M>(state)? };
        inst.restore(s);
        Ok(ffi::OK)
    })
}

/// fmi3FreeFMUState: frees `*state` and sets it to NULL (NULL is a no-op).
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` must be NULL or writable.
pub unsafe fn free_fmu_state<M: Model>(
    ptr: *mut c_void,
    function: &str,
    state: *mut *mut c_void,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::FreeFmuState, |_| {
        if state.is_null() {
            return Err("FMUState is NULL".into());
        }
        // SAFETY: non-NULL, writable by contract.
        let current = unsafe { *state };
        if current.is_null() {
            return Ok(ffi::OK);
        }
        // SAFETY: checked live; it came from Box::into_raw in `store`.
        unsafe {
            snapshot_ref::<M>(current)?;
            let mut boxed = Box::from_raw(current as *mut Snapshot<M>);
            boxed.magic = 0;
            drop(boxed);
            *state = std::ptr::null_mut();
        }
        Ok(ffi::OK)
    })
}

/// fmi3SerializedFMUStateSize.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` a live handle of this FMU; `size` writable.
pub unsafe fn serialized_size<M: Model>(
    ptr: *mut c_void,
    function: &str,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::SerializedFmuStateSize, |_| {
        if size.is_null() {
            return Err("size is NULL".into());
        }
        // SAFETY: see snapshot_ref.
        let s = unsafe { snapshot_ref::<M>(state)? };
        // SAFETY: non-NULL, writable by contract.
        unsafe { *size = s.to_bytes().len() };
        Ok(ffi::OK)
    })
}

/// fmi3SerializeFMUState.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` a live handle of this FMU; `bytes` writable for `size` bytes.
pub unsafe fn serialize<M: Model>(
    ptr: *mut c_void,
    function: &str,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::SerializeFmuState, |_| {
        // SAFETY: see snapshot_ref.
        let s = unsafe { snapshot_ref::<M>(state)? };
        let data = s.to_bytes();
        if size < data.len() {
            return Err(format!(
                "size = {size} is smaller than the serialized state ({} bytes, see fmi3SerializedFMUStateSize)",
                data.len()
            ));
        }
        // SAFETY: size bytes writable by contract, checked non-NULL by slice_mut.
        let out = unsafe { slice_mut(bytes, data.len(), "serializedState")? };
        out.copy_from_slice(&data);
        Ok(ffi::OK)
    })
}

/// fmi3DeserializeFMUState: a new (or overwritten) state from bytes.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `bytes` readable for `size` bytes; `state` NULL or writable.
pub unsafe fn deserialize<M: Model>(
    ptr: *mut c_void,
    function: &str,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::DeserializeFmuState, |inst| {
        if state.is_null() {
            return Err("FMUState is NULL".into());
        }
        // SAFETY: size bytes readable by contract.
        let data = unsafe { slice(bytes, size, "serializedState")? };
        let snapshot = Snapshot::<M>::from_bytes(data, inst.resources.as_deref())?;
        // SAFETY: non-NULL, writable by contract.
        unsafe { store::<M>(state, snapshot)? };
        Ok(ffi::OK)
    })
}
