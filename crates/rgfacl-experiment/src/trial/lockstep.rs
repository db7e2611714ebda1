//! Training trials in lockstep: `K` trials of one [`TrainSpec`] advanced together, the
//! learners' FIS passes and updates lane-wise ([`ActorCriticLanes`]), each lane's game,
//! evader, training starts and noise streams its own trial's. Every lane performs the
//! operations of [`train_trial`] in the same order (episode ends and resets per lane, the
//! same draws from the same ChaCha8 streams, the same errors), so [`train_group`] returns,
//! byte for byte, what [`train_trial`] returns for each trial; lanes never mix, so the result
//! depends neither on `K` nor on the thread count.
//!
//! Lockstep applies to the paper's FIS shape (2 inputs, 3 MFs) with a fixed-strategy evader
//! (games 1 and 2) or a learning one (game 3); anything else (an optimal evader, other
//! shapes) is trained by [`train_trial`], trial by trial.

use fuzzy_core::learner::lanes::ActorCriticLanes;
use fuzzy_core::LearnerError;
use rayon::prelude::*;

use super::{
    sample_start, train_trial, EpisodeStats, Evader, FisError, Game, PaperGame, Side, Strategy,
    TrainError, TrainSpec, Trial, TrialResult,
};
use crate::control::RunControl;

/// The lane count [`train_trials`] uses.
pub const LANES: usize = 8;

/// Train `trials` of `spec` in lockstep, `K` at a time: each lane trains one trial, and when
/// it is done (or fails) the next trial of the list takes the lane, so lanes of trials that
/// end early do not idle. One result per trial, in order, each exactly
/// [`train_trial`]`(spec, seed, trial, control)`'s (errors included; an interruption is
/// checked before every lane's episode, as there).
///
/// The lane kernels are compiled twice: for the baseline target and, chosen at run time where
/// the processor has them, with AVX2 or AVX-512 (wider registers for the same IEEE operations:
/// no FMA, which neither enables, so not a bit changes). `RGFACL_LOCKSTEP_ISA=avx2` or
/// `baseline` in the environment caps the choice (for timing the copies against each other).
pub fn train_group<const K: usize>(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
) -> Vec<Result<TrialResult, TrainError>> {
    collect(trials.len(), |sink| {
        train_group_each::<K>(spec, seed, trials, control, sink)
    })
}

/// [`train_group`], each trial's result handed to `sink` (with its index in `trials`) as soon
/// as that trial is done, rather than all at the end: what lets the runner keep every
/// finished trial in the run folder while the group's other trials still train.
pub fn train_group_each<const K: usize>(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
    sink: Sink<'_>,
) {
    #[cfg(target_arch = "x86_64")]
    {
        let isa = std::env::var("RGFACL_LOCKSTEP_ISA").unwrap_or_default();
        if isa != "avx2" && isa != "baseline" && std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the processor has AVX-512F.
            return unsafe { group_avx512::<K>(spec, seed, trials, control, sink) };
        }
        if isa != "baseline" && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2.
            return unsafe { group_avx2::<K>(spec, seed, trials, control, sink) };
        }
    }
    group::<K>(spec, seed, trials, control, sink)
}

/// Where a group hands each finished trial: its index in the group's list and its result.
pub type Sink<'a> = &'a mut dyn FnMut(usize, Result<TrialResult, TrainError>);

