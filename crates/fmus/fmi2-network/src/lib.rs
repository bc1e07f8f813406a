//! `binaries/<platform>/<id>.so` (or `.dll`) of every FMI 2.0 network FMU
//! (`tether-network FILE.toml --name <id>`): every FMI 2.0 function, for
//! the network model that reads its file from the FMU's resources.
//! Nothing else belongs here.

fmi2::export_fmi2!(tether_network_fmu::Fmu);
