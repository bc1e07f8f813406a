// Temporary: replay state_bytes inputs and print what each reaches.
use tether_fmu_fuzz::*;
fn main() {
    for p in std::env::args().skip(1) {
        let data = std::fs::read(&p).unwrap();
        let (&mode, blob) = data.split_first().unwrap();
        let mut blob = blob.to_vec();
        if mode & 1 == 1 { fix_checksum(&mut blob); }
        let sink = Sink::default();
        let cbs = callbacks(&sink, true);
        unsafe {
            let c = instantiate(c"chk", &cbs, false);
            if mode & 2 == 2 { fmi2EnterInitializationMode(c); fmi2ExitInitializationMode(c); }
            let mut st: fmi2FMUstate = std::ptr::null_mut();
            let s = fmi2DeSerializeFMUstate(c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut st);
            let mut line = format!("{p}: mode {mode} deser {s:?}");
            if s == Status::Ok {
                let s = fmi2SetFMUstate(c, st);
                line += &format!(" set {s:?}");
                if s == Status::Ok {
                    let t = state_time(&blob).unwrap();
                    let h = [1e-3, 1e-2, 0.1, 1.0][usize::from((mode >> 2) & 3)];
                    let s = fmi2DoStep(c, t, h, FMI2_FALSE);
                    line += &format!(" t={t} step {s:?}");
                }
                fmi2FreeFMUstate(c, &mut st);
            }
            let last: Vec<String> = sink.since(0).iter().rev().take(1).map(|m| m.message.chars().take(160).collect()).collect();
            println!("{line} {last:?}");
            fmi2FreeInstance(c);
        }
    }
}