/// The `n` results a group hands to its sink, in the group's order.
fn collect(n: usize, run: impl FnOnce(Sink<'_>)) -> Vec<Result<TrialResult, TrainError>> {
    let mut out: Vec<Option<Result<TrialResult, TrainError>>> = (0..n).map(|_| None).collect();
    run(&mut |i, r| out[i] = Some(r));
    out.into_iter()
        .map(|r| r.expect("every trial has a result"))
        .collect()
}

/// [`train_group`] compiled for the baseline target only (no AVX2 or AVX-512 copy): the same
/// results, for tests that check the copies agree.
#[doc(hidden)]
pub fn train_group_baseline<const K: usize>(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
) -> Vec<Result<TrialResult, TrainError>> {
    collect(trials.len(), |sink| {
        group::<K>(spec, seed, trials, control, sink)
    })
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn group_avx2<const K: usize>(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
    sink: Sink<'_>,
) {
    group::<K>(spec, seed, trials, control, sink)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn group_avx512<const K: usize>(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
    sink: Sink<'_>,
) {
    group::<K>(spec, seed, trials, control, sink)
}

/// One trial's pieces for a lane: its training-start stream, pursuer, game and (game 3)
/// learning evader; `None` when lockstep does not apply (an optimal evader, a failed setup).
type Pieces = (
    rand_chacha::ChaCha8Rng,
    fuzzy_core::ActorCritic,
    Game,
    Option<fuzzy_core::ActorCritic>,
);

fn pieces(spec: &TrainSpec, seed: u64, trial: usize) -> Option<(Pieces, Strategy)> {
    let Trial {
        starts,
        pursuer,
        env,
    } = Trial::new(spec, seed, trial).ok()?;
    let (evader, strategy) = match env.evader {
        Evader::Strategy(s) => (None, s),
        Evader::Learner(e) => (Some(e), Strategy::Classical),
        Evader::Optimal(_) => return None,
    };
    if (spec.game == PaperGame::Three) != evader.is_some() {
        return None;
    }
    Some(((starts, pursuer, env.game, evader), strategy))
}

#[inline(always)]
fn group<const K: usize>(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
    sink: Sink<'_>,
) {
    assert!(!trials.is_empty(), "at least one trial");
    let scalar = |sink: Sink<'_>| {
        for (i, &t) in trials.iter().enumerate() {
            sink(i, train_trial(spec, seed, t, control));
        }
    };
    let n = trials.len();
    let mut starts = Vec::with_capacity(K);
    let mut pursuers = Vec::with_capacity(K);
    let mut games: Vec<Game> = Vec::with_capacity(K);
    let mut evaders = Vec::with_capacity(K);
    let mut strategy = Strategy::Classical;
    for l in 0..K {
        // Lanes beyond the trials repeat the last one and never start an episode.
        let Some(((st, p, g, e), s)) = pieces(spec, seed, trials[l.min(n - 1)]) else {
            return scalar(sink);
        };
        starts.push(st);
        pursuers.push(p);
        games.push(g);
        evaders.extend(e);
        strategy = s;
    }
    let Ok(mut p) = ActorCriticLanes::<K>::new(pursuers) else {
        return scalar(sink);
    };
    let mut ev = if evaders.is_empty() {
        None
    } else {
        match ActorCriticLanes::<K>::new(evaders) {
            Ok(e) => Some(e),
            Err(_) => return scalar(sink),
        }
    };
    let cfg = &spec.config;
    // Lane l trains trials[pos[l]]; when it is done the next trial of the queue takes the lane.
    let mut pos = [0usize; K];
    for (l, q) in pos.iter_mut().enumerate() {
        *q = l;
    }
    let mut next = n.min(K);
    let mut curves: Vec<Vec<EpisodeStats>> =
        (0..K).map(|_| Vec::with_capacity(spec.episodes)).collect();
    let mut err: Vec<Option<TrainError>> = (0..K).map(|_| None).collect();
    let mut live = [false; K];
    let mut done = [false; K];
    for d in done.iter_mut().skip(n) {
        *d = true;
    }
    let (mut steps, mut ret, mut td_sum) = ([0usize; K], [0.0f64; K], [0.0f64; K]);
    let mut obs_p = [[0.0f64; K]; 2];
    let mut obs_e = [[0.0f64; K]; 2];
    let fail = |l: usize, e: TrainError, live: &mut [bool; K], err: &mut [Option<TrainError>]| {
        err[l] = Some(e);
        live[l] = false;
    };
    loop {
        // Lanes between episodes: a finished trial is collected and the next one takes its
        // lane; then the lane's next episode begins.
        'lanes: for l in 0..K {
            loop {
                if done[l] || live[l] {
                    continue 'lanes;
                }
                if err[l].is_some() || curves[l].len() == spec.episodes {
                    p.store_lane(l);
                    if let Some(e) = ev.as_mut() {
                        e.store_lane(l);
                    }
                    sink(
                        pos[l],
                        match err[l].take() {
                            Some(e) => Err(e),
                            None => Ok(TrialResult {
                                trial: trials[pos[l]],
                                pursuer: p.lane(l).clone(),
                                evader: ev.as_ref().map(|e| e.lane(l).clone()),
                                curve: std::mem::take(&mut curves[l]),
                            }),
                        },
                    );
                    loop {
                        if next == n {
                            done[l] = true;
                            continue 'lanes;
                        }
                        let q = next;
                        next += 1;
                        let fits = |(_, pu, _, e): &Pieces| {
                            p.fits(pu)
                                && match (ev.as_ref(), e) {
                                    (Some(lanes), Some(e)) => lanes.fits(e),
                                    (None, None) => true,
                                    _ => false,
                                }
                        };
                        match pieces(spec, seed, trials[q]) {
                            Some((pc, _)) if fits(&pc) => {
                                let (st, pu, g, e) = pc;
                                let _ = p.swap_lane(l, pu);
                                if let (Some(lanes), Some(e)) = (ev.as_mut(), e) {
                                    let _ = lanes.swap_lane(l, e);
                                }
                                (starts[l], games[l], pos[l]) = (st, g, q);
                                curves[l] = Vec::with_capacity(spec.episodes);
                                break;
                            }
                            _ => sink(q, train_trial(spec, seed, trials[q], control)),
                        }
                    }
                    continue;
                }
                if control.cancelled() {
                    err[l] = Some(TrainError::Interrupted);
                    continue;
                }
                p.begin_episode(l);
                games[l].reset(sample_start(&mut starts[l], cfg));
                if let Some(e) = ev.as_mut() {
                    e.begin_episode(l);
                }
                let o = games[l].observe(Side::Pursuer);
                (obs_p[0][l], obs_p[1][l]) = (o[0], o[1]);
                (steps[l], ret[l], td_sum[l]) = (0, 0.0, 0.0);
                live[l] = true;
            }
        }
        if !live.iter().any(|&a| a) {
            break;
        }
        let learner_err = |e: LearnerError| TrainError::Learner(e);
        // The pursuer acts.
        let mut u_p = [0.0f64; K];
        let errs = p.act(&live, &obs_p, &mut u_p);
        for (l, e) in errs.into_iter().enumerate() {
            if let Some(e) = e {
                fail(l, learner_err(e), &mut live, &mut err);
            }
        }
        // The evader steers (games 1, 2) or acts (game 3).
        let mut u_e = [0.0f64; K];
        match ev.as_mut() {
            None => {
                let lanes: &[Game; K] = games.as_slice().try_into().expect("K games");
                u_e = pe_sim::lanes::steer_lanes(strategy, lanes, &live, Side::Evader);
            }
            Some(e) => {
                for l in 0..K {
                    if live[l] {
                        let o = games[l].observe(Side::Evader);
                        (obs_e[0][l], obs_e[1][l]) = (o[0], o[1]);
                    }
                }
                let errs = e.act(&live, &obs_e, &mut u_e);
                for (l, e) in errs.into_iter().enumerate() {
                    if let Some(e) = e {
                        fail(l, learner_err(e), &mut live, &mut err);
                    }
                }
            }
        }
        // Both cars move: the K games' steps together, their trig lane-wise (pe_sim::lanes).
        let (mut r_p, mut cap) = ([0.0f64; K], [false; K]);
        let lanes: &mut [Game; K] = games.as_mut_slice().try_into().expect("K games");
        for (l, step) in pe_sim::lanes::step_lanes(lanes, &live, &u_p, &u_e)
            .into_iter()
            .enumerate()
        {
            match step {
                None => {}
                Some(Ok(out)) => (r_p[l], cap[l]) = (out.reward_pursuer, out.captured),
                Some(Err(e)) => {
                    let e = FisError::NonFinite {
                        field: match e.side {
                            Side::Pursuer => "action",
                            Side::Evader => "evader steering",
                        },
                        index: 0,
                        value: e.value,
                    };
                    fail(l, learner_err(e.into()), &mut live, &mut err);
                }
            }
        }
        // Game 3: the evader learns first, as inside the environment's step.
        if let Some(e) = ev.as_mut() {
            let mut r_e = [0.0f64; K];
            for l in 0..K {
                if live[l] {
                    let o = games[l].observe(Side::Evader);
                    (obs_e[0][l], obs_e[1][l]) = (o[0], o[1]);
                    r_e[l] = -r_p[l];
                }
            }
            let res = e.learn(&live, &r_e, &obs_e, &cap);
            for (l, r) in res.into_iter().enumerate() {
                if let (true, Err(e)) = (live[l], r) {
                    fail(l, learner_err(e), &mut live, &mut err);
                }
            }
        }
        // The pursuer learns; episodes end by capture or at the step limit.
        let mut next_obs = [[0.0f64; K]; 2];
        for l in 0..K {
            if live[l] {
                let o = games[l].observe(Side::Pursuer);
                (next_obs[0][l], next_obs[1][l]) = (o[0], o[1]);
                steps[l] += 1;
                ret[l] += r_p[l];
            }
        }
        let res = p.learn(&live, &r_p, &next_obs, &cap);
        for (l, r) in res.into_iter().enumerate() {
            if !live[l] {
                continue;
            }
            match r {
                Err(e) => fail(l, learner_err(e), &mut live, &mut err),
                Ok(st) => {
                    td_sum[l] += st.td_error.abs();
                    if cap[l] || steps[l] >= spec.steps {
                        let episode = curves[l].len();
                        curves[l].push(EpisodeStats {
                            episode,
                            captured: cap[l],
                            capture_time: cap[l].then(|| games[l].capture_time()),
                            steps: steps[l],
                            return_pursuer: ret[l],
                            mean_abs_td: td_sum[l] / steps[l] as f64,
                        });
                        control.episode_done();
                        live[l] = false;
                    } else {
                        (obs_p[0][l], obs_p[1][l]) = (next_obs[0][l], next_obs[1][l]);
                    }
                }
            }
        }
    }
}

/// Train `trials` of `spec` in lockstep ([`train_group`], [`LANES`] lanes), one group per
/// thread of rayon's pool (each at least [`LANES`] trials), the groups in parallel: one result per trial, in the order given, each exactly
/// [`train_trial`]'s.
pub fn train_trials_each(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
) -> Vec<Result<TrialResult, TrainError>> {
    let threads = rayon::current_num_threads().max(1);
    let chunk = trials.len().div_ceil(threads).max(LANES);
    trials
        .par_chunks(chunk)
        .map(|g| train_group::<LANES>(spec, seed, g, control))
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .collect()
}

/// [`train_trials_each`], the first error in trial order (an interruption only when no other
/// error occurred).
pub fn train_trials(
    spec: &TrainSpec,
    seed: u64,
    trials: &[usize],
    control: &dyn RunControl,
) -> Result<Vec<TrialResult>, TrainError> {
    let all = train_trials_each(spec, seed, trials, control);
    if let Some(pos) = all
        .iter()
        .position(|r| matches!(r, Err(e) if !matches!(e, TrainError::Interrupted)))
    {
        return Err(all
            .into_iter()
            .nth(pos)
            .and_then(Result::err)
            .expect("an error"));
    }
    all.into_iter().collect()
}
