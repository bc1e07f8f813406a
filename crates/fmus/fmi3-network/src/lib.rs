//! `binaries/<platform tuple>/<id>.so` (or `.dll`) of every FMI 3.0
//! network FMU (`tether-network FILE.toml --name <id>`): every FMI 3.0
//! function, for the network model that reads its file from the FMU's
//! resources. Nothing else belongs here.

fmi3::export_fmi3!(tether_network_fmu::Fmu);
