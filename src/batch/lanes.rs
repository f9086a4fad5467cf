//! `Lanes<N>`: [`LANES`] worlds of N robots each, stepped together, one world per SIMD
//! lane (structure of arrays). Each lane is a `Trial` of its own — its own controller
//! parameters, neuron states, bodies, light, noise stream and tone — and every lane
//! performs, operation for operation, what `task::Trial::step` performs on one world:
//! the same IEEE operations in the same order, so a lane ends on the same bits as the
//! one-trial kernel (tested below and in `tests/batch.rs`).
//!
//! What vectorises runs on all lanes at once: noise draws, IR clamping and noise, the
//! ambient-light fields (through the bracketed `atan2` of `sim::bearing`), the CTRNN
//! with its 16 σ (the 4-lane glibc-exact `exp` of `brain::fastexp`), the motors, the
//! straight-line moves and the contacts. What glibc computes — `sincos` of a turning
//! robot's new heading, the `atan2` of an IR look-up, and the rare ambient bearing
//! whose bracket straddles a field edge — is called per lane, for the lanes that need it.
//! The controller's step and σ are in `lanes/brain.rs`, one generic step for f64 and,
//! under `Kernel::BatchedF32`, f32 (the operations of `CtrnnState::step_f32`, σ by
//! `brain::sigma32`: eight lanes per AVX2 register, or two neurons' sixteen per AVX-512
//! register).

mod brain;

use super::rng::LaneRng;
use super::{F, LANES};
use crate::brain::{CtrnnState, NEURONS};
use crate::config::Kernel;
use crate::sim::bearing::{A, BEARING_MARGIN};
use crate::sim::ir::IR_COUNT;
use crate::sim::robot::{sincos, Body, AXLE_CM, BODY_RADIUS_CM, CM_PER_MOTOR_STEP, OMEGA_EPS};
use crate::sim::sensors::{SensorModel, DRAWS_PER_STEP, SENSOR_COUNT};
pub(crate) use brain::LaneParams;
#[cfg(target_arch = "x86_64")]
use brain::{each, sigma32_avx2, sigma32_avx512, sigma_exp4, sigma_exp8};
use brain::{sigma32_lanes, sigma_libm, F32};
use std::f64::consts::{FRAC_PI_2, PI};

