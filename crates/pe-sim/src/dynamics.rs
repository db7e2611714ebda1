//! Car-like kinematics of one robot (Eq. 27), sampled every $T$.
//!
//! For robot $\kappa \in \lbrace p, e\rbrace$ with speed $V_\kappa$, wheelbase $L_\kappa$ and
//! steering angle $u_\kappa \in [-u_{\kappa\max}, u_{\kappa\max}]$:
//!
//! $$
//! \begin{aligned}
//! \dot x_\kappa &= V_\kappa \cos\theta_\kappa \cr
//! \dot y_\kappa &= V_\kappa \sin\theta_\kappa \cr
//! \dot\theta_\kappa &= \frac{V_\kappa}{L_\kappa} \tan u_\kappa
//! \end{aligned}
//! \tag{27}
//! $$
//!
//! # Integrator: explicit Euler
//!
//! The steering is held for one sampling period $T$ and the state is advanced by one explicit
//! Euler step, every right-hand side evaluated at the *old* heading:
//!
//! $$
//! x_{t+1} = x_t + T V \cos\theta_t,\quad
//! y_{t+1} = y_t + T V \sin\theta_t,\quad
//! \theta_{t+1} = \operatorname{wrap}\bigl(\theta_t + T \tfrac{V}{L} \tan(\operatorname{clamp}(u_t))\bigr).
//! $$
//!
//! Why Euler: the paper gives the sampling time but no integrator; its reported capture times are
//! whole multiples of $T$, and with this scheme (and capture checked after each step, $d < d_c$)
//! the classical pursuer's capture times land within one sample of its Table 2 (see
//! `tests/paper_tables.rs`). The whole scheme lives in [`step_car`].
//!
//! # Integrator: exact arc (optional)
//!
//! With `integrator = "exact_arc"` in the game config, [`step_car_exact_arc`] is used instead:
//! the steering is still held for one sample, but Eq. (27) is then solved exactly over it (a
//! circular arc, or a straight segment when $u = 0$).
//!
//! Headings are kept in $(-\pi, \pi]$ by [`wrap_angle`].

use rgfacl_math as math;
use std::f64::consts::{PI, TAU};

use serde::{Deserialize, Serialize};

use crate::config::{Integrator, RobotConfig};

/// Pose of one car: position (m) and heading (rad) in $(-\pi, \pi]$.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CarState {
    /// Position $x$ (m).
    pub x: f64,
    /// Position $y$ (m).
    pub y: f64,
    /// Heading $\theta$ (rad), measured from the $x$ axis, in $(-\pi, \pi]$.
    pub theta: f64,
}

impl CarState {
    /// A pose; the heading is wrapped into $(-\pi, \pi]$.
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Self {
            x,
            y,
            theta: wrap_angle(theta),
        }
    }
}

/// Wraps an angle into $(-\pi, \pi]$. Angles already in range are returned unchanged (bit for
/// bit); non-finite input gives NaN.
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    // (a + pi) mod 2pi lies in [0, 2pi]; shifting gives [-pi, pi]; -pi is moved to +pi.
    let r = (a + PI).rem_euclid(TAU) - PI;
    if r <= -PI {
        r + TAU
    } else {
        r
    }
}

/// Clamps a steering angle to $[-u_{\max}, u_{\max}]$ (the saturation of Eq. 28).
#[inline]
pub fn clamp_steer(steer: f64, max_steer: f64) -> f64 {
    steer.clamp(-max_steer, max_steer)
}

/// One explicit-Euler step of Eq. (27) over `dt` with `steer` clamped to the robot's limit and
/// the new heading wrapped into $(-\pi, \pi]$.
///
/// ```
/// use pe_sim::config::RobotConfig;
/// use pe_sim::dynamics::{step_car, CarState};
/// let car = CarState::new(0.0, 0.0, 0.0);
/// let next = step_car(&car, 5.0, &RobotConfig::PAPER_PURSUER, 0.05); // steer clamped to 0.5
/// assert_eq!((next.x, next.y), (0.1, 0.0));
/// assert!((next.theta - 0.05 * 2.0 / 0.3 * 0.5f64.tan()).abs() < 1e-15);
/// ```
#[inline]
pub fn step_car(state: &CarState, steer: f64, robot: &RobotConfig, dt: f64) -> CarState {
    let u = clamp_steer(steer, robot.max_steer);
    let (sin, cos) = math::sin_cos(state.theta);
    let v = robot.speed;
    CarState {
        x: state.x + dt * v * cos,
        y: state.y + dt * v * sin,
        theta: wrap_angle(state.theta + dt * v / robot.wheelbase * math::tan(u)),
    }
}

