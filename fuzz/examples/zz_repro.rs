// Temporary: a stepped state with its face time changed.
use tether_fmu_fuzz::*;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).unwrap();
    let face_t: f64 = a[2].parse().unwrap();
    let h: f64 = a[3].parse().unwrap();
    let mut blob = data[1..].to_vec();
    let glen = u64::from_le_bytes(blob[12..20].try_into().unwrap()) as usize;
    let off = 28 + glen;
    println!("face time was {}", f64::from_le_bytes(blob[off..off+8].try_into().unwrap()));
    blob[off..off+8].copy_from_slice(&face_t.to_le_bytes());
    fix_checksum(&mut blob);
    let sink = Sink::default();
    let cbs = callbacks(&sink, true);
    unsafe {
        let c = instantiate(c"repro", &cbs, false);
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        println!("deserialize {:?}", fmi2DeSerializeFMUstate(c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut st));
        println!("set {:?}", fmi2SetFMUstate(c, st));
        let t0 = std::time::Instant::now();
        let s = fmi2DoStep(c, face_t, h, FMI2_FALSE);
        println!("doStep({face_t}, {h}) {s:?} in {:.2} s", t0.elapsed().as_secs_f64());
        let mut lst = f64::NAN;
        let s2 = fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut lst);
        println!("lastSuccessfulTime {s2:?} {lst}");
        for m in sink.since(0) { println!("  log {} {}: {}", m.status, m.category, m.message); }
        fmi2FreeFMUstate(c, &mut st);
        fmi2FreeInstance(c);
    }
}
