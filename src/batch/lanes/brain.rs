//! The controller in lanes: every lane's CTRNN parameters and one Euler step of a
//! robot's CTRNN on all lanes at once (`CtrnnState::step`, or `CtrnnState::step_f32`
//! under `Kernel::BatchedF32`), with σ per CPU variant. One generic step serves both
//! precisions: the same operations in the same order, in `f64` or in `f32`.

use super::super::{F, LANES};
use crate::brain::ctrnn::{FIRST_INTER, FIRST_MOTOR, INTER, MOTOR_LANE, SENSORY};
use crate::brain::{CtrnnParams, Real, NEURONS};
use crate::sim::sensors::SENSOR_COUNT;

/// One f32 per lane (the `BatchedF32` kernel's controller).
pub(crate) type F32 = [f32; LANES];

/// Every lane's controller parameters in one precision. `w_inter` holds the 3
/// inter-neuron targets, then the 2 motor targets.
#[derive(Clone, Debug)]
pub(crate) struct Weights<T> {
    rate: [[T; LANES]; NEURONS],
    bias: [[T; LANES]; NEURONS],
    gain: [T; LANES],
    w_sens: [[[T; LANES]; INTER]; SENSORY],
    w_inter: [[[T; LANES]; 5]; INTER],
}

impl<T: Real> Default for Weights<T> {
    fn default() -> Self {
        let z = T::default();
        Weights {
            rate: [[z; LANES]; NEURONS],
            bias: [[z; LANES]; NEURONS],
            gain: [z; LANES],
            w_sens: [[[z; LANES]; INTER]; SENSORY],
            w_inter: [[[z; LANES]; 5]; INTER],
        }
    }
}

impl<T: Real> Weights<T> {
    fn set(&mut self, l: usize, p: &CtrnnParams) {
        for i in 0..NEURONS {
            self.rate[i][l] = T::of(p.rate[i]);
            self.bias[i][l] = T::of(p.bias[i]);
        }
        self.gain[l] = T::of(p.gain);
        for j in 0..SENSORY {
            for k in 0..INTER {
                self.w_sens[j][k][l] = T::of(p.w_sens[j][k]);
            }
        }
        for j in 0..INTER {
            for k in 0..INTER {
                self.w_inter[j][k][l] = T::of(p.w_inter[j][k]);
            }
            for k in 0..2 {
                self.w_inter[j][INTER + k][l] = T::of(p.w_inter[j][MOTOR_LANE + k]);
            }
        }
    }
}

/// Controller parameters, one set per lane, in f64 and (for `BatchedF32`) in f32.
#[derive(Clone, Debug, Default)]
pub struct LaneParams {
    pub(super) f64: Weights<f64>,
    pub(super) f32: Weights<f32>,
}

impl LaneParams {
    /// Lane `l` takes the parameters `p`.
    pub fn set(&mut self, l: usize, p: &CtrnnParams) {
        self.f64.set(l, p);
        self.f32.set(l, p);
    }
}

/// One Euler step of a robot's CTRNN on every lane (`CtrnnState::step`, or
/// `CtrnnState::step_f32` in `f32`): potentials `y` and rates `r` from the previous
/// rates and `input`, then its motor commands `ml`, `mr` in f64.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // lane loops index several structure-of-arrays by one lane
pub(crate) fn step<T: Real>(
    p: &Weights<T>,
    y: &mut [[T; LANES]; NEURONS],
    r: &mut [[T; LANES]; NEURONS],
    input: &[F; SENSOR_COUNT],
    sigma: &impl Fn(&[[T; LANES]; 2]) -> [[T; LANES]; 2],
    (ml, mr): (&mut F, &mut F),
) {
    let z = T::default();
    let mut inter = [[z; LANES]; INTER];
    let mut motor = [[z; LANES]; 2];
    for j in 0..SENSORY {
        for k in 0..INTER {
            for l in 0..LANES {
                inter[k][l] += p.w_sens[j][k][l] * r[j][l];
            }
        }
    }
    for j in 0..INTER {
        for l in 0..LANES {
            let sj = r[FIRST_INTER + j][l];
            for k in 0..INTER {
                inter[k][l] += p.w_inter[j][k][l] * sj;
            }
            for k in 0..2 {
                motor[k][l] += p.w_inter[j][INTER + k][l] * sj;
            }
        }
    }
    for n in 0..NEURONS {
        for l in 0..LANES {
            let d = if n < SENSORY {
                p.gain[l] * T::of(input[n][l])
            } else if n < FIRST_MOTOR {
                inter[n - FIRST_INTER][l]
            } else {
                motor[n - FIRST_MOTOR][l]
            };
            y[n][l] += p.rate[n][l] * (d - y[n][l]);
        }
    }
    // σ two neurons at a time (sixteen f32 lanes fill an AVX-512 register).
    for n in (0..NEURONS).step_by(2) {
        let mut x = [[z; LANES]; 2];
        for (h, xh) in x.iter_mut().enumerate() {
            for l in 0..LANES {
                xh[l] = y[n + h][l] + p.bias[n + h][l];
            }
        }
        [r[n], r[n + 1]] = sigma(&x);
    }
    // In f64 from the f64 value of the rate, as `CtrnnState::motors`.
    for l in 0..LANES {
        ml[l] = 2000.0 * r[FIRST_MOTOR][l].wide() - 1000.0;
        mr[l] = 2000.0 * r[FIRST_MOTOR + 1][l].wide() - 1000.0;
    }
}

