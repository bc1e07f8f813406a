//! The default experiment's plot for `documentation/index.html`: a native
//! run of the model (no FMI) drawn as an SVG, so the FMU's documentation
//! always shows what this build computes, and two builds give the same bytes.

use std::fmt::Write;
use tether_fmu::model::{End, Params, Simulation};

/// One orbit of the default scenario (s), as the default experiment.
const STOP: f64 = 5431.2;
/// Sample interval (s), the default experiment's step.
const STEP: f64 = 10.0;

/// One panel: a title with units and its curves `(label, colour, values)`.
struct Panel {
    title: &'static str,
    curves: Vec<(&'static str, &'static str, Vec<f64>)>,
}

/// The default experiment sampled every `STEP`: times (s) and the panels
/// (tensions, elongation, libration), or the solver's message.
fn run() -> Result<(Vec<f64>, Vec<Panel>), String> {
    let params = Params::default();
    let mut sim = Simulation::new(&params, 0.0, 0.0, params.solver.rel_tol)?;
    let (mut t, mut ta, mut tb, mut el, mut pitch, mut roll) =
        (vec![], vec![], vec![], vec![], vec![], vec![]);
    let mut k = 0usize;
    loop {
        let now = sim.t;
        let o = sim.outputs();
        t.push(now / 60.0);
        ta.push(o.ends[End::A].tension);
        tb.push(o.ends[End::B].tension);
        el.push(o.elongation);
        pitch.push(o.pitch.to_degrees());
        roll.push(o.roll.to_degrees());
        if now >= STOP - 1e-9 {
            break;
        }
        k += 1;
        let next = (k as f64 * STEP).min(STOP);
        sim.advance(next).map_err(|f| f.message)?;
    }
    Ok((
        t,
        vec![
            Panel {
                title: "tension [N]",
                curves: vec![("tension.A", "#1f77b4", ta), ("tension.B", "#ff7f0e", tb)],
            },
            Panel {
                title: "elongation [m]",
                curves: vec![("elongation", "#2ca02c", el)],
            },
            Panel {
                title: "libration [deg]",
                curves: vec![
                    ("libration.pitch", "#1f77b4", pitch),
                    ("libration.roll", "#ff7f0e", roll),
                ],
            },
        ],
    ))
}

/// The SVG document (or a one-line SVG with the error, should the run fail).
pub fn default_experiment_svg() -> String {
    match run() {
        Ok((t, panels)) => draw(&t, &panels),
        Err(e) => format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"40\"><text x=\"5\" y=\"25\">default experiment failed: {}</text></svg>\n",
            crate::docs::html_escape(&e)
        ),
    }
}

/// The layout of the figure (px).
const WIDTH: f64 = 760.0;
const PANEL_H: f64 = 170.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 40.0;

fn draw(t: &[f64], panels: &[Panel]) -> String {
    let plot_w = WIDTH - LEFT - RIGHT;
    let height = TOP + PANEL_H * panels.len() as f64 + 40.0;
    let t_max = t.last().copied().unwrap_or(1.0).max(1e-9);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"11\">"
    );
    let _ = writeln!(
        s,
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/><text x=\"{}\" y=\"22\" font-size=\"14\" text-anchor=\"middle\">Default experiment: 20 km TSS-like tether, 300 km orbit, J2, one orbit (native run of this build)</text>",
        WIDTH / 2.0
    );
    for (p, panel) in panels.iter().enumerate() {
        draw_panel(&mut s, TOP + p as f64 * PANEL_H, panel, t, t_max);
    }
    let axis_y = TOP + PANEL_H * panels.len() as f64 - 30.0;
    for k in 0..=9 {
        let tv = t_max * k as f64 / 9.0;
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{:.0}</text>",
            LEFT + tv / t_max * plot_w,
            axis_y + 14.0,
            tv
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">time [min]</text></svg>",
        LEFT + plot_w / 2.0,
        axis_y + 30.0
    );
    s
}

/// One panel at height `y0` (px): frame, title, ticks and curves over the
/// times `t` (min), the last of which is `t_max`.
fn draw_panel(s: &mut String, y0: f64, panel: &Panel, t: &[f64], t_max: f64) {
    let plot_w = WIDTH - LEFT - RIGHT;
    let (h, pad) = (PANEL_H - 30.0, 5.0);
    let all = panel.curves.iter().flat_map(|c| c.2.iter().copied());
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (lo, hi) = if hi > lo {
        (lo, hi)
    } else {
        (lo - 1.0, hi + 1.0)
    };
    let y_of = |v: f64| y0 + pad + (hi - v) / (hi - lo) * (h - 2.0 * pad);
    let x_of = |tv: f64| LEFT + tv / t_max * plot_w;
    let _ = writeln!(
        s,
        "<rect x=\"{LEFT}\" y=\"{y0}\" width=\"{plot_w}\" height=\"{h}\" fill=\"none\" stroke=\"#888\"/><text x=\"{}\" y=\"{}\" transform=\"rotate(-90 {} {})\" text-anchor=\"middle\">{}</text>",
        LEFT - 50.0,
        y0 + h / 2.0,
        LEFT - 50.0,
        y0 + h / 2.0,
        panel.title
    );
    for v in [lo, (lo + hi) / 2.0, hi] {
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            LEFT - 4.0,
            y_of(v) + 4.0,
            tick(v, hi - lo)
        );
    }
    for (c, (label, colour, values)) in panel.curves.iter().enumerate() {
        let points: Vec<String> = t
            .iter()
            .zip(values)
            .map(|(&tv, &v)| format!("{:.1},{:.1}", x_of(tv), y_of(v)))
            .collect();
        let _ = writeln!(
            s,
            "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\" points=\"{}\"/><text x=\"{}\" y=\"{}\" fill=\"{colour}\">{label}</text>",
            points.join(" "),
            LEFT + 8.0 + 130.0 * c as f64,
            y0 + 14.0
        );
    }
}

/// A tick label with as many decimals as the panel's range needs.
#[allow(clippy::disallowed_methods)] // the plot's labels, not model code
fn tick(v: f64, range: f64) -> String {
    let decimals = (2.0 - range.log10().floor()).clamp(0.0, 6.0) as usize;
    format!("{v:.decimals$}")
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_plot_shows_the_default_experiment() {
        let svg = super::default_experiment_svg();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<polyline").count(), 5, "five curves");
        // 544 samples (0 to 5431.2 s every 10 s) per curve.
        let first = svg.split("points=\"").nth(1).unwrap_or("");
        let n = first.split('"').next().unwrap_or("").split(' ').count();
        assert_eq!(n, 545);
    }
}
