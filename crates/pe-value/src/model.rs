//! The game in relative coordinates: one sample of the configured model (Eq. 27 with the game's
//! integrator and capture test), seen from the pursuer.
//!
//! The relative state $(x, y, \psi)$ is the evader's position in the pursuer's frame (the
//! pursuer at the origin heading along $+x$) and the heading difference
//! $\psi = \theta_e - \theta_p$. The game is invariant under translations and rotations of the
//! plane, so one sample of the whole game maps a relative state to a relative state: both cars
//! are stepped from (pursuer at the origin, evader at $(x, y, \psi)$) by
//! [`pe_sim::dynamics::step_car_with`], and the evader is then re-expressed in the moved
//! pursuer's frame.
//!
//! This file holds the solver's few trigonometric calls (the private module `trig`), all taken
//! from [`rgfacl_math`], so that grids are the same bits on every machine.

use pe_sim::config::{CaptureTest, GameConfig};
use pe_sim::dynamics::{step_car_with, wrap_angle, CarState};

/// The solver's own trigonometric and logarithmic calls, in one place.
pub(crate) mod trig {
    use rgfacl_math as math;

    /// $(\sin a, \cos a)$.
    #[inline]
    pub fn sin_cos(a: f64) -> (f64, f64) {
        math::sin_cos(a)
    }
    /// $\operatorname{atan2}(y, x)$.
    #[inline]
    pub fn atan2(y: f64, x: f64) -> f64 {
        math::atan2(y, x)
    }
    /// $\ln(1 + x)$.
    #[inline]
    pub fn ln_1p(x: f64) -> f64 {
        math::ln_1p(x)
    }
    /// $\tan a$.
    #[inline]
    pub fn tan(a: f64) -> f64 {
        math::tan(a)
    }
    /// $\tan^{-1} a$.
    #[inline]
    pub fn atan(a: f64) -> f64 {
        math::atan(a)
    }
    /// $e^x - 1$, accurate for small $x$ too (Kahan's $(u - 1)\,x / \ln u$ with $u = e^x$).
    #[inline]
    pub fn exp_m1(x: f64) -> f64 {
        let u = math::exp(x);
        if u == 1.0 {
            x
        } else if u - 1.0 == -1.0 {
            -1.0
        } else {
            (u - 1.0) * x / math::ln(u)
        }
    }
}

/// The evader relative to the pursuer: position in the pursuer's frame (m) and heading
/// difference $\psi = \theta_e - \theta_p$ (rad, in $(-\pi, \pi]$).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Relative {
    /// Ahead of the pursuer (m).
    pub x: f64,
    /// To the pursuer's left (m).
    pub y: f64,
    /// $\theta_e - \theta_p$ (rad).
    pub psi: f64,
}

impl Relative {
    /// The relative state of two poses.
    pub fn of(pursuer: &CarState, evader: &CarState) -> Self {
        let (s, c) = trig::sin_cos(pursuer.theta);
        let (dx, dy) = (evader.x - pursuer.x, evader.y - pursuer.y);
        Relative {
            x: c * dx + s * dy,
            y: -s * dx + c * dy,
            psi: wrap_angle(evader.theta - pursuer.theta),
        }
    }

    /// From polar coordinates: distance `r`, bearing `beta` from the pursuer's heading.
    pub fn from_polar(r: f64, beta: f64, psi: f64) -> Self {
        let (s, c) = trig::sin_cos(beta);
        Relative {
            x: r * c,
            y: r * s,
            psi: wrap_angle(psi),
        }
    }

    /// Distance $d$ (m).
    #[inline]
    pub fn distance(&self) -> f64 {
        (self.x * self.x + self.y * self.y).sqrt()
    }

    /// Bearing of the evader from the pursuer's heading, $\lambda - \theta_p$ (rad).
    #[inline]
    pub fn bearing(&self) -> f64 {
        trig::atan2(self.y, self.x)
    }
}

/// Where one sample takes a relative state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Next {
    /// Captured by the game's test during or at the end of the sample.
    Captured,
    /// Not captured: the new relative state.
    At(Relative),
}

