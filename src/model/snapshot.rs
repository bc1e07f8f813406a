//! A small, explicit binary format for saving the simulation state:
//! little-endian numbers, length-prefixed sequences. Reading never panics:
//! truncated or inconsistent bytes give an error.

use crate::solver::Vec3;

/// Appends values to a byte buffer.
pub struct Writer<'a> {
    pub out: &'a mut Vec<u8>,
}

impl Writer<'_> {
    pub fn f64(&mut self, x: f64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    pub fn bool(&mut self, b: bool) {
        self.out.push(u8::from(b));
    }
    pub fn vec3(&mut self, v: &Vec3) {
        for x in v.iter() {
            self.f64(*x);
        }
    }
    pub fn vec3s(&mut self, v: &[Vec3]) {
        self.u64(v.len() as u64);
        for x in v {
            self.vec3(x);
        }
    }
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
    }
}

/// Reads values back, failing cleanly on truncation.
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes }
    }

    fn take<const N: usize>(&mut self) -> Result<[u8; N], String> {
        if self.bytes.len() < N {
            return Err("saved state is truncated".to_string());
        }
        let (head, tail) = self.bytes.split_at(N);
        self.bytes = tail;
        let mut a = [0u8; N];
        a.copy_from_slice(head);
        Ok(a)
    }

    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take::<8>()?))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take::<8>()?))
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.take::<1>()?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "saved state holds {b} where a boolean was expected"
            )),
        }
    }
    pub fn vec3(&mut self) -> Result<Vec3, String> {
        Ok(Vec3::new(self.f64()?, self.f64()?, self.f64()?))
    }
    /// A length prefix, bounded by what the remaining bytes can hold.
    fn len(&mut self, item_bytes: usize) -> Result<usize, String> {
        let n = self.u64()?;
        if n > (self.bytes.len() / item_bytes) as u64 {
            return Err(format!("saved state announces {n} items but holds fewer"));
        }
        Ok(n as usize)
    }
    pub fn vec3s(&mut self) -> Result<Vec<Vec3>, String> {
        let n = self.len(24)?;
        (0..n).map(|_| self.vec3()).collect()
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    /// Fail unless every byte was consumed.
    pub fn finish(self) -> Result<(), String> {
        if self.bytes.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "saved state has {} unexpected trailing bytes",
                self.bytes.len()
            ))
        }
    }
}
