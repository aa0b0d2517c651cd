//! Getting and setting variables: the scalar types in one body, strings,
//! and the types an FMU has no variable of.

use super::*;

/// fmi3GetFloat64, fmi3GetInt32, fmi3GetInt64, fmi3GetUInt64 in one body.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `out` must hold `nvr` and `nv` elements.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_scalars<M: Model, T: Scalar>(
    ptr: *mut c_void,
    function: &str,
    vrs: *const ValueReference,
    nvr: usize,
    out: *mut T,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::GetValues, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(out, nv, "values")? };
        inst.prepare_get(vrs, T::KIND)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = T::read(&inst.core.values, vr).ok_or("stored value of another type")?;
        }
        Ok(ffi::OK)
    })
}

/// fmi3SetFloat64, fmi3SetInt32, fmi3SetInt64, fmi3SetUInt64 in one body.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `values` must hold `nvr` and `nv` elements.
#[allow(clippy::too_many_arguments)]
pub unsafe fn set_scalars<M: Model, T: Scalar>(
    ptr: *mut c_void,
    function: &str,
    vrs: *const ValueReference,
    nvr: usize,
    values: *const T,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::SetValues, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let values = unsafe { slice(values, nv, "values")? };
        inst.set(vrs, values, T::KIND, T::wrap)?;
        Ok(ffi::OK)
    })
}

/// fmi3GetString. The pointers stay valid until the next call on the instance.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `out` must hold `nvr` and `nv` elements.
pub unsafe fn get_strings<M: Model>(
    ptr: *mut c_void,
    function: &str,
    vrs: *const ValueReference,
    nvr: usize,
    out: *mut *const c_char,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::GetValues, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(out, nv, "values")? };
        inst.prepare_get(vrs, Kind::String)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = inst
                .core
                .values
                .c_str(vr)
                .ok_or("stored value of another type")?
                .as_ptr();
        }
        Ok(ffi::OK)
    })
}

/// fmi3SetString.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `values` must hold `nvr` and `nv` elements, each string NUL-terminated.
pub unsafe fn set_strings<M: Model>(
    ptr: *mut c_void,
    function: &str,
    vrs: *const ValueReference,
    nvr: usize,
    values: *const *const c_char,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::SetValues, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let values = unsafe { slice(values, nv, "values")? };
        if values.iter().any(|s| s.is_null()) {
            return Err("a string value is NULL".into());
        }
        // SAFETY: each non-NULL and NUL-terminated by the FMI contract.
        inst.set(vrs, values, Kind::String, |s| {
            Value::Str(unsafe { CStr::from_ptr(s) }.to_owned())
        })?;
        Ok(ffi::OK)
    })
}

/// Getters and setters of types this FMU has no variable of: an empty
/// call succeeds, any value reference is refused.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn no_variables_of_type<M: Model>(
    ptr: *mut c_void,
    function: &str,
    nvr: usize,
    getter: bool,
) -> Status {
    let call = if getter {
        Call::GetValues
    } else {
        Call::SetValues
    };
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, call, |_| {
        if nvr == 0 {
            Ok(ffi::OK)
        } else {
            Err("this FMU has no variable of this type".into())
        }
    })
}
