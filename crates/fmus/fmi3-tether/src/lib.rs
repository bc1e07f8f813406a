//! `binaries/<platform tuple>/Tether.so` (or `.dll`) of `Tether-fmi3.fmu`:
//! every FMI 3.0 function, for the tether model. Nothing else belongs here.

fmi3::export_fmi3!(tether_fmu::Fmu);
