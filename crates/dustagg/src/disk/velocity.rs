//! Relative velocities of two aggregates: Brownian motion (eq. `brown`) and turbulence (eqs.
//! `v-I`, `v-II`, Ormel & Cuzzi 2007, A&A 466, 413, hereafter OC07), added in quadrature.

use super::constants::BOLTZMANN_ERG_PER_K;
use super::drag::ParticleModel;
use super::nebula::Nebula;

/// How the Stokes number `St12*` of the boundary between class I (slow) and class II (fast)
/// eddies is obtained. Every choice is clipped to `[Re^(-1/2), 1]`: the boundary eddy lies
/// between the smallest and the largest eddy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StokesStar {
    /// Solve OC07 eq. 21d (see [`boundary_ratio`]). The default.
    #[default]
    Solved,
    /// `St12* = 1.6 max(St1, St2)`: the paper's approximation for small particles
    /// (`tau_L >> tau_f`).
    SmallParticles,
    /// `St12* = max(St1, St2)`: the paper's approximation for `tau_f ~ tau_L`.
    LargeParticles,
}

impl StokesStar {
    /// Lower-case name, for tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Solved => "solved",
            Self::SmallParticles => "small-particles-1.6",
            Self::LargeParticles => "large-particles-1",
        }
    }
}

/// The ratio `y = St12* / St1` of the boundary eddy's turnover time to the stopping time of the
/// larger particle (Stokes number `st1`), from OC07 eq. 21d.
///
/// OC07 place the boundary where the particle's stopping time equals its interaction time with
/// the eddy, `1/t_s = 1/t_k + 1/t_cross` (after Völk et al. 1980), with the crossing time
/// `t_cross = l_k / V_rel`, the eddy size `l_k = V_L t_L (t_k/t_L)^(3/2)` of a Kolmogorov
/// cascade (`V_L^2 = 2/3 v_g^2`), and `V_rel` the particle–gas velocity due to the eddies
/// slower than `t_k`, `V_rel^2 = v_g^2 St1^2 [1/(St1 + St*) - 1/(1 + St1)]`. In terms of `y`
/// this reads
///
/// `(2/3) y (y - 1)^2 = 1/(1 + y) - St1/(1 + St1)`,
///
/// (our rendering of eq. 21d from those stated ingredients), whose left side rises and right
/// side falls with `y`, so it has one root in `[1, 2]` for `St1 < 1`. For `St1 -> 0` the root
/// is `y = 1.6004` (OC07's `y_a ~ 1.6`, the paper's factor 1.6); at `St1 = 1` it is `y = 1`
/// (the paper's second approximation). For `St1 >= 1` this returns `1`.
pub fn boundary_ratio(st1: f64) -> f64 {
    if st1 >= 1.0 {
        return 1.0;
    }
    let right = st1 / (1.0 + st1);
    let residual = |y: f64| 2.0 / 3.0 * y * (y - 1.0).powi(2) - 1.0 / (1.0 + y) + right;
    let (mut low, mut high) = (1.0_f64, 2.0_f64);
    // Bisection: the residual is monotonic on [1, 2], negative at 1 and positive at 2.
    for _ in 0..200 {
        let middle = 0.5 * (low + high);
        if residual(middle) > 0.0 {
            high = middle;
        } else {
            low = middle;
        }
        if high - low <= 4.0 * f64::EPSILON {
            break;
        }
    }
    0.5 * (low + high)
}

/// `St12*` for Stokes numbers `st1`, `st2` and Reynolds number `reynolds`.
pub fn stokes_star(st1: f64, st2: f64, reynolds: f64, mode: StokesStar) -> f64 {
    let st_max = st1.max(st2);
    let unclipped = match mode {
        StokesStar::Solved => boundary_ratio(st_max) * st_max,
        StokesStar::SmallParticles => 1.6 * st_max,
        StokesStar::LargeParticles => st_max,
    };
    unclipped.clamp(reynolds.powf(-0.5), 1.0)
}

