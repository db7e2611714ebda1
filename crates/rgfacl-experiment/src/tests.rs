//! The experiment layer's unit tests: the catalogue against the paper, cell aggregation,
//! checkpoints, request checks, the config round trip.

use super::results::eval_row;
use super::*;
use crate::run_config::RunConfig;
use fuzzy_core::{Algorithm, Fis};
use pe_sim::paper::{PaperGame, TABLE2_CLASSICAL_CAPTURE_TIMES};
use pe_sim::play::PlayResult;

#[test]
fn tables_and_figures_are_the_papers() {
    for (t, n) in TABLES.iter().zip(2..) {
        assert_eq!(TableSpec::get(n).unwrap(), t);
        assert_eq!(t.starts.len(), 4);
        assert_eq!(t.trials, 20);
        let methods: Vec<Method> = t.paper.iter().map(|r| r.method).collect();
        assert_eq!(methods, Method::ALL);
        assert!(t.paper.iter().all(|r| r.cells.len() == t.starts.len()));
        assert_eq!(t.steps, t.game.episode_steps());
    }
    assert_eq!(
        (TABLES[0].episodes, TABLES[1].episodes, TABLES[2].episodes),
        (200, 200, 1000)
    );
    let classical: Vec<f64> = TABLES[0].paper[0]
        .cells
        .iter()
        .map(|c| c.capture_time.unwrap())
        .collect();
    assert_eq!(classical, TABLE2_CLASSICAL_CAPTURE_TIMES);
    assert!(TableSpec::get(1).is_err() && TableSpec::get(5).is_err());
    for (f, n) in FIGURES.iter().zip(4..) {
        assert_eq!(FigureSpec::get(n).unwrap(), f);
        assert_eq!(f.episodes, if n <= 6 { 200 } else { 500 });
        assert_eq!(f.start, (-10.0, -10.0));
    }
    let algos: Vec<Algorithm> = FIGURES.iter().map(|f| f.algorithm).collect();
    use Algorithm::*;
    assert_eq!(algos, [Facl, Qlfis, Rgfacl, Facl, Qlfis, Rgfacl]);
    assert!(FigureSpec::get(3).is_err() && FigureSpec::get(10).is_err());
    assert_eq!(Experiment::all().len(), 9);
}

#[test]
fn cells_aggregate_captured_trials_only() {
    let game = |t: Option<f64>, d: f64| PlayResult {
        captured: t.is_some(),
        capture_time: t,
        steps: 0,
        min_distance: d,
        final_distance: d,
        path: Vec::new(),
    };
    let g = [
        game(Some(10.0), 0.05),
        game(None, 1.0),
        game(Some(12.0), 0.07),
    ];
    let r = eval_row(Method::Rgfacl, (1.0, 2.0), &g, None).summary;
    assert_eq!((r.captures, r.games), (2, 3));
    assert_eq!(r.capture_rate, 2.0 / 3.0);
    assert_eq!(r.mean_capture_time, Some(11.0));
    assert_eq!(r.capture_time_sd_population, Some(1.0));
    assert_eq!(r.capture_time_sd_sample, Some(2f64.sqrt()));
    let none = eval_row(Method::Facl, (1.0, 2.0), &g[1..2], None).summary;
    assert_eq!(
        (none.mean_capture_time, none.capture_time_sd_population),
        (None, None)
    );
    assert_eq!(format_cell(none.mean_capture_time, 0.0), "No capture");
    assert_eq!(format_cell(Some(13.049), 1.0), "13.05 100%");
    assert_eq!(format_cell(Some(23.2), 0.2), "23.20 20%");
}

#[test]
fn checkpoints_round_trip_exactly() {
    let plan = TrainRequest {
        game: Some(PaperGame::Three),
        episodes: Some(2),
        steps: Some(50),
        trials: Some(1),
        ..TrainRequest::default()
    }
    .resolve()
    .unwrap();
    let run = run_train(&plan, None, &|| {}).unwrap();
    let c = &run.records.checkpoints[0];
    assert!(c.evader.is_some());
    let json = serde_json::to_string(c).unwrap();
    assert!(json.contains("\"game\":3"), "{json}");
    let back: Checkpoint = serde_json::from_str(&json).unwrap();
    assert_eq!(&back, c);
    let bits = |f: &Fis| f.params().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&back.pursuer.actor), bits(&c.pursuer.actor));
    assert_eq!(bits(&back.pursuer.critic), bits(&c.pursuer.critic));
    let bad = json.replace("\"game\":3", "\"game\":7");
    let e = serde_json::from_str::<Checkpoint>(&bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no game 7"), "{e}");
}

