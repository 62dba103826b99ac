//! Supports: a bearing's or a pedestal's stiffness and damping to what carries it, isotropic
//! (`k`, `c`) or as full 2×2 matrices in the fixed frame's lateral axes Y, Z, each coefficient a
//! constant or a table over spin speed. The force on the shaft is −K·[Y, Z]ᵀ − C·[Ẏ, Ż]ᵀ with
//! K = [[kyy, kyz], [kzy, kzz]] (ROSS, whose lateral axes are x, y: kxx ↔ kyy, kxy ↔ kyz,
//! kyx ↔ kzy, kyy ↔ kzz). Tables are interpolated by PCHIP and held at their end values outside
//! their speed range (the checker warns when a study goes there). ROSS fits a smoothing spline
//! (falling back to linear or quadratic interpolation) and extrapolates, so the two differ
//! between and beyond the knots, not at them.

use serde::Serialize;

use crate::source::Span;

/// A coefficient: a constant, or tabulated against spin speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Coefficient {
    Constant(f64),
    Table(SpeedTable),
}

impl Coefficient {
    /// The value at spin speed Ω [rad/s].
    pub fn at(&self, omega: f64) -> f64 {
        match self {
            Coefficient::Constant(v) => *v,
            Coefficient::Table(t) => t.at(omega),
        }
    }

    pub fn constant(&self) -> Option<f64> {
        match self {
            Coefficient::Constant(v) => Some(*v),
            Coefficient::Table(_) => None,
        }
    }
}

/// Values at strictly increasing spin speeds [rad/s] (at least two; the checker ensures it).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpeedTable {
    pub speeds: Vec<f64>,
    pub values: Vec<f64>,
}

impl SpeedTable {
    /// The speed range the table covers [rad/s].
    pub fn range(&self) -> (f64, f64) {
        (self.speeds[0], self.speeds[self.speeds.len() - 1])
    }

    /// The piecewise cubic Hermite interpolant whose slopes keep the data's monotonicity (PCHIP:
    /// F. N. Fritsch, R. E. Carlson, "Monotone piecewise cubic interpolation", *SIAM J. Numer.
    /// Anal.* 17 (1980) 238–246; slopes as in Fritsch & Butland, *SIAM J. Sci. Stat. Comput.* 5
    /// (1984), the weighted harmonic mean of SciPy's `PchipInterpolator`), held at the end values
    /// outside the table.
    pub fn at(&self, omega: f64) -> f64 {
        let (x, y) = (&self.speeds, &self.values);
        let last = x.len() - 1;
        // A NaN speed has no place in the table: it reads the first value.
        if omega.is_nan() || omega <= x[0] {
            return y[0];
        }
        if omega >= x[last] {
            return y[last];
        }
        let i = x.partition_point(|&xi| xi <= omega) - 1;
        let h = x[i + 1] - x[i];
        let t = (omega - x[i]) / h;
        let (d0, d1) = (self.slope(i), self.slope(i + 1));
        let (h00, h10) = ((1.0 + 2.0 * t) * (1.0 - t).powi(2), t * (1.0 - t).powi(2));
        let (h01, h11) = (t * t * (3.0 - 2.0 * t), t * t * (t - 1.0));
        h00 * y[i] + h10 * h * d0 + h01 * y[i + 1] + h11 * h * d1
    }

    /// The secant slope of interval i.
    fn secant(&self, i: usize) -> f64 {
        (self.values[i + 1] - self.values[i]) / (self.speeds[i + 1] - self.speeds[i])
    }

    /// PCHIP's derivative at knot k: zero at a local extremum, the weighted harmonic mean of the
    /// neighbouring secants inside, and a shape-preserving three-point formula at the ends.
    fn slope(&self, k: usize) -> f64 {
        let n = self.speeds.len();
        if n == 2 {
            return self.secant(0);
        }
        let h = |i: usize| self.speeds[i + 1] - self.speeds[i];
        if k == 0 || k == n - 1 {
            let (i0, i1) = if k == 0 { (0, 1) } else { (n - 2, n - 3) };
            let (d0, d1) = (self.secant(i0), self.secant(i1));
            let d = ((2.0 * h(i0) + h(i1)) * d0 - h(i0) * d1) / (h(i0) + h(i1));
            return if d.signum() != d0.signum() {
                0.0
            } else if d0.signum() != d1.signum() && d.abs() > 3.0 * d0.abs() {
                3.0 * d0
            } else {
                d
            };
        }
        let (a, b) = (self.secant(k - 1), self.secant(k));
        if a == 0.0 || b == 0.0 || a.signum() != b.signum() {
            return 0.0;
        }
        let (w1, w2) = (2.0 * h(k) + h(k - 1), h(k) + 2.0 * h(k - 1));
        (w1 + w2) / (w1 / a + w2 / b)
    }
}

