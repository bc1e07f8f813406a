//! `binaries/<platform tuple>/ReelController.so` (or `.dll`) of
//! `ReelController-fmi3.fmu`: every FMI 3.0 function, for the controller
//! model. Nothing else belongs here.

fmi3::export_fmi3!(reel_controller::Fmu);