#[test]
fn bad_settings_are_errors_naming_the_setting() {
    let bad = |r: TrainRequest| r.resolve().unwrap_err().to_string();
    let zero = TrainRequest {
        trials: Some(0),
        ..TrainRequest::default()
    };
    assert!(bad(zero).starts_with("trials must be a whole number >= 1"));
    let nan = TrainRequest {
        eval_starts: Some(vec![(f64::NAN, 0.0)]),
        ..TrainRequest::default()
    };
    assert!(bad(nan).contains("eval_starts"));
    let far = TrainRequest {
        eval_starts: Some(vec![(1e308, 0.0)]),
        ..TrainRequest::default()
    };
    assert!(bad(far).contains("within +-10000 m"));
    let none = TrainRequest {
        eval_starts: Some(vec![]),
        ..TrainRequest::default()
    };
    assert!(bad(none).contains("at least one start"));
    let r = ReproduceRequest {
        episodes: Some(0),
        ..ReproduceRequest::new(Reproduce::Table(2))
    };
    assert!(r.resolve().unwrap_err().to_string().contains("episodes"));
    for what in [Reproduce::Table(5), Reproduce::Figure(3)] {
        assert!(ReproduceRequest::new(what).resolve().is_err());
    }
    let msg = RunConfig::from_toml_str("[learner]\ngamma = 1.5\n", None)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("gamma"), "{msg}");
    let msg = RunConfig::from_toml_str("[learner]\ngama = 0.9\n", None)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("unknown field `gama`") && msg.contains("2:1"),
        "{msg}"
    );
}

#[test]
fn play_requests_check_policies_and_starts() {
    let fis3 = Fis::grid(&[(-1.0, 1.0), (-1.0, 1.0), (-1.0, 1.0)], 2, 0.0).unwrap();
    let r = PlayRequest {
        pursuer: Some(crate::policy::Policy::Learned(fis3).into()),
        ..PlayRequest::default()
    };
    let e = r.resolve().unwrap_err().to_string();
    assert!(e.contains("pursuer") && e.contains("3 inputs"), "{e}");
    let r = PlayRequest {
        run: crate::play::GameRun {
            evader_start: Some((1e308, 0.0)),
            ..Default::default()
        },
        ..PlayRequest::default()
    };
    assert!(r
        .resolve()
        .unwrap_err()
        .to_string()
        .contains("evader_start"));
    let r = PlayRequest {
        pursuer: Some(
            crate::policy::Policy::Strategy(pe_sim::strategy::Strategy::SimpleEvader).into(),
        ),
        ..PlayRequest::default()
    };
    assert!(r.resolve().is_err());
    let plan = PlayRequest::default().resolve().unwrap();
    assert_eq!(plan.evader_start, (-10.0, -10.0));
    assert_eq!((plan.game, plan.steps), (PaperGame::One, 600));
}

#[test]
fn resolved_config_reads_back() {
    let cfg = RunConfig::default();
    let plan = ReproduceRequest::new(Reproduce::Table(3))
        .resolve()
        .unwrap();
    let h = folder::Header::experiment(&plan.experiments[0], &plan.opts);
    let dir = std::env::temp_dir().join(format!("pe-sim-exp-{}", std::process::id()));
    folder::write_config(&dir, &h, &cfg).unwrap();
    let back = RunConfig::from_toml_file(&dir.join("config.toml")).unwrap();
    assert_eq!(back, cfg);
    let text = std::fs::read_to_string(dir.join("config.toml")).unwrap();
    assert!(text.contains("# Rerun: rgfacl reproduce --table 3 --trials 20 --seed 1"));
    std::fs::remove_dir_all(&dir).unwrap();
}