/// One step of Eq. (27) over `dt` integrated *exactly* for the steering held constant over the
/// sample (steer clamped to the robot's limit, new heading wrapped into $(-\pi, \pi]$): the car
/// turns at the constant rate $\omega = \tfrac{V}{L}\tan u$ and moves along a circle of radius
/// $L / \tan u$ (a straight line when $u = 0$),
///
/// $$
/// \theta_{t+1} = \theta_t + \omega T,\quad
/// x_{t+1} = x_t + V T\thinspace\operatorname{sinc}\negthinspace\bigl(\tfrac{\omega T}{2}\bigr)\cos\bigl(\theta_t + \tfrac{\omega T}{2}\bigr),\quad
/// y_{t+1} = y_t + V T\thinspace\operatorname{sinc}\negthinspace\bigl(\tfrac{\omega T}{2}\bigr)\sin\bigl(\theta_t + \tfrac{\omega T}{2}\bigr),
/// $$
///
/// with $\operatorname{sinc} a = \sin a / a$ (1 at 0): the chord of the arc, written so that it
/// stays accurate as $\omega \to 0$. Selected by `integrator = "exact_arc"` in the game config.
///
/// ```
/// use pe_sim::config::RobotConfig;
/// use pe_sim::dynamics::{step_car_exact_arc, CarState};
/// let r = RobotConfig::PAPER_PURSUER;
/// let straight = step_car_exact_arc(&CarState::new(0.0, 0.0, 0.0), 0.0, &r, 0.05);
/// assert_eq!((straight.x, straight.y, straight.theta), (0.1, 0.0, 0.0));
/// // At full lock the car stays on its turning circle, centred at (0, L / tan u_max).
/// let radius = r.min_turn_radius();
/// let turned = step_car_exact_arc(&CarState::new(0.0, 0.0, 0.0), 0.5, &r, 0.05);
/// assert!((turned.x.hypot(turned.y - radius) - radius).abs() < 1e-15);
/// ```
#[inline]
pub fn step_car_exact_arc(state: &CarState, steer: f64, robot: &RobotConfig, dt: f64) -> CarState {
    let u = clamp_steer(steer, robot.max_steer);
    let v = robot.speed;
    let turn = dt * v / robot.wheelbase * math::tan(u);
    let half = 0.5 * turn;
    let sinc = if half == 0.0 {
        1.0
    } else {
        math::sin(half) / half
    };
    let (sin, cos) = math::sin_cos(state.theta + half);
    let chord = dt * v * sinc;
    CarState {
        x: state.x + chord * cos,
        y: state.y + chord * sin,
        theta: wrap_angle(state.theta + turn),
    }
}

/// One step by the chosen integrator: [`step_car`] or [`step_car_exact_arc`].
#[inline]
pub fn step_car_with(
    integrator: Integrator,
    state: &CarState,
    steer: f64,
    robot: &RobotConfig,
    dt: f64,
) -> CarState {
    match integrator {
        Integrator::Euler => step_car(state, steer, robot, dt),
        Integrator::ExactArc => step_car_exact_arc(state, steer, robot, dt),
    }
}

