//! The checks of a communication step's arguments, the same in both faces'
//! `DoStep`, and of the experiment (`fmi2SetupExperiment`,
//! `fmi3EnterInitializationMode`).

use fmu_core::Experiment;

/// What the face knows when a step is asked for.
#[derive(Clone, Copy, Debug)]
pub struct StepLimits<'a> {
    /// The instance's communication time (s).
    pub now: f64,
    /// The longest step the model accepts (s),
    /// `CoSimulation::MAX_COMMUNICATION_STEP`.
    pub max_step: f64,
    /// The experiment's stop time (s), if one was set.
    pub stop_time: Option<f64>,
    /// The function that set the stop time, for the message
    /// (`fmi2SetupExperiment`, `fmi3EnterInitializationMode`).
    pub stop_set_by: &'a str,
}

/// Why the step from `t` over `h` (s) cannot be taken, or `Ok`. Refused: a
/// step that is not finite and positive, longer than `max_step` or too
/// short to change the time (`t + h == t`); a `t` that is not the current
/// time within `1e-9 * max(1, |now|)`; a step that ends past the stop time
/// by more than `1e-8 * max(1, |stopTime|)` (the standard says a step past
/// stopTime is an error; the margin lets an importer's rounding of the
/// last step pass, fmpy's isclose is 1e-9).
pub fn check_step(limits: StepLimits<'_>, t: f64, h: f64) -> Result<(), String> {
    let StepLimits {
        now,
        max_step,
        stop_time,
        stop_set_by,
    } = limits;
    if !(h.is_finite() && h > 0.0) {
        return Err(format!(
            "communicationStepSize = {h} must be finite and > 0"
        ));
    }
    if h > max_step {
        return Err(format!(
            "communicationStepSize = {h:e} s is longer than {max_step:e} s, the longest communication step this FMU accepts; split it into shorter steps"
        ));
    }
    if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
        return Err(format!(
            "currentCommunicationPoint = {t:?} (received) differs from the current time {now:?} (expected)"
        ));
    }
    if t + h == t {
        return Err(format!(
            "communicationStepSize = {h:e} s is below the resolution of the time {t:e} s (t + h == t): the step would not advance the time"
        ));
    }
    match stop_time {
        Some(stop) if t + h > stop + 1e-8 * stop.abs().max(1.0) => Err(format!(
            "the step from {t:?} s over {h:?} s ends at {:?} s, past stopTime = {stop:?} s set in {stop_set_by}",
            t + h
        )),
        _ => Ok(()),
    }
}

/// The experiment of a tolerance, start time and stop time (s), or why it
/// is refused: a start time that is not finite, a tolerance that is not
/// finite and positive, a stop time before the start time (or NaN).
pub fn check_experiment(
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
) -> Result<Experiment, String> {
    if !start_time.is_finite() {
        return Err(format!("startTime = {start_time} is not finite"));
    }
    if let Some(t) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
        return Err(format!("tolerance = {t} must be finite and > 0"));
    }
    if let Some(t) = stop_time.filter(|t| t.is_nan() || *t < start_time) {
        return Err(format!(
            "stopTime = {t} must not be less than startTime = {start_time}"
        ));
    }
    Ok(Experiment {
        tolerance,
        start_time,
        stop_time,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const LIMITS: StepLimits = StepLimits {
        now: 10.0,
        max_step: 100.0,
        stop_time: Some(20.0),
        stop_set_by: "setup",
    };

    #[test]
    fn each_refusal_says_why() {
        assert_eq!(check_step(LIMITS, 10.0, 5.0), Ok(()));
        // Rounding of the current time and of the last step passes.
        assert_eq!(check_step(LIMITS, 10.0 + 5e-9, 10.0 + 1e-8), Ok(()));
        for (t, h, why) in [
            (10.0, 0.0, "finite and > 0"),
            (10.0, f64::NAN, "finite and > 0"),
            (10.0, 200.0, "longest communication step"),
            (10.5, 1.0, "differs from the current time"),
            (f64::NAN, 1.0, "differs from the current time"),
            (10.0, 11.0, "past stopTime = 20.0 s set in setup"),
        ] {
            let e = check_step(LIMITS, t, h).unwrap_err();
            assert!(e.contains(why), "{t} {h}: {e}");
        }
        let late = StepLimits {
            now: 1e17,
            stop_time: None,
            ..LIMITS
        };
        assert!(check_step(late, 1e17, 1.0)
            .unwrap_err()
            .contains("resolution"));
    }

    #[test]
    fn experiment_checks() {
        assert!(check_experiment(Some(1e-6), 0.0, Some(10.0)).is_ok());
        assert!(check_experiment(None, 0.0, None).is_ok());
        assert!(check_experiment(Some(-1.0), 0.0, None).is_err());
        assert!(check_experiment(None, f64::INFINITY, None).is_err());
        assert!(check_experiment(None, 2.0, Some(1.0)).is_err());
    }
}