/// One sample of the game in relative coordinates, for a configuration.
#[derive(Debug, Clone)]
pub struct RelativeModel {
    cfg: GameConfig,
}

impl RelativeModel {
    /// The model of `cfg` (assumed valid).
    pub fn new(cfg: &GameConfig) -> Self {
        RelativeModel { cfg: cfg.clone() }
    }

    /// The configuration.
    pub fn config(&self) -> &GameConfig {
        &self.cfg
    }

    /// The pursuer's pose after one sample from the origin, heading 0, with steering `u_p`.
    #[inline]
    pub fn pursuer_step(&self, u_p: f64) -> CarState {
        step_car_with(
            self.cfg.integrator,
            &CarState::default(),
            u_p,
            &self.cfg.pursuer,
            self.cfg.dt,
        )
    }

    /// The evader's pose after one sample from `(0, 0, psi)` with steering `u_e` (add the
    /// start position to get the pose from anywhere: the step is translation invariant).
    #[inline]
    pub fn evader_step_from_origin(&self, psi: f64, u_e: f64) -> CarState {
        step_car_with(
            self.cfg.integrator,
            &CarState {
                x: 0.0,
                y: 0.0,
                theta: psi,
            },
            u_e,
            &self.cfg.evader,
            self.cfg.dt,
        )
    }

    /// One sample from `s` with steering `u_p`, `u_e`.
    #[inline]
    pub fn step(&self, s: &Relative, u_p: f64, u_e: f64) -> Next {
        let p = self.pursuer_step(u_p);
        let (s_p, c_p) = trig::sin_cos(p.theta);
        let e = self.evader_step_from_origin(s.psi, u_e);
        self.combine(s, &p, (s_p, c_p), &e)
    }

    /// One sample from `s`, given the pursuer's pose `p` after its step from the origin (with
    /// `sc_p` = its heading's sine and cosine) and the evader's displacement `e` from
    /// [`RelativeModel::evader_step_from_origin`].
    #[inline]
    pub fn combine(&self, s: &Relative, p: &CarState, sc_p: (f64, f64), e: &CarState) -> Next {
        let dc = self.cfg.capture_radius;
        if self.cfg.capture_test == CaptureTest::Sequential {
            let (dx, dy) = (s.x - p.x, s.y - p.y);
            if (dx * dx + dy * dy).sqrt() < dc {
                return Next::Captured;
            }
        }
        let dx = s.x + e.x - p.x;
        let dy = s.y + e.y - p.y;
        if (dx * dx + dy * dy).sqrt() < dc {
            return Next::Captured;
        }
        let (sn, cs) = sc_p;
        Next::At(Relative {
            x: cs * dx + sn * dy,
            y: -sn * dx + cs * dy,
            psi: wrap_angle(e.theta - p.theta),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pe_sim::game::Game;

    #[test]
    fn relative_step_matches_the_game() {
        for cfg in [
            GameConfig::default(),
            GameConfig {
                integrator: pe_sim::config::Integrator::ExactArc,
                ..GameConfig::default()
            },
        ] {
            let m = RelativeModel::new(&cfg);
            let p = CarState::new(1.0, -2.0, 2.0);
            let e = CarState::new(3.0, 1.5, -1.0);
            let mut g = Game::from_states(&cfg.clone().checked().unwrap(), p, e);
            let s = Relative::of(&p, &e);
            for (u_p, u_e) in [(0.5, -1.0), (0.0, 0.3), (-0.2, 1.0)] {
                g.reset_states(p, e);
                g.step(u_p, u_e);
                let want = Relative::of(g.pursuer(), g.evader());
                let Next::At(got) = m.step(&s, u_p, u_e) else {
                    panic!("captured")
                };
                assert!((got.x - want.x).abs() < 1e-12, "{got:?} {want:?}");
                assert!((got.y - want.y).abs() < 1e-12);
                assert!(wrap_angle(got.psi - want.psi).abs() < 1e-12);
            }
        }
    }
}