/// A support's 2×2 stiffness and damping in the fixed frame's lateral axes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Coefficients {
    pub kyy: Coefficient,
    pub kyz: Coefficient,
    pub kzy: Coefficient,
    pub kzz: Coefficient,
    pub cyy: Coefficient,
    pub cyz: Coefficient,
    pub czy: Coefficient,
    pub czz: Coefficient,
}

impl Coefficients {
    /// The eight coefficients with their field names, in the order above.
    pub fn named(&self) -> [(&'static str, &Coefficient); 8] {
        [
            ("kyy", &self.kyy),
            ("kyz", &self.kyz),
            ("kzy", &self.kzy),
            ("kzz", &self.kzz),
            ("cyy", &self.cyy),
            ("cyz", &self.cyz),
            ("czy", &self.czy),
            ("czz", &self.czz),
        ]
    }
}

impl Coefficients {
    /// The complex-coordinate form at spin speed Ω (docs/theory.md §4.6): the force on the shaft
    /// is F = −(k_f Z + k_b Z̄) − (c_f Ż + c_b Ż̄); returns (k_f, k_b, c_f, c_b).
    pub fn complex_at(&self, omega: f64) -> [(f64, f64); 4] {
        let v = |x: &Coefficient| x.at(omega);
        let forward = |yy: f64, yz: f64, zy: f64, zz: f64| ((yy + zz) / 2.0, (zy - yz) / 2.0);
        let backward = |yy: f64, yz: f64, zy: f64, zz: f64| ((yy - zz) / 2.0, (zy + yz) / 2.0);
        let k = (v(&self.kyy), v(&self.kyz), v(&self.kzy), v(&self.kzz));
        let c = (v(&self.cyy), v(&self.cyz), v(&self.czy), v(&self.czz));
        [
            forward(k.0, k.1, k.2, k.3),
            backward(k.0, k.1, k.2, k.3),
            forward(c.0, c.1, c.2, c.3),
            backward(c.0, c.1, c.2, c.3),
        ]
    }
}

/// What a support is made of.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Support {
    /// The same constant k and c in every lateral direction, no cross-coupling.
    Isotropic { k: f64, c: f64 },
    /// Anisotropic, cross-coupled or speed-dependent.
    General(Box<Coefficients>),
}

impl Support {
    /// A support given in matrix form that is isotropic after all (equal constant direct terms,
    /// no cross-coupling) is the isotropic one: the same physics, on the n-DOF path.
    pub fn simplified(self) -> Support {
        let Support::General(c) = &self else {
            return self;
        };
        let constants: Option<Vec<f64>> = c.named().iter().map(|(_, x)| x.constant()).collect();
        match constants.as_deref() {
            Some(&[kyy, 0.0, 0.0, kzz, cyy, 0.0, 0.0, czz]) if kyy == kzz && cyy == czz => {
                Support::Isotropic { k: kyy, c: cyy }
            }
            _ => self,
        }
    }
}

/// A non-rotating mass station (a bearing housing or pedestal) carried by its own support to
/// ground; bearings with `on: PEDESTAL` connect a shaft node to it (ROSS's `n_link` and point
/// mass).
#[derive(Clone, Debug, Serialize)]
pub struct Pedestal {
    pub name: String,
    /// The FE node of the axial station it stands at.
    pub node: u32,
    /// Its mass moving in Y and in Z [kg].
    pub mass_y: f64,
    pub mass_z: f64,
    /// To ground.
    pub support: Support,
    #[serde(skip)]
    pub span: Span,
}
