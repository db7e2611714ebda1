//! Scratch probe: solve at a level and print values at a few states.
use pe_sim::config::GameConfig;
use pe_sim::dynamics::CarState;
use pe_sim::optimal::{solve, Opponent, SolveSpec};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let level: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(0);
    let small = args.get(2).map(|s| s == "small").unwrap_or(false);
    let cfg = GameConfig::default();
    let mut spec = if small {
        if std::env::var("CI").is_ok() {
            SolveSpec::ci()
        } else {
            SolveSpec::small()
        }
    } else {
        SolveSpec::paper(level)
    };
    if let Ok(v) = std::env::var("NB") {
        spec.resolution.n_bearing = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("NP") {
        spec.resolution.n_psi = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("DR") {
        spec.resolution.dr0 = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("GR") {
        spec.resolution.growth = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("RMAX") {
        spec.resolution.r_max = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("NUP") {
        spec.pursuer_controls = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("NUE") {
        spec.evader_controls = v.parse().unwrap();
    }
    spec.evader_first = std::env::var("LOWER").is_ok();
    if let Ok(v) = std::env::var("TOL") {
        spec.tolerance = v.parse().unwrap();
    }
    let g = solve(&cfg, &spec, Opponent::Optimal, &mut |k, r| {
        if k % 50 == 0 {
            eprintln!("sweep {k} residual {r}");
        }
        true
    })
    .unwrap();
    let mut g = g;
    if let Ok(v) = std::env::var("DEPTH") {
        g.evader_depth = v.parse().unwrap();
    }
    if std::env::var("MEAN").is_ok() {
        g.evader_reading = pe_sim::optimal::value::Reading::Interpolated;
    }
    println!("{:?}", g.stats);
    {
        let (mut best, mut at) = (0.0, 0);
        for (n, v) in g.values.iter().enumerate() {
            if *v > best {
                best = *v;
                at = n;
            }
        }
        let gr = &g.grid;
        let (nb, np) = (gr.res.n_bearing, gr.res.n_psi);
        let (i, j, k) = (at / (nb * np), (at / np) % nb, at % np);
        println!(
            "max V {best:.3} at r {:.3} b {:.3} psi {:.3}",
            gr.r(i),
            gr.bearing(j),
            gr.psi(k)
        );
        let mut hist = [0usize; 12];
        for v in &g.values {
            hist[((*v / 5.0) as usize).min(11)] += 1;
        }
        println!("histogram by 5 s: {hist:?}");
    }
    let p = CarState::default();
    for (x, y, th) in [
        (2.0, 0.0, 0.0),
        (1.0, 0.0, 0.0),
        (-1.0, 0.0, 0.0),
        (0.0, 1.0, 0.0),
        (3.0, 0.0, std::f64::consts::PI),
    ] {
        println!(
            "evader ({x},{y},{th}): V = {:.3}",
            g.value(&p, &CarState::new(x, y, th))
        );
    }
    if let Ok(v) = std::env::var("AT") {
        let n: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
        println!(
            "AT: V = {:.3}",
            g.value(
                &CarState::new(n[0], n[1], n[2]),
                &CarState::new(n[3], n[4], n[5])
            )
        );
        if std::env::var("TRACE").is_ok() {
            trace(
                &g,
                CarState::new(n[0], n[1], n[2]),
                CarState::new(n[3], n[4], n[5]),
            );
        }
    }
    if !small {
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
}

#[allow(dead_code)]
pub fn trace(g: &pe_sim::optimal::ValueGrid, p: CarState, e: CarState) {
    use pe_sim::game::{Game, Side};
    use pe_sim::optimal::{OptimalPlayer, Relative};
    use pe_sim::strategy::Controller;
    let cfg = GameConfig::default();
    let mut game = Game::from_states(&cfg, p, e);
    let mut op = OptimalPlayer::new(std::sync::Arc::new(g.clone()));
    let mut oe = op.clone();
    for k in 0..80 {
        let rel = Relative::of(game.pursuer(), game.evader());
        let up = op.steer([0.0; 2], &game, Side::Pursuer);
        let ue = oe.steer([0.0; 2], &game, Side::Evader);
        println!(
            "{k:3} r {:.3} b {:+.3} psi {:+.3} V {:.3} up {up:+.2} ue {ue:+.2}",
            rel.distance(),
            rel.bearing(),
            rel.psi,
            g.value_rel(&rel)
        );
        if game.step(up, ue).captured {
            println!("captured at {}", game.time());
            break;
        }
    }
}