/// [`LANES`] worlds of `N` robots.
#[derive(Clone, Debug)]
pub struct Lanes<const N: usize> {
    pub(crate) x: [F; N],
    pub(crate) y: [F; N],
    pub(crate) theta: [F; N],
    sn: [F; N],
    cs: [F; N],
    ml: [F; N],
    mr: [F; N],
    /// Potentials and firing rates of every robot's neurons (f64 kernels; read them
    /// through `brain`).
    ny: [[F; NEURONS]; N],
    nr: [[F; NEURONS]; N],
    /// The same under `BatchedF32`.
    ny32: [[F32; NEURONS]; N],
    nr32: [[F32; NEURONS]; N],
    /// The light's x in each lane, cm.
    pub light_x: F,
    /// The light's y in each lane, cm.
    pub light_y: F,
    /// The controllers, lane by lane.
    pub params: LaneParams,
    /// The sensor and motor noise streams, lane by lane.
    pub noise: LaneRng,
    /// 1.0 where the tone sounds during the next step.
    pub tone: F,
    /// Lanes that hold a trial; the others are computed but never read.
    pub live: [bool; LANES],
    /// Pair collisions and IR look-ups since each lane's trial started.
    pub collisions: [u64; LANES],
    /// IR look-ups since each lane's trial started.
    pub ir_lookups: [u64; LANES],
    /// §9 no-contact control on every lane.
    pub(crate) ghost: bool,
    /// Robots whose motor commands are held on each lane (`World::held`: a probe
    /// demonstrator), and the commands they are held at.
    pub(crate) held: [[bool; LANES]; N],
    pub(crate) held_ml: [[f64; LANES]; N],
    pub(crate) held_mr: [[f64; LANES]; N],
    sensors: SensorModel,
    dt: f64,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Variant {
    /// AVX-512 code with the 4-lane glibc `exp`.
    Avx512,
    /// AVX2 code with the 4-lane glibc `exp`.
    Avx2Fma,
    /// Portable code (SSE2 on x86_64) with the scalar libm `exp`.
    Portable,
}

fn variant() -> Variant {
    #[cfg(target_arch = "x86_64")]
    {
        if crate::brain::fastexp::usable() {
            if std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx512dq")
                && std::arch::is_x86_feature_detected!("avx512vl")
            {
                return Variant::Avx512;
            }
            return Variant::Avx2Fma;
        }
    }
    Variant::Portable
}

impl<const N: usize> Lanes<N> {
    /// `LANES` empty worlds of `N` robots sensing through `sensors`, stepped `dt` seconds at a
    /// time.
    pub fn new(sensors: SensorModel, dt: f64) -> Self {
        assert!((1..=crate::sim::world::MAX_ROBOTS).contains(&N));
        let z = [[0.0; LANES]; N];
        Lanes {
            x: z,
            y: z,
            theta: z,
            sn: z,
            cs: z,
            ml: z,
            mr: z,
            ny: [[[0.0; LANES]; NEURONS]; N],
            nr: [[[0.0; LANES]; NEURONS]; N],
            ny32: [[[0.0; LANES]; NEURONS]; N],
            nr32: [[[0.0; LANES]; NEURONS]; N],
            light_x: [0.0; LANES],
            light_y: [0.0; LANES],
            params: LaneParams::default(),
            noise: LaneRng::default(),
            tone: [0.0; LANES],
            live: [false; LANES],
            collisions: [0; LANES],
            ir_lookups: [0; LANES],
            ghost: false,
            held: [[false; LANES]; N],
            held_ml: [[0.0; LANES]; N],
            held_mr: [[0.0; LANES]; N],
            sensors,
            dt,
        }
    }

    /// Lane `l`'s robot `i` takes the body `b`.
    pub fn set_body(&mut self, l: usize, i: usize, b: &Body) {
        self.x[i][l] = b.x;
        self.y[i][l] = b.y;
        self.theta[i][l] = b.theta;
        self.sn[i][l] = b.sn;
        self.cs[i][l] = b.cs;
        self.ml[i][l] = b.ml;
        self.mr[i][l] = b.mr;
    }

    /// Lane `l`'s robot `i` as a `Body`.
    pub fn body(&self, l: usize, i: usize) -> Body {
        Body {
            x: self.x[i][l],
            y: self.y[i][l],
            theta: self.theta[i][l],
            sn: self.sn[i][l],
            cs: self.cs[i][l],
            ml: self.ml[i][l],
            mr: self.mr[i][l],
        }
    }

    /// Lane `l`'s robot `i`'s motor commands of the last step.
    pub(crate) fn motors(&self, l: usize, i: usize) -> (f64, f64) {
        (self.ml[i][l], self.mr[i][l])
    }

    /// Sets robot `i`'s neuron state in lane `l`.
    pub fn set_brain(&mut self, l: usize, i: usize, s: &CtrnnState) {
        for k in 0..NEURONS {
            self.ny[i][k][l] = s.y[k];
            self.nr[i][k][l] = s.rate[k];
            self.ny32[i][k][l] = s.y[k] as f32;
            self.nr32[i][k][l] = s.rate[k] as f32;
        }
    }

    /// Robot `i`'s neuron state in lane `l`.
    pub fn brain(&self, l: usize, i: usize) -> CtrnnState {
        if self.sensors.kernel.f32_brain() {
            return CtrnnState {
                y: std::array::from_fn(|k| self.ny32[i][k][l] as f64),
                rate: std::array::from_fn(|k| self.nr32[i][k][l] as f64),
            };
        }
        CtrnnState { y: std::array::from_fn(|k| self.ny[i][k][l]), rate: std::array::from_fn(|k| self.nr[i][k][l]) }
    }