/// [`step_car`] for one robot and one sampling period with its constants worked out once:
/// $T V$, $T V / L$ and $\tan(\pm u_{\max})$. A saturated steering angle (the common case while
/// exploring) then costs no `tan` call. [`CarStepper::step`] gives the same bits as
/// [`step_car`] for every state and steering angle: the products are formed in the same order
/// and the cached tangents are the values `tan` returns for exactly $\pm u_{\max}$.
///
/// ```
/// use pe_sim::config::RobotConfig;
/// use pe_sim::dynamics::{step_car, CarState, CarStepper};
/// let r = RobotConfig::PAPER_PURSUER;
/// let car = CarState::new(1.0, -2.0, 0.3);
/// let fast = CarStepper::new(&r, 0.05);
/// for u in [-9.0, -0.5, 0.1, 0.5, 9.0] {
///     assert_eq!(fast.step(&car, u), step_car(&car, u, &r, 0.05));
/// }
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CarStepper {
    max_steer: f64,
    /// $T V$.
    travel: f64,
    /// $T V / L$.
    turn: f64,
    /// $\tan(u_{\max})$ and $\tan(-u_{\max})$.
    tan_max: [f64; 2],
}

impl CarStepper {
    /// The constants of `robot` for a sampling period `dt`.
    pub fn new(robot: &RobotConfig, dt: f64) -> Self {
        let v = robot.speed;
        CarStepper {
            max_steer: robot.max_steer,
            travel: dt * v,
            turn: dt * v / robot.wheelbase,
            tan_max: [math::tan(robot.max_steer), math::tan(-robot.max_steer)],
        }
    }

    /// One explicit-Euler step, bit for bit [`step_car`] with this robot and period.
    #[inline]
    pub fn step(&self, state: &CarState, steer: f64) -> CarState {
        let u = clamp_steer(steer, self.max_steer);
        let tan = if u.to_bits() == self.max_steer.to_bits() {
            self.tan_max[0]
        } else if u.to_bits() == (-self.max_steer).to_bits() {
            self.tan_max[1]
        } else {
            math::tan(u)
        };
        let (sin, cos) = math::sin_cos(state.theta);
        CarState {
            x: state.x + self.travel * cos,
            y: state.y + self.travel * sin,
            theta: wrap_angle(state.theta + self.turn * tan),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn exact_arc_is_the_limit_of_many_small_euler_steps() {
        for (robot, u) in [
            (RobotConfig::PAPER_PURSUER, 0.5),
            (RobotConfig::PAPER_PURSUER, -0.2),
            (RobotConfig::PAPER_EVADER, 1.0),
            (RobotConfig::PAPER_EVADER, 1e-9),
            (RobotConfig::PAPER_EVADER, 0.0),
        ] {
            let start = CarState::new(1.0, -2.0, 2.5);
            let dt = 0.05;
            let exact = step_car_exact_arc(&start, u, &robot, dt);
            // Euler's error per unit time is O(h); with 100 000 substeps it is below 1e-6 m.
            let n = 100_000;
            let mut euler = start;
            for _ in 0..n {
                euler = step_car(&euler, u, &robot, dt / n as f64);
            }
            let gap = (exact.x - euler.x).hypot(exact.y - euler.y);
            assert!(gap < 1e-6, "u = {u}: gap {gap}");
            assert!(wrap_angle(exact.theta - euler.theta).abs() < 1e-9);
            // And it differs from one Euler step by O(T^2) when turning.
            let one = step_car(&start, u, &robot, dt);
            let gap1 = (exact.x - one.x).hypot(exact.y - one.y);
            if u.abs() > 0.1 {
                assert!(gap1 > 1e-4, "u = {u}: one Euler step is {gap1} away");
            } else {
                assert!(gap1 < 1e-9);
            }
        }
    }

    #[test]
    fn exact_arc_stays_on_the_turning_circle_for_many_steps() {
        let r = RobotConfig::PAPER_EVADER;
        let radius = r.min_turn_radius();
        let mut s = CarState::default();
        for _ in 0..10_000 {
            s = step_car_exact_arc(&s, -r.max_steer, &r, 0.05);
            // Turning right (u < 0) from heading 0 at the origin: centre (0, -radius).
            assert!((s.x.hypot(s.y + radius) - radius).abs() < 1e-9, "{s:?}");
        }
        let straight = step_car_exact_arc(&CarState::new(0.0, 0.0, 1.0), 0.0, &r, 0.05);
        assert_eq!(
            straight,
            step_car(&CarState::new(0.0, 0.0, 1.0), 0.0, &r, 0.05)
        );
    }

    #[test]
    fn wrap_edges() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(0.0), 0.0);
        assert_eq!(wrap_angle(3.0 * PI), PI);
        // One ulp beyond either end lands on +pi: a computed half turn always reads as +pi.
        assert_eq!(wrap_angle(f64::from_bits(PI.to_bits() + 1)), PI);
        assert_eq!(wrap_angle(-f64::from_bits(PI.to_bits() + 1)), PI);
        assert!((wrap_angle(TAU + 0.25) - 0.25).abs() < 1e-15);
        assert!((wrap_angle(-TAU - 0.25) + 0.25).abs() < 1e-15);
        assert!(wrap_angle(f64::NAN).is_nan());
        assert!(wrap_angle(f64::INFINITY).is_nan());
    }

