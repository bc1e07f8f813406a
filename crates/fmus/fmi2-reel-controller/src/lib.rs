//! `binaries/linux64/ReelController.so` of `ReelController.fmu`: every FMI
//! 2.0 function, for the controller model. Nothing else belongs here.

fmi2::export_fmi2!(reel_controller::Fmu);