    /// One world step on every lane (SPEC §2, as `Trial::step`). Adds each lane's pair
    /// collisions to `collisions`.
    #[inline]
    pub(crate) fn step(&mut self) {
        use std::sync::OnceLock;
        static V: OnceLock<Variant> = OnceLock::new();
        let v = *V.get_or_init(variant);
        self.step_kernel(v)
    }

    /// The step under this model's kernel, in variant `v`.
    #[inline(always)]
    fn step_kernel(&mut self, v: Variant) {
        match self.sensors.kernel {
            Kernel::Scalar => self.step_in::<false, false>(v),
            Kernel::Batched => self.step_in::<true, false>(v),
            Kernel::BatchedF32 => self.step_in::<true, true>(v),
        }
    }

    #[inline(always)]
    fn step_in<const VM: bool, const B32: bool>(&mut self, v: Variant) {
        match v {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `variant` saw AVX-512F, AVX2 and FMA, and a usable glibc-exact exp.
            Variant::Avx512 => unsafe { self.step_avx512::<VM, B32>() },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `variant` saw AVX2 and FMA, and a usable glibc-exact exp.
            Variant::Avx2Fma => unsafe { self.step_avx2_fma::<VM, B32>() },
            _ => self.step_portable::<VM, B32>(),
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,fma")]
    unsafe fn step_avx512<const VM: bool, const B32: bool>(&mut self) {
        self.step_with::<VM, B32>(
            each(|x| unsafe { sigma_exp8(x) }),
            |x| unsafe { sigma32_avx512(x) },
            |r| unsafe { r.u01_avx2() },
        )
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn step_avx2_fma<const VM: bool, const B32: bool>(&mut self) {
        self.step_with::<VM, B32>(
            each(|x| unsafe { sigma_exp4(x) }),
            each(|x| unsafe { sigma32_avx2(x) }),
            |r| unsafe { r.u01_avx2() },
        )
    }

    fn step_portable<const VM: bool, const B32: bool>(&mut self) {
        self.step_with::<VM, B32>(each(sigma_libm), each(sigma32_lanes), LaneRng::u01)
    }

    /// The compiled variants, for tests: 0 portable, 1 AVX2+FMA, 2 AVX-512 (each where
    /// the CPU and libm allow it; otherwise false).
    pub fn step_variant(&mut self, v: usize) -> bool {
        let want = match v {
            0 => Variant::Portable,
            1 => Variant::Avx2Fma,
            _ => Variant::Avx512,
        };
        let have = variant();
        let ok = want == Variant::Portable || want == have || (want == Variant::Avx2Fma && have == Variant::Avx512);
        if !ok {
            return false;
        }
        self.step_kernel(want);
        true
    }

    #[inline(always)]
    fn step_with<const VM: bool, const B32: bool>(
        &mut self,
        sigma: impl Fn(&[F; 2]) -> [F; 2],
        sigma32: impl Fn(&[F32; 2]) -> [F32; 2],
        draw: impl Fn(&mut LaneRng) -> F,
    ) {
        let mut inputs = [[[0.0; LANES]; SENSOR_COUNT]; N];
        for (i, input) in inputs.iter_mut().enumerate() {
            let mut u = [[0.0; LANES]; DRAWS_PER_STEP];
            for v in u.iter_mut() {
                *v = draw(&mut self.noise);
            }
            self.sense::<VM>(i, &u, input);
        }
        for (i, input) in inputs.iter().enumerate() {
            let motors = (&mut self.ml[i], &mut self.mr[i]);
            if B32 {
                brain::step(&self.params.f32, &mut self.ny32[i], &mut self.nr32[i], input, &sigma32, motors);
            } else {
                brain::step(&self.params.f64, &mut self.ny[i], &mut self.nr[i], input, &sigma, motors);
            }
        }
        self.hold_motors();
        for i in 0..N {
            self.advance::<VM>(i);
        }
        if !self.ghost {
            self.collide();
        }
    }

    /// Robot i's 11 inputs on every lane (`World::sense_into`).
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // lane loops index several structure-of-arrays by one lane
    fn sense<const VM: bool>(&mut self, i: usize, u: &[F; DRAWS_PER_STEP], out: &mut [F; SENSOR_COUNT]) {
        let mut ir = [[0.0; IR_COUNT]; LANES];
        if !self.ghost && VM {
            // Batched kernel: range, frame and bearing on every lane, then the table for
            // the lanes in range.
            for j in 0..N {
                if j == i {
                    continue;
                }
                let (mut d2, mut bear, mut near) = ([0.0; LANES], [0.0; LANES], [false; LANES]);
                let mut any = false;
                for l in 0..LANES {
                    let (dx, dy) = (self.x[j][l] - self.x[i][l], self.y[j][l] - self.y[i][l]);
                    d2[l] = dx * dx + dy * dy;
                    near[l] = self.sensors.in_ir_range(d2[l]) && self.live[l];
                    any |= near[l];
                }
                if !any {
                    continue;
                }
                for l in 0..LANES {
                    let (dx, dy) = (self.x[j][l] - self.x[i][l], self.y[j][l] - self.y[i][l]);
                    let (cs, sn) = (self.cs[i][l], self.sn[i][l]);
                    let lx = dx * cs + dy * sn;
                    let ly = -dx * sn + dy * cs;
                    bear[l] = crate::sim::vmath::atan2(ly, lx);
                }
                for (l, irl) in ir.iter_mut().enumerate() {
                    if near[l] {
                        self.sensors.add_table(d2[l], bear[l], irl);
                        self.ir_lookups[l] += 1;
                    }
                }
            }
        } else if !self.ghost {
            for j in 0..N {
                if j == i {
                    continue;
                }
                for (l, irl) in ir.iter_mut().enumerate() {
                    if !self.live[l] {
                        continue;
                    }
                    let (dx, dy) = (self.x[j][l] - self.x[i][l], self.y[j][l] - self.y[i][l]);
                    if self.sensors.add_robot(&self.body(l, i), dx, dy, irl) {
                        self.ir_lookups[l] += 1;
                    }
                }
            }
        }
        // `SensorModel::finish_ir`, lane-wise.
        let nz = self.sensors.ir_noise;
        for s in 0..IR_COUNT {
            for l in 0..LANES {
                let mut v = if ir[l][s] < 1.0 { ir[l][s] } else { 1.0 };
                v += -nz + (2.0 * nz) * u[s][l];
                v = if v > 0.0 { v } else { 0.0 };
                out[s][l] = if v < 1.0 { v } else { 1.0 };
            }
        }
        self.ambient::<VM>(i, u, out);
        out[10] = self.tone;
    }

    /// AL0, AL1 on every lane (`SensorModel::ambient`): the bracket of the cheap `atan2`
    /// decides the fields where both of its ends agree; the other live lanes ask the
    /// one-lane code, which calls the kernel's `atan2` (libm's or `vmath`'s).
    #[inline(always)]
    fn ambient<const VM: bool>(&self, i: usize, u: &[F; DRAWS_PER_STEP], out: &mut [F; SENSOR_COUNT]) {
        let m = &self.sensors;

        // Branch-free and in plain per-lane loops, so that it vectorises: the light in
        // each robot's frame, the noisy distance and the cheap atan2.
        let (mut a, mut noise, mut dark, mut some) = ([0.0; LANES], [0.0; LANES], [false; LANES], [false; LANES]);
        for l in 0..LANES {
            let (dx, dy) = (self.light_x[l] - self.x[i][l], self.light_y[l] - self.y[i][l]);
            let (cs, sn) = (self.cs[i][l], self.sn[i][l]);
            let lx = dx * cs + dy * sn;
            let ly = -dx * sn + dy * cs;
            let d = (dx * dx + dy * dy).sqrt();
            let dn = d * (1.0 + (-m.al_dnoise + (2.0 * m.al_dnoise) * u[8][l]));
            dark[l] = dn > m.al_range || dn.is_nan();
            noise[l] = (-m.al_bnoise + (2.0 * m.al_bnoise) * u[9][l]) * PI;
            // `atan2_approx`, branch-free.
            let (ax, ay) = (lx.abs(), ly.abs());
            let low = ay <= ax;
            let num = if low { ay } else { ax };
            let den = if low { ax } else { ay };
            some[l] = den != 0.0 && den.is_finite();
            let z = num / den;
            let z2 = z * z;
            let mut b = z * (A[0] + z2 * (A[1] + z2 * (A[2] + z2 * (A[3] + z2 * A[4]))));
            b = if ay > ax { FRAC_PI_2 - b } else { b };
            b = if lx < 0.0 { PI - b } else { b };
            a[l] = if ly < 0.0 { -b } else { b };
        }
        // The two fields at both ends of the bracket.
        let mut settled = [true; LANES];
        for l in 0..LANES {
            let in_field = |bn: f64| wrap_pi_select(bn).abs() <= m.al_half;
            let (lo, hi) = (a[l] - BEARING_MARGIN + noise[l], a[l] + BEARING_MARGIN + noise[l]);
            let (lo0, lo1) = (in_field(lo - 0.5 * PI), in_field(lo + 0.5 * PI));
            let (hi0, hi1) = (in_field(hi - 0.5 * PI), in_field(hi + 0.5 * PI));
            // `&` and `|`, not `&&` and `||`: no branches, so the loop vectorises.
            let agree = (lo0 == hi0) & (lo1 == hi1);
            settled[l] = dark[l] | (some[l] & agree);
            let on = !dark[l] & some[l] & agree;
            out[8][l] = if on & lo0 { 1.0 } else { 0.0 };
            out[9][l] = if on & lo1 { 1.0 } else { 0.0 };
        }
        for l in 0..LANES {
            if !settled[l] && self.live[l] {
                let light = (self.light_x[l], self.light_y[l]);
                let (a, b) = m.ambient(&self.body(l, i), light, u[8][l], u[9][l]);
                out[8][l] = a;
                out[9][l] = b;
            }
        }
    }

    /// Robots whose commands are held drive by them, not by their controller
    /// (`Trial::step`).
    #[inline(always)]
    fn hold_motors(&mut self) {
        for i in 0..N {
            if !self.held[i].contains(&true) {
                continue;
            }
            for l in 0..LANES {
                if self.held[i][l] {
                    self.ml[i][l] = self.held_ml[i][l];
                    self.mr[i][l] = self.held_mr[i][l];
                }
            }
        }
    }

    /// Lane `l`'s robot `i` drives by `held` (None: by its controller).
    #[inline]
    pub(crate) fn set_held(&mut self, l: usize, i: usize, held: Option<(f64, f64)>) {
        self.held[i][l] = held.is_some();
        let (ml, mr) = held.unwrap_or((0.0, 0.0));
        self.held_ml[i][l] = ml;
        self.held_mr[i][l] = mr;
    }

    /// Robot i moves on every lane (`Body::advance`): straight lanes in vector code,
    /// turning lanes through libm's `sincos`.
    #[inline(always)]
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(a < b)` on purpose: true for NaN, where `a >= b` is not
    fn advance<const VM: bool>(&mut self, i: usize) {
        let dt = self.dt;
        let mut turn = [false; LANES];
        let mut th2 = [0.0; LANES];
        let mut v = [0.0; LANES];
        let mut om = [0.0; LANES];
        for l in 0..LANES {
            let (vl, vr) = (self.ml[i][l] * CM_PER_MOTOR_STEP, self.mr[i][l] * CM_PER_MOTOR_STEP);
            v[l] = 0.5 * (vl + vr);
            om[l] = (vr - vl) / AXLE_CM;
            turn[l] = !(om[l].abs() < OMEGA_EPS);
            th2[l] = self.theta[i][l] + om[l] * dt;
            if !turn[l] {
                self.x[i][l] += v[l] * dt * self.cs[i][l];
                self.y[i][l] += v[l] * dt * self.sn[i][l];
            }
        }
        if VM {
            // Batched kernel: `vmath::sincos` on every lane, kept where the robot turns.
            for l in 0..LANES {
                let (s2, c2) = crate::sim::vmath::sincos(th2[l]);
                let r = v[l] / om[l];
                let t = turn[l];
                self.x[i][l] = if t { self.x[i][l] + r * (s2 - self.sn[i][l]) } else { self.x[i][l] };
                self.y[i][l] = if t { self.y[i][l] - r * (c2 - self.cs[i][l]) } else { self.y[i][l] };
                self.theta[i][l] = if t { th2[l] } else { self.theta[i][l] };
                self.sn[i][l] = if t { s2 } else { self.sn[i][l] };
                self.cs[i][l] = if t { c2 } else { self.cs[i][l] };
            }
            return;
        }
        for l in 0..LANES {
            if turn[l] && self.live[l] {
                let (s2, c2) = sincos(th2[l]);
                let r = v[l] / om[l];
                self.x[i][l] += r * (s2 - self.sn[i][l]);
                self.y[i][l] -= r * (c2 - self.cs[i][l]);
                self.theta[i][l] = th2[l];
                self.sn[i][l] = s2;
                self.cs[i][l] = c2;
            }
        }
    }

    /// C-1 on every lane (`World::collide`).
    #[inline(always)]
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(a < b)` on purpose: true for NaN, where `a >= b` is not
    fn collide(&mut self) {
        let dmin = 2.0 * BODY_RADIUS_CM;
        for i in 0..N {
            for j in i + 1..N {
                // Most steps no pair touches: test every lane first, push only if one does.
                let mut any = false;
                for l in 0..LANES {
                    let (dx, dy) = (self.x[j][l] - self.x[i][l], self.y[j][l] - self.y[i][l]);
                    any |= !(dx * dx + dy * dy >= dmin * dmin);
                }
                if !any {
                    continue;
                }
                for l in 0..LANES {
                    let (dx, dy) = (self.x[j][l] - self.x[i][l], self.y[j][l] - self.y[i][l]);
                    let d2 = dx * dx + dy * dy;
                    let hit = !(d2 >= dmin * dmin);
                    let d = d2.sqrt();
                    let pos = d > 0.0;
                    let ux = if pos { dx / d } else { 1.0 };
                    let uy = if pos { dy / d } else { 0.0 };
                    let h = 0.5 * (dmin - d);
                    if hit {
                        self.x[i][l] -= ux * h;
                        self.y[i][l] -= uy * h;
                        self.x[j][l] += ux * h;
                        self.y[j][l] += uy * h;
                        self.collisions[l] += 1;
                    }
                }
            }
        }
    }
}

/// `sensors::wrap_pi` as two selects, so that a loop over lanes vectorises (the
/// branches of `wrap_pi` kept it scalar): the same value for every input, NaN included.
#[inline(always)]
fn wrap_pi_select(a: f64) -> f64 {
    let b = if a <= -PI { a + 2.0 * PI } else { a };
    if a > PI {
        a - 2.0 * PI
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::wrap_pi_select;
    use crate::sim::sensors::wrap_pi;
    use std::f64::consts::PI;

    #[test]
    fn wrap_pi_select_is_wrap_pi() {
        let mut s = super::super::rng::seed_state(3);
        let edges = [0.0, PI, -PI, 3.0 * PI, -3.0 * PI, f64::INFINITY, f64::NEG_INFINITY, -0.0];
        let near = edges.iter().flat_map(|&e: &f64| [e, e.next_up(), e.next_down()]);
        let random = (0..100_000).map(|_| (super::super::rng::u01(&mut s) - 0.5) * 8.0 * PI);
        for a in near.chain(random) {
            assert_eq!(wrap_pi_select(a).to_bits(), wrap_pi(a).to_bits(), "a = {a}");
        }
        assert!(wrap_pi_select(f64::NAN).is_nan());
    }
}