/// The class I and class II contributions `(dv_I^2, dv_II^2)` in units of `v_g^2`
/// (eqs. `v-I` and `v-II`), for Stokes numbers `st1`, `st2`, boundary `st_star` and Reynolds
/// number `reynolds`.
///
/// Written in a factored form that is algebraically identical to the paper's and free of
/// cancellation: `St^2/(St*+St) - St^2/(1+St) = St^2 (1-St*) / ((St*+St)(1+St))` and
/// `(St* - Re^-1/2) + St^2/(St+St*) - St^2/(St+Re^-1/2)
///  = (St* - Re^-1/2) [1 - St^2 / ((St+St*)(St+Re^-1/2))]`.
pub fn turbulent_terms(st1: f64, st2: f64, st_star: f64, reynolds: f64) -> (f64, f64) {
    let smallest = reynolds.powf(-0.5);
    let slow = |st: f64| st * st / ((st_star + st) * (1.0 + st));
    let class_one = if st1 + st2 > 0.0 {
        (st1 - st2) / (st1 + st2) * (1.0 - st_star) * (slow(st1) - slow(st2))
    } else {
        0.0
    };
    let fast = |st: f64| 1.0 - st * st / ((st + st_star) * (st + smallest));
    let class_two = (st_star - smallest) * (fast(st1) + fast(st2));
    (class_one.max(0.0), class_two.max(0.0))
}

/// Brownian relative velocity `sqrt(8 k_B T (m1 + m2) / (pi m1 m2))` [cm/s] (eq. `brown`): the
/// mean relative thermal speed `sqrt(8 k_B T / (pi mu))` of the two bodies.
///
/// Eq. `brown` as printed in the paper has `8 pi k_B T` in the numerator and `pi` in the
/// denominator; the two cancel, which would make the speed `sqrt(pi) = 1.77` times the mean
/// thermal value. We take that `pi` in the numerator for a typo and use the standard form
/// (Brownian motion matters only for the smallest aggregates, and for none of the paper's
/// claims).
pub fn brownian_cm_s(temperature_k: f64, m1_g: f64, m2_g: f64) -> f64 {
    (8.0 * BOLTZMANN_ERG_PER_K * temperature_k * (m1_g + m2_g)
        / (std::f64::consts::PI * m1_g * m2_g))
        .sqrt()
}

/// Turbulent relative velocity [cm/s] of particles with Stokes numbers `st1`, `st2`:
/// `v_g (dv_I^2 + dv_II^2)^(1/2)` (eqs. `v-I`, `v-II`).
pub fn turbulent_cm_s(nebula: &Nebula, st1: f64, st2: f64, mode: StokesStar) -> f64 {
    let reynolds = nebula.reynolds_number();
    let st_star = stokes_star(st1, st2, reynolds, mode);
    let (class_one, class_two) = turbulent_terms(st1, st2, st_star, reynolds);
    nebula.gas_velocity_cm_s() * (class_one + class_two).sqrt()
}

/// Everything about the relative motion of one pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeVelocity {
    /// Masses \[g\].
    pub mass_g: [f64; 2],
    /// Stopping times \[s\].
    pub stopping_time_s: [f64; 2],
    /// Stokes numbers.
    pub stokes_number: [f64; 2],
    /// Boundary Stokes number `St12*`.
    pub stokes_star: f64,
    /// Brownian relative velocity [cm/s].
    pub brownian_cm_s: f64,
    /// Turbulent relative velocity [cm/s].
    pub turbulent_cm_s: f64,
    /// Quadrature sum [cm/s].
    pub total_cm_s: f64,
}

/// The relative-velocity model: which sources, and how `St12*` is found.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VelocityModel {
    /// How `St12*` is obtained.
    pub stokes_star: StokesStar,
}

