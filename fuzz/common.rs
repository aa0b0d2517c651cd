// The api targets' shared input reader and invariants (included by
// fuzz/api.rs and fuzz/api2.rs).

struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> Option<u8> {
        let (&b, rest) = self.0.split_first()?;
        self.0 = rest;
        Some(b)
    }
    fn u32(&mut self) -> Option<u32> {
        Some(u32::from_le_bytes([self.u8()?, self.u8()?, self.u8()?, self.u8()?]))
    }
    fn f64(&mut self) -> Option<f64> {
        // Mostly physical-looking numbers, sometimes raw bit patterns (NaN, inf, huge).
        match self.u8()? % 4 {
            0 => Some(f64::from_bits(u64::from(self.u32()?) << 32 | u64::from(self.u32()?))),
            1 => Some(f64::from(self.u8()?) * 1e-3),
            2 => Some(f64::from(self.u32()? % 200_000) * 0.001),
            _ => Some(-f64::from(self.u8()?)),
        }
    }
}

fn ok(status: u32) -> bool {
    assert!(status == 0 || status == 3, "status {status}");
    status == 0
}

fn check_finite(status: u32, vr: u32, values: &[f64]) {
    if ok(status) {
        assert!(values.iter().all(|v| v.is_finite()), "non-finite value {values:?} at vr {vr}");
    }
}
