//! The one binary encoding of FMU states: little-endian numbers and
//! length-prefixed sequences ([`Writer`], [`Reader`]), sealed in a frame
//! ([`seal`], [`open`]) of magic, layout version, GUID, payload and
//! checksum.
//!
//! Everything an FMU saves goes through these two types: the FMI face's
//! own fields, the variable table's parameters and inputs, and the model's
//! dynamic state. Reading never panics: truncated, inconsistent or
//! corrupted bytes give an error message.

/// The layout version of every FMU state this build writes. Bump it
/// whenever any part of a saved state changes (the frame, the face's
/// fields, the table's settings or a model's payload); states of any other
/// version are refused with a message.
///
/// Version 1: the layout before the core/face split (per-model encodings).
/// Version 2: one encoding throughout (this module).
/// Version 3: Tether's payload ends with its last linear analysis.
/// Version 4: Tether's counters include the switch rejections, its scalars
/// the last peak tension and the state's largest tension, and the implicit
/// integrator's carried data the branches its Jacobian holds.
pub const LAYOUT_VERSION: u32 = 4;

/// Appends values to a byte buffer.
#[derive(Debug)]
pub struct Writer<'a> {
    out: &'a mut Vec<u8>,
}

impl<'a> Writer<'a> {
    /// A writer appending to `out`.
    pub fn new(out: &'a mut Vec<u8>) -> Self {
        Writer { out }
    }
    /// A double, bit for bit.
    pub fn f64(&mut self, x: f64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    /// An unsigned 64-bit integer.
    pub fn u64(&mut self, x: u64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    /// A signed 32-bit integer.
    pub fn i32(&mut self, x: i32) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    /// One byte.
    pub fn u8(&mut self, x: u8) {
        self.out.push(x);
    }
    /// A Boolean as one byte, 0 or 1.
    pub fn bool(&mut self, b: bool) {
        self.out.push(u8::from(b));
    }
    /// A length-prefixed sequence of doubles.
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
    }
    /// A length-prefixed byte string.
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.out.extend_from_slice(b);
    }
    /// An optional double: a presence byte, then the value when present.
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.bool(x.is_some());
        if let Some(x) = x {
            self.f64(x);
        }
    }
}

/// Reads values back in the order they were written.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    /// A reader over `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes }
    }

    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.bytes.len() < n {
            return Err(format!(
                "saved state is truncated: {n} more bytes expected, {} left",
                self.bytes.len()
            ));
        }
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        Ok(head)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }

    /// A double.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    /// An unsigned 64-bit integer.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    /// A signed 32-bit integer.
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    /// One byte.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.array::<1>()?[0])
    }
    /// A Boolean; any byte but 0 or 1 is an error.
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "saved state holds {b} where a boolean was expected"
            )),
        }
    }
    /// A length prefix of items of `item_bytes` each, bounded by what the
    /// remaining bytes can hold.
    pub fn len(&mut self, item_bytes: usize) -> Result<usize, String> {
        let n = self.u64()?;
        if n > (self.bytes.len() / item_bytes.max(1)) as u64 {
            return Err(format!("saved state announces {n} items but holds fewer"));
        }
        Ok(n as usize)
    }
    /// A length-prefixed sequence of doubles.
    pub fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    /// A length-prefixed byte string.
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.len(1)?;
        self.take(n)
    }
    /// An optional double written by [`Writer::opt_f64`].
    pub fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        Ok(if self.bool()? {
            Some(self.f64()?)
        } else {
            None
        })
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

/// FNV-1a, 64 bit: the frame's checksum.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Seal `payload` in a frame: `magic` (8 bytes, naming the face that wrote
/// it), [`LAYOUT_VERSION`], the GUID, the payload, and an FNV-1a checksum
/// of everything before it.
pub fn seal(magic: &[u8; 8], guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut b = Vec::with_capacity(40 + guid.len() + payload.len());
    b.extend_from_slice(magic);
    b.extend_from_slice(&LAYOUT_VERSION.to_le_bytes());
    let mut w = Writer::new(&mut b);
    w.bytes(guid.as_bytes());
    w.bytes(payload);
    let sum = fnv1a64(&b);
    b.extend_from_slice(&sum.to_le_bytes());
    b
}