impl VelocityModel {
    /// Relative velocity of aggregates of `n1` and `n2` monomers in `nebula`.
    pub fn relative_velocity(
        &self,
        nebula: &Nebula,
        particles: &ParticleModel,
        n1: f64,
        n2: f64,
    ) -> RelativeVelocity {
        let mass_g = [particles.mass_g(n1), particles.mass_g(n2)];
        let stopping_time_s = [
            particles.stopping_time_s(n1, nebula),
            particles.stopping_time_s(n2, nebula),
        ];
        let stokes_number = stopping_time_s.map(|tau| tau / nebula.large_eddy_time_s);
        let reynolds = nebula.reynolds_number();
        let stokes_star = stokes_star(
            stokes_number[0],
            stokes_number[1],
            reynolds,
            self.stokes_star,
        );
        let (class_one, class_two) =
            turbulent_terms(stokes_number[0], stokes_number[1], stokes_star, reynolds);
        let turbulent_cm_s = nebula.gas_velocity_cm_s() * (class_one + class_two).sqrt();
        let brownian_cm_s = brownian_cm_s(nebula.temperature_k, mass_g[0], mass_g[1]);
        RelativeVelocity {
            mass_g,
            stopping_time_s,
            stokes_number,
            stokes_star,
            brownian_cm_s,
            turbulent_cm_s,
            total_cm_s: brownian_cm_s.hypot(turbulent_cm_s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_ratio_has_the_quoted_limits() {
        let small = boundary_ratio(1e-12);
        assert!((small - 1.6).abs() < 0.01, "y(0) = {small}");
        assert!((boundary_ratio(1.0) - 1.0).abs() < 1e-12);
        assert_eq!(boundary_ratio(3.0), 1.0);
        // Monotonic decrease between the limits.
        let mut previous = small;
        for k in 1..=100 {
            let y = boundary_ratio(k as f64 / 100.0);
            assert!(
                y <= previous + 1e-15,
                "not monotonic at St1 = {}",
                k as f64 / 100.0
            );
            previous = y;
        }
    }

    #[test]
    fn boundary_ratio_solves_its_equation() {
        for st1 in [1e-8, 1e-3, 0.1, 0.5, 0.9] {
            let y = boundary_ratio(st1);
            let residual = 2.0 / 3.0 * y * (y - 1.0).powi(2) - 1.0 / (1.0 + y) + st1 / (1.0 + st1);
            assert!(residual.abs() < 1e-13, "St1 = {st1}: residual {residual}");
        }
    }

    #[test]
    fn factored_terms_equal_the_paper_form() {
        let reynolds: f64 = 1e8;
        let smallest = reynolds.powf(-0.5);
        for (st1, st2) in [(1e-3, 1e-4), (0.3, 0.01), (2e-4, 3e-5)] {
            let x = stokes_star(st1, st2, reynolds, StokesStar::Solved);
            let paper_one = (st1 - st2) / (st1 + st2)
                * (st1 * st1 / (x + st1) - st1 * st1 / (1.0 + st1) - st2 * st2 / (x + st2)
                    + st2 * st2 / (1.0 + st2));
            let paper_two = 2.0 * (x - smallest) + st1 * st1 / (st1 + x)
                - st1 * st1 / (st1 + smallest)
                + st2 * st2 / (st2 + x)
                - st2 * st2 / (st2 + smallest);
            let (one, two) = turbulent_terms(st1, st2, x, reynolds);
            assert!((one - paper_one).abs() <= 1e-12 * paper_one.abs().max(1e-30));
            assert!((two - paper_two).abs() <= 1e-9 * paper_two.abs());
        }
    }

    #[test]
    fn brownian_of_equal_masses_is_the_textbook_value() {
        // m1 = m2 = m: sqrt(16 k T / (pi m)).
        let m = 1e-12;
        let expected = (16.0 * BOLTZMANN_ERG_PER_K * 300.0 / (std::f64::consts::PI * m)).sqrt();
        assert!((brownian_cm_s(300.0, m, m) / expected - 1.0).abs() < 1e-14);
    }
}
