//! ISCWSA error-model files (`--error-model FILE.json`) and weighting-function formulas: a
//! model file is read against the bundled libraries and, when it reads, evaluated along a
//! short survey with vertical, horizontal and turning stations (with the borehole's
//! toolface, and without one), its survey bias too, and at a point between stations (which
//! a gyro model with continuous ranges evaluates as the last station of the survey cut
//! there); every line of the input is also parsed as a formula. Errors are fine; a panic, a hang or a huge allocation is not.
#![no_main]

use boresight_uncertainty::{
    ErrorModel, Field, Survey, Virtual, borehole_toolface, expr, propagate, propagate_biased,
    propagate_with,
};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    for line in text.lines() {
        let _ = expr::parse(line, &mut |name| {
            if name.len() < 12 { Ok(name.len()) } else { Err(format!("unknown '{name}'")) }
        });
    }
    let Ok(model) = ErrorModel::from_json(text, "fuzz.json", "fuzz", None) else {
        return;
    };
    let md = [0.0, 30.0, 60.0, 60.5, 95.0, 400.0];
    let inc = [0.0, 0.0, 0.3, 1.2, 1.5707963, 3.0];
    let azi = [0.0, 0.0, 6.2, 0.1, 3.0, 4.0];
    let tvd = [0.0, 30.0, 59.0, 59.0, 80.0, 100.0];
    // The Rev 0-2 terms read a toolface: the borehole's, and none (a refusal).
    let toolface = borehole_toolface(&inc, &azi);
    let survey = Survey::new(&md, &inc, &azi, &tvd);
    let field = Field {
        latitude: Some(1.0),
        ..Field::new(9.80665, 50_000.0, 1.2)
    };
    let _ = propagate(&model, &field, &survey, None);
    let _ = propagate_biased(&model, &field, &survey.with_toolface(&toolface), None);
    let point = Virtual {
        interval: 4,
        md: 200.0,
        inc: 2.0,
        azi: 3.5,
        tvd: 90.0,
    };
    let _ = propagate_with(&model, &field, &survey.with_toolface(&toolface), None, &[point]);
});
