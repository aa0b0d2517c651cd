//! fmi3GetDirectionalDerivative over the affine inputs a model declares.

use super::*;

/// fmi3GetDirectionalDerivative: sensitivity = ∂unknowns/∂knowns · seed
/// for the current step, as the outputs would be once the knowns are set
/// (so also right after a step, while the inputs are held). Knowns must be
/// among [`Model::AFFINE_INPUTS`], unknowns Float64 outputs.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// Each array must hold as many elements as its count says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn directional_derivative<M: Model>(
    ptr: *mut c_void,
    function: &str,
    unknowns: *const ValueReference,
    nu: usize,
    knowns: *const ValueReference,
    nk: usize,
    seed: *const f64,
    ns: usize,
    sensitivity: *mut f64,
    nsens: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::GetDirectionalDerivative, |inst| {
        if ns != nk || nsens != nu {
            return Err(format!(
                "nSeed = {ns} must equal nKnowns = {nk} and nSensitivity = {nsens} nUnknowns = {nu}"
            ));
        }
        // SAFETY: lengths by the FMI contract.
        let unknowns = unsafe { slice(unknowns, nu, "unknowns")? };
        // SAFETY: as above.
        let knowns = unsafe { slice(knowns, nk, "knowns")? };
        // SAFETY: as above.
        let seed = unsafe { slice(seed, ns, "seed")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(sensitivity, nsens, "sensitivity")? };
        inst.directional_derivative(unknowns, knowns, seed, out)?;
        Ok(ffi::OK)
    })
}

impl<M: Model> Instance<M> {
    fn directional_derivative(
        &mut self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let mut scale = f64::INFINITY;
        for (&vr, &s) in knowns.iter().zip(seed) {
            let &(_, nominal) =
                M::AFFINE_INPUTS
                    .iter()
                    .find(|(input, _)| *input == vr)
                    .ok_or_else(|| {
                        let names: Vec<_> = M::AFFINE_INPUTS
                            .iter()
                            .map(|(v, _)| M::VARIABLES[*v as usize].name)
                            .collect();
                        format!(
                        "value reference {vr} is not a known this FMU gives derivatives for ({})",
                        if names.is_empty() { "none".to_string() } else { names.join(", ") }
                    )
                    })?;
            if !s.is_finite() {
                return Err(format!("seed {s} is not finite"));
            }
            if s != 0.0 {
                scale = scale.min(nominal / s.abs());
            }
        }
        for &vr in unknowns {
            let v = self.variable(vr, Kind::Float64)?;
            if v.causality != Causality::Output {
                return Err(format!("{} is not an output", v.name));
            }
        }
        if scale == f64::INFINITY {
            out.fill(0.0);
            return Ok(());
        }
        if self.core.rebuild {
            self.build()?;
        }
        // Both evaluations as if the master had just set the knowns; the
        // instance's own values and trial come back by recalculation.
        let kept = self.core.values.clone();
        let inputs_time = self.core.inputs_time;
        self.core.inputs_time = self.core.time;
        let result = (|| {
            self.calculate()?;
            let base: Vec<f64> = unknowns
                .iter()
                .map(|&vr| self.core.values.f64(vr))
                .collect();
            for (&vr, &s) in knowns.iter().zip(seed) {
                self.core.values.set_f64(vr, kept.f64(vr) + scale * s);
            }
            self.calculate()?;
            for ((o, &vr), b) in out.iter_mut().zip(unknowns).zip(&base) {
                *o = (self.core.values.f64(vr) - b) / scale;
                if !o.is_finite() {
                    return Err(format!(
                        "the sensitivity of {} overflows for this seed",
                        M::VARIABLES[vr as usize].name
                    ));
                }
            }
            Ok(())
        })();
        self.core.values = kept;
        self.core.inputs_time = inputs_time;
        self.core.recalculate = true;
        result
    }
}
