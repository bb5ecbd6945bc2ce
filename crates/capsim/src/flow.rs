//! Imposed (undisturbed) flows.

/// An axisymmetric imposed flow v∞(x, r), in units of Gd.
pub trait ImposedFlow: Send + Sync + std::fmt::Debug {
    /// Velocity (v_x, v_r) at (x, r).
    fn velocity(&self, x: f64, r: f64) -> (f64, f64);
    /// A boxed copy.
    fn clone_box(&self) -> Box<dyn ImposedFlow>;
}

/// Uniaxial extension along the axis, eq. (3.1): `v∞ = (2x, −r)`, extension rate 2G.
#[derive(Debug, Clone, Copy, Default)]
pub struct Elongational;

impl ImposedFlow for Elongational {
    fn velocity(&self, x: f64, r: f64) -> (f64, f64) {
        (2.0 * x, -r)
    }

    fn clone_box(&self) -> Box<dyn ImposedFlow> {
        Box::new(*self)
    }
}

/// Fluid at rest at infinity.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiescent;

impl ImposedFlow for Quiescent {
    fn velocity(&self, _x: f64, _r: f64) -> (f64, f64) {
        (0.0, 0.0)
    }

    fn clone_box(&self) -> Box<dyn ImposedFlow> {
        Box::new(*self)
    }
}
