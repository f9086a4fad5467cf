//! The controller's number type: `f64`, or `f32` under `Kernel::BatchedF32`. One
//! generic Euler step per path (`CtrnnState::step`/`step_f32` for one trial,
//! `batch::lanes::brain::step` for the lanes) serves both precisions: the same
//! operations in the same order, in `f64` or in `f32`.

use std::ops::{Add, AddAssign, Mul, Sub};

/// The controller's number type: `f64`, or `f32` under `BatchedF32`.
pub(crate) trait Real:
    Copy + Default + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + AddAssign
{
    /// A parameter, an input or a stored state in this precision (`f32`: rounded; a
    /// state stored as the `f64` of an `f32` comes back exactly).
    fn of(x: f64) -> Self;
    /// Exactly this value as an `f64`.
    fn wide(self) -> f64;
}

impl Real for f64 {
    #[inline(always)]
    fn of(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn wide(self) -> f64 {
        self
    }
}

impl Real for f32 {
    #[inline(always)]
    fn of(x: f64) -> f32 {
        x as f32
    }
    #[inline(always)]
    fn wide(self) -> f64 {
        self as f64
    }
}