    #[test]
    fn steering_is_clamped_both_ways() {
        let r = RobotConfig::PAPER_EVADER;
        let s = CarState::default();
        assert_eq!(step_car(&s, 10.0, &r, 0.05), step_car(&s, 1.0, &r, 0.05));
        assert_eq!(step_car(&s, -10.0, &r, 0.05), step_car(&s, -1.0, &r, 0.05));
        assert_ne!(step_car(&s, 0.5, &r, 0.05), step_car(&s, 1.0, &r, 0.05));
    }

    #[test]
    fn straight_line_at_speed() {
        let r = RobotConfig::PAPER_PURSUER;
        let mut s = CarState::new(1.0, 2.0, PI / 2.0);
        for _ in 0..20 {
            s = step_car(&s, 0.0, &r, 0.05);
        }
        assert!((s.x - 1.0).abs() < 1e-12);
        assert!((s.y - 4.0).abs() < 1e-12);
        assert_eq!(s.theta, PI / 2.0);
    }

    #[test]
    fn full_lock_circles_with_the_turning_radius() {
        // With a fine step, Euler follows the circle of radius L / tan(u_max).
        let r = RobotConfig::PAPER_PURSUER;
        let radius = r.min_turn_radius();
        let dt = 1e-4;
        let period = TAU * radius / r.speed;
        let n = (period / dt).round() as usize;
        let mut s = CarState::default();
        let mut max_y: f64 = 0.0;
        for _ in 0..n {
            s = step_car(&s, r.max_steer, &r, dt);
            max_y = max_y.max(s.y);
        }
        assert!(
            (max_y - 2.0 * radius).abs() < 1e-3,
            "{max_y} vs {}",
            2.0 * radius
        );
        assert!(s.x.abs() < 1e-3 && s.y.abs() < 1e-3, "{s:?}");
    }

    proptest! {
        #[test]
        fn wrap_is_in_range_and_differs_by_whole_turns(a in -1e4f64..1e4) {
            let w = wrap_angle(a);
            prop_assert!(w > -PI && w <= PI);
            let turns = (a - w) / TAU;
            prop_assert!((turns - turns.round()).abs() < 1e-9);
        }

        #[test]
        fn stepper_is_step_car_bit_for_bit(
            x in -50.0f64..50.0,
            y in -50.0f64..50.0,
            theta in -PI..=PI,
            u in prop_oneof![-3.0f64..3.0, Just(0.5), Just(-0.5), Just(1.0), Just(-1.0), Just(0.0)],
            dt in 0.001f64..1.0,
            evader in any::<bool>(),
        ) {
            let r = if evader { RobotConfig::PAPER_EVADER } else { RobotConfig::PAPER_PURSUER };
            let s = CarState::new(x, y, theta);
            let a = CarStepper::new(&r, dt).step(&s, u);
            let b = step_car(&s, u, &r, dt);
            prop_assert_eq!(
                (a.x.to_bits(), a.y.to_bits(), a.theta.to_bits()),
                (b.x.to_bits(), b.y.to_bits(), b.theta.to_bits())
            );
        }

        #[test]
        fn heading_stays_wrapped(theta in -PI..=PI, u in -3.0f64..3.0, dt in 0.001f64..1.0) {
            let s = step_car(&CarState::new(0.0, 0.0, theta), u, &RobotConfig::PAPER_EVADER, dt);
            prop_assert!(s.theta > -PI && s.theta <= PI);
        }
    }
}
