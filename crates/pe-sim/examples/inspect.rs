//! Probe: train one RGFACL trial on game 2 and show how its pursuer closes in on the intelligent
//! evader from a validation start: local minima of the distance, the actor's consequents.
use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use pe_sim::train::{evaluate, train_trial, RunConfig, TrainSpec};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let episodes: usize = a.get(1).map_or(200, |s| s.parse().unwrap());
    let seed: u64 = a.get(2).map_or(1, |s| s.parse().unwrap());
    let text = a.get(3).cloned().unwrap_or_default().replace("\\n", "\n");
    let config = RunConfig::from_toml_str(&text).unwrap();
    let spec = TrainSpec {
        algorithm: Algorithm::Rgfacl,
        game: PaperGame::Two,
        episodes,
        steps: 3000,
        config,
    };
    let r = train_trial(&spec, seed, 0, &|| {}).unwrap();
    let times: Vec<String> = r
        .curve
        .iter()
        .rev()
        .take(20)
        .map(|e| format!("{:.1}", e.capture_time.unwrap_or(f64::NAN)))
        .collect();
    println!("last 20 training capture times: {}", times.join(" "));
    println!(
        "actor means {:?}\n sigmas {:?}\n k {:?}",
        r.pursuer.actor.means(),
        r.pursuer.actor.sigmas(),
        r.pursuer.actor.consequents()
    );
    let (p, e) = r.policies(PaperGame::Two);
    for start in [(8.0, -6.0), (-6.0, 7.0), (3.0, 10.0)] {
        let out = evaluate(&spec.config.game, &p, &e, start, 3000, true);
        let d: Vec<f64> = out.path.iter().map(|r| r.d).collect();
        let mins: Vec<String> = (1..d.len() - 1)
            .filter(|&i| d[i] < d[i - 1] && d[i] <= d[i + 1] && d[i] < 1.5)
            .map(|i| format!("{:.2}@{:.2}s", d[i], out.path[i].t))
            .collect();
        println!(
            "{start:?}: captured {:?} at {:?}; close passes: {}",
            out.captured,
            out.capture_time,
            mins.join(" ")
        );
    }
}
