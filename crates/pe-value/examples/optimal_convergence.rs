//! The convergence table of `docs/optimal.md`: solve the upper value at one level and print it
//! at the straight-chase states and the starts of Tables 2 and 3.
//!
//!     cargo run --release -p pe-value --example optimal_convergence -- 0    # level 0, 1 or 2
//!
//! `LOWER=1` solves the lower value instead; `TOL=1e-5` sets the tolerance (the table's runs);
//! `RMAX=24` moves the outer radius (the far-field check).

use pe_sim::dynamics::CarState;
use pe_value::{solve, Opponent, SolveSpec};

fn main() {
    let level: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let mut spec = SolveSpec::paper(level);
    spec.evader_first = std::env::var("LOWER").is_ok();
    if let Some(t) = std::env::var("TOL").ok().and_then(|v| v.parse().ok()) {
        spec.tolerance = t;
    }
    if let Some(r) = std::env::var("RMAX").ok().and_then(|v| v.parse().ok()) {
        spec.resolution.r_max = r;
    }
    let mut last = usize::MAX;
    let g = solve(
        &Default::default(),
        &spec,
        Opponent::Optimal,
        &mut |k, r| {
            // Polls within a long sweep repeat the count: print each once.
            if k % 50 == 0 && k != last {
                last = k;
                eprintln!("sweep {k} residual {r}");
            }
            true
        },
    )
    .expect("the paper's game and grid are valid");
    println!("{:?}", g.stats);
    let p = CarState::default();
    for d in [2.0, 1.0] {
        println!(
            "evader {d} m ahead, fleeing: V = {:.3}",
            g.value(&p, &CarState::new(d, 0.0, 0.0))
        );
    }
    for (x, y) in pe_sim::paper::TABLE3_STARTS
        .iter()
        .chain(pe_sim::paper::TABLE2_STARTS.iter())
    {
        println!(
            "start ({x},{y}): V = {:.3}",
            g.value(&p, &CarState::new(*x, *y, 0.0))
        );
    }
}
