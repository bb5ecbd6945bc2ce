//! Forward-mode dual numbers with three derivative components: the ring Stokeslet and its
//! gradient in its three arguments (x̂, σ₀, σ) from one evaluation of the same formulas
//! ([`crate::bim::linearisation`]), exact to round-off where differences lose half the digits.
//!
//! A value `a + Σ_k a_k ε_k` with `ε_j ε_k = 0`: every operation applies the chain rule to the
//! derivative part. [`Scalar`] is the arithmetic the kernel's formulas need, implemented by
//! `f64` (the kernel itself) and [`Dual3`] (its gradient).

// The product and quotient rules use the other operators by design.
#![allow(clippy::suspicious_arithmetic_impl)]

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic of the kernel formulas: a field with square roots, mixed with `f64`
/// constants on the right.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// Whether the type carries derivatives (false for `f64`: their factors are skipped).
    const DERIVATIVES: bool;
    /// The value (derivatives dropped).
    fn value(self) -> f64;
    /// The constant c (zero derivatives).
    fn constant(c: f64) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// `f(self)` for a function with value `f` and derivative `df` at [`Scalar::value`].
    fn chain(self, f: f64, df: f64) -> Self;
}

impl Scalar for f64 {
    const DERIVATIVES: bool = false;
    fn value(self) -> f64 {
        self
    }
    fn constant(c: f64) -> Self {
        c
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn chain(self, f: f64, _: f64) -> Self {
        f
    }
}

/// `v + Σ_k d[k] ε_k`: a value with its derivatives in three variables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual3 {
    /// The value.
    pub v: f64,
    /// Its derivatives.
    pub d: [f64; 3],
}

impl Dual3 {
    /// The k-th independent variable at the value v.
    pub fn variable(v: f64, k: usize) -> Self {
        let mut d = [0.0; 3];
        d[k] = 1.0;
        Dual3 { v, d }
    }

    fn map(self, v: f64, scale: f64) -> Self {
        Dual3 {
            v,
            d: self.d.map(|a| a * scale),
        }
    }
}

impl Scalar for Dual3 {
    const DERIVATIVES: bool = true;
    fn value(self) -> f64 {
        self.v
    }
    fn constant(c: f64) -> Self {
        Dual3 { v: c, d: [0.0; 3] }
    }
    fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        self.map(s, 0.5 / s)
    }
    fn chain(self, f: f64, df: f64) -> Self {
        self.map(f, df)
    }
}

impl Add for Dual3 {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Dual3 {
            v: self.v + o.v,
            d: [self.d[0] + o.d[0], self.d[1] + o.d[1], self.d[2] + o.d[2]],
        }
    }
}

impl Sub for Dual3 {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + (-o)
    }
}

impl Neg for Dual3 {
    type Output = Self;
    fn neg(self) -> Self {
        self.map(-self.v, -1.0)
    }
}

impl Mul for Dual3 {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let d = |k: usize| self.d[k] * o.v + self.v * o.d[k];
        Dual3 {
            v: self.v * o.v,
            d: [d(0), d(1), d(2)],
        }
    }
}

impl Div for Dual3 {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let q = self.v / o.v;
        let d = |k: usize| (self.d[k] - q * o.d[k]) / o.v;
        Dual3 {
            v: q,
            d: [d(0), d(1), d(2)],
        }
    }
}

impl Add<f64> for Dual3 {
    type Output = Self;
    fn add(self, c: f64) -> Self {
        Dual3 {
            v: self.v + c,
            d: self.d,
        }
    }
}

impl Sub<f64> for Dual3 {
    type Output = Self;
    fn sub(self, c: f64) -> Self {
        self + (-c)
    }
}

impl Mul<f64> for Dual3 {
    type Output = Self;
    fn mul(self, c: f64) -> Self {
        self.map(self.v * c, c)
    }
}

impl Div<f64> for Dual3 {
    type Output = Self;
    fn div(self, c: f64) -> Self {
        self * (1.0 / c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_a_rational_and_root_expression() {
        // f(a, b, c) = √(a² + b)·c / (a − c) at (2, 5, 1): f = 3, ∂f/∂a = 2/3 − 3 = −7/3,
        // ∂f/∂b = 1/6, ∂f/∂c = 3 + 3 = 6 (by hand).
        let (a, b, c) = (
            Dual3::variable(2.0, 0),
            Dual3::variable(5.0, 1),
            Dual3::variable(1.0, 2),
        );
        let f = (a * a + b).sqrt() * c / (a - c);
        let expected = [-7.0 / 3.0, 1.0 / 6.0, 6.0];
        assert!((f.v - 3.0).abs() < 1e-15);
        for k in 0..3 {
            assert!((f.d[k] - expected[k]).abs() < 1e-14, "{k}: {}", f.d[k]);
        }
    }
}