/// σ on every lane with libm's `exp` (`ctrnn::sigma`).
#[inline(always)]
pub(crate) fn sigma_libm(x: &F) -> F {
    std::array::from_fn(|l| crate::brain::ctrnn::sigma(x[l]))
}

/// σ on every lane with the 8-lane glibc-exact `exp` (`fastexp::exp8`, the bits of
/// `exp4`).
///
/// Not a `target_feature` function but `inline(always)`, so it is always inlined into
/// `step_avx512` (whose features its intrinsics then get): as a `target_feature`
/// function it may only be `#[inline]`, and once other code grew the crate LLVM left it
/// out of line — a call per neuron, a third slower step.
///
/// # Safety
/// Only inside a function with AVX-512F, AVX-512DQ, AVX2 and FMA enabled, and
/// `fastexp::usable()`.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn sigma_exp8(x: &F) -> F {
    use std::arch::x86_64::*;
    let mut out = [0.0; LANES];
    // SAFETY: the caller has the CPU features; `x` and `out` hold 8 f64 each.
    unsafe {
        let one = _mm512_set1_pd(1.0);
        let v = _mm512_loadu_pd(x.as_ptr());
        let e = crate::brain::fastexp::exp8(_mm512_xor_pd(v, _mm512_set1_pd(-0.0)));
        _mm512_storeu_pd(out.as_mut_ptr(), _mm512_div_pd(one, _mm512_add_pd(one, e)));
    }
    out
}

/// σ on every lane with the 4-lane glibc-exact `exp` (`CtrnnState::step_avx2_fma`).
///
/// `inline(always)` for the reason given at [`sigma_exp8`].
///
/// # Safety
/// Only inside a function with AVX2 and FMA enabled, and `fastexp::usable()`.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn sigma_exp4(x: &F) -> F {
    use std::arch::x86_64::*;
    let mut out = [0.0; LANES];
    for c in (0..LANES).step_by(4) {
        // SAFETY: the caller has the CPU features; `x` and `out` hold LANES ≥ c + 4 f64.
        unsafe {
            let one = _mm256_set1_pd(1.0);
            let v = _mm256_loadu_pd(x[c..].as_ptr());
            let e = crate::brain::fastexp::exp4(_mm256_xor_pd(v, _mm256_set1_pd(-0.0)));
            _mm256_storeu_pd(out[c..].as_mut_ptr(), _mm256_div_pd(one, _mm256_add_pd(one, e)));
        }
    }
    out
}

/// σ of two neurons by `sigma`, one neuron after the other.
#[inline(always)]
pub fn each<T>(sigma: impl Fn(&[T; LANES]) -> [T; LANES]) -> impl Fn(&[[T; LANES]; 2]) -> [[T; LANES]; 2] {
    move |x| [sigma(&x[0]), sigma(&x[1])]
}

/// `sigma32` on every lane of two neurons with `sigma32x16` (sixteen lanes a register):
/// the same bits.
///
/// # Safety
/// Only inside a function with AVX-512F enabled.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub unsafe fn sigma32_avx512(x: &[F32; 2]) -> [F32; 2] {
    use std::arch::x86_64::*;
    const { assert!(2 * LANES == 16) };
    let mut out = [[0.0f32; LANES]; 2];
    // SAFETY: the caller has AVX-512F; `x` and `out` hold 2 × 8 = 16 contiguous f32.
    unsafe {
        _mm512_storeu_ps(out.as_mut_ptr().cast(), crate::brain::sigma32::sigma32x16(_mm512_loadu_ps(x.as_ptr().cast())))
    };
    out
}

/// `sigma32` on every lane, one at a time (the portable variant).
#[inline(always)]
pub(crate) fn sigma32_lanes(x: &F32) -> F32 {
    x.map(crate::brain::sigma32::sigma32)
}

/// `sigma32` on every lane with `sigma32x8`: the same bits.
///
/// # Safety
/// Only inside a function with AVX2 and FMA enabled.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn sigma32_avx2(x: &F32) -> F32 {
    use std::arch::x86_64::*;
    let mut out = [0.0f32; LANES];
    // SAFETY: the caller has AVX2 and FMA; `x` and `out` hold LANES = 8 f32.
    unsafe { _mm256_storeu_ps(out.as_mut_ptr(), crate::brain::sigma32::sigma32x8(_mm256_loadu_ps(x.as_ptr()))) };
    out
}
