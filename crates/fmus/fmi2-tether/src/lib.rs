//! `binaries/linux64/Tether.so` of `Tether.fmu`: every FMI 2.0 function,
//! for the tether model. Nothing else belongs here.

fmi2::export_fmi2!(tether_fmu::Fmu);
