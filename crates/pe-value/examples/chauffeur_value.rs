//! Solves the homicidal chauffeur's value at a chosen resolution, prints it at a few reduced
//! states and plays the optimal and fixed players from some of them (the numbers of
//! `docs/suite.md`):
//!
//! ```text
//! cargo run --release -p pe-value --example chauffeur_value -- \
//!     DR N_BEARING DT [CAPTURE_RADIUS R_MAX EVADER_DIRS EVADER_SPEED GROWTH V_CAP]
//! ```
//!
//! `LOWER=1` solves the lower value (the evader chooses first), `FAR=1` uses the far-field
//! chase beyond the grid instead of counting leaving it as an escape.

use pe_sim::chauffeur::{
    play_chauffeur, ChauffeurConfig, ChauffeurEvader, ChauffeurGame, ChauffeurPursuer,
};
use pe_value::chauffeur::{solve_chauffeur, ChauffeurSpec, Outer};

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|s| s.parse().expect("numbers"))
        .collect();
    let get = |i: usize, d: f64| a.get(i).copied().unwrap_or(d);
    let cfg = ChauffeurConfig {
        capture_radius: get(3, 0.5),
        evader_speed: get(6, 0.5),
        ..ChauffeurConfig::default()
    };
    let spec = ChauffeurSpec {
        dr: get(0, 0.1),
        n_bearing: get(1, 48.0) as usize,
        dt: get(2, 0.2),
        r_max: get(4, 6.0),
        evader_dirs: get(5, 12.0) as usize,
        growth: get(7, 0.0),
        v_cap: get(8, 100.0),
        evader_first: std::env::var("LOWER").is_ok(),
        outer: if std::env::var("FAR").is_ok() {
            Outer::FarChase
        } else {
            Outer::Escape
        },
        ..ChauffeurSpec::ci()
    };
    let t = std::time::Instant::now();
    let v = match solve_chauffeur(&cfg, &spec) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    println!(
        "gamma {} beta {} (threshold {:.4}): {} nodes, {} sweeps, converged {}, {} escapes, \
         {:.2} s, error bound {:.3} s",
        cfg.speed_ratio(),
        cfg.capture_radius / cfg.turn_radius,
        cfg.capture_threshold(),
        v.values().len(),
        v.sweeps(),
        v.converged(),
        v.escapes(),
        t.elapsed().as_secs_f64(),
        v.error_bound()
    );
    let sim = ChauffeurConfig {
        dt: spec.dt,
        max_steps: (400.0 / spec.dt) as usize,
        ..cfg
    };
    println!(
        "state | V | opt/opt | opt/radial | opt/swerve | pure pursuit/opt | pure pursuit/radial"
    );
    for (x, y) in [
        (2.0, 0.5),
        (0.0, 0.7),
        (-1.0, 0.0),
        (-2.0, 0.0),
        (0.3, -1.5),
    ] {
        let run = |p: &dyn Fn(&ChauffeurGame) -> f64, e: &dyn Fn(&ChauffeurGame) -> f64| {
            let mut g = ChauffeurGame::from_relative(&sim, x, y).expect("a valid start");
            let r = play_chauffeur(&mut g, p, e).expect("finite actions");
            r.capture_time.unwrap_or(f64::INFINITY)
        };
        let pp = |g: &ChauffeurGame| ChauffeurPursuer::PurePursuit.turn(g);
        let op = |g: &ChauffeurGame| v.pursuer_turn(g);
        let rad = |g: &ChauffeurGame| ChauffeurEvader::Radial.heading(g);
        let sw = |g: &ChauffeurGame| ChauffeurEvader::Swerve.heading(g);
        let oe = |g: &ChauffeurGame| v.evader_heading(g);
        println!(
            "({x}, {y}) | {:.3} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2}",
            v.value(x, y),
            run(&op, &oe),
            run(&op, &rad),
            run(&op, &sw),
            run(&pp, &oe),
            run(&pp, &rad),
        );
    }
}