/// Check a frame written by [`seal`] and return its payload. Checks, in
/// order: magic, layout version, lengths (truncation), trailing bytes,
/// checksum, GUID.
pub fn open<'a>(bytes: &'a [u8], magic: &[u8; 8], guid: &str) -> Result<&'a [u8], String> {
    let mut r = Reader::new(bytes);
    let head = r.take(8).map_err(|_| truncated(bytes.len()))?;
    if head != magic {
        return Err(format!(
            "FMU state has a wrong magic number (not an FMU state written by {})",
            String::from_utf8_lossy(magic)
        ));
    }
    let version = u32::from_le_bytes(
        r.take(4)
            .map_err(|_| truncated(bytes.len()))?
            .try_into()
            .map_err(|_| truncated(bytes.len()))?,
    );
    if version != LAYOUT_VERSION {
        return Err(format!(
            "FMU state has layout version {version}; this build of the FMU reads layout version {LAYOUT_VERSION} only (states saved by another build cannot be restored: save the state again with this build)"
        ));
    }
    let saved_guid = r.bytes()?;
    let payload = r.bytes()?;
    let body_end = bytes.len() - r.bytes.len();
    let sum = r.u64()?;
    if !r.bytes.is_empty() {
        return Err(format!(
            "FMU state has {} trailing bytes after the checksum",
            r.bytes.len()
        ));
    }
    if fnv1a64(&bytes[..body_end]) != sum {
        return Err("FMU state checksum mismatch: the data is corrupted".into());
    }
    if saved_guid != guid.as_bytes() {
        return Err(format!(
            "FMU state belongs to GUID {:?}, this FMU has GUID {guid:?}",
            String::from_utf8_lossy(saved_guid)
        ));
    }
    Ok(payload)
}

fn truncated(len: usize) -> String {
    format!("FMU state is truncated: {len} bytes")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_round_trip_and_truncation_is_an_error() {
        let mut out = Vec::new();
        let mut w = Writer::new(&mut out);
        w.f64(-0.0);
        w.i32(-7);
        w.bool(true);
        w.f64s(&[1.5, f64::NAN]);
        w.opt_f64(None);
        w.opt_f64(Some(2.0));
        let mut r = Reader::new(&out);
        assert_eq!(r.f64().unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.i32().unwrap(), -7);
        assert!(r.bool().unwrap());
        let v = r.f64s().unwrap();
        assert_eq!(v[0], 1.5);
        assert!(v[1].is_nan());
        assert_eq!(r.opt_f64().unwrap(), None);
        assert_eq!(r.opt_f64().unwrap(), Some(2.0));
        r.finish().unwrap();
        let mut r = Reader::new(&out[..5]);
        assert!(r.f64().unwrap_err().contains("truncated"));
        let mut r = Reader::new(&[2u8]);
        assert!(r.bool().is_err());
    }

    #[test]
    fn frames_check_magic_version_checksum_and_guid() {
        let blob = seal(b"TESTSTAT", "{g}", b"payload");
        assert_eq!(open(&blob, b"TESTSTAT", "{g}").unwrap(), b"payload");
        assert!(open(&blob, b"OTHRSTAT", "{g}")
            .unwrap_err()
            .contains("magic"));
        assert!(open(&blob, b"TESTSTAT", "{h}")
            .unwrap_err()
            .contains("GUID"));
        let mut bad = blob.clone();
        bad[33] ^= 1; // inside the payload
        assert!(open(&bad, b"TESTSTAT", "{g}")
            .unwrap_err()
            .contains("checksum"));
        let mut old = blob.clone();
        old[8..12].copy_from_slice(&1u32.to_le_bytes());
        let e = open(&old, b"TESTSTAT", "{g}").unwrap_err();
        assert!(
            e.contains("layout version 1")
                && e.contains(&format!("reads layout version {LAYOUT_VERSION}")),
            "{e}"
        );
        for n in 0..blob.len() {
            assert!(open(&blob[..n], b"TESTSTAT", "{g}").is_err());
        }
        let mut long = blob.clone();
        long.push(0);
        assert!(open(&long, b"TESTSTAT", "{g}")
            .unwrap_err()
            .contains("trailing"));
    }
}
