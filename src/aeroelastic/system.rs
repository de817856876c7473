//! The linear aeroelastic system in generalised coordinates q: a structure (M, C, K) and
//! airfoil strips whose plunge and pitch are linear in q. Each strip's loads follow
//! [`crate::aero::section`]; with the circulatory load per unit downwash g = U g1, a strip of
//! width w adds, in generalised forces,
//!
//!   Q = -Ma q'' - U Cnc q' + U f (r . q' + U p . q - lambda0)
//!
//! with f = w T^T g1, r = T^T e_w, p = T^T e_theta (T the strip's 2 x n motion). The
//! equations of motion are then
//!
//!   (M + Ma) q'' + (C + U Cnc - U F R) q' + (K - U^2 F P) q + U f lambda0 = 0,
//!
//! F R = sum f r^T and F P = sum f p^T. Peters' states close them in the time domain
//! (the first-order state matrix at each speed), Theodorsen's C(k) in the frequency domain
//! (the p-k iteration), and lambda0 = 0 gives quasi-steady aerodynamics. A swept strip
//! sees only the speed's part normal to its span, U_n = ratio U, in every term.

use nalgebra::{DMatrix, DVector, Matrix2xX};
use num_complex::Complex64;

use super::peters::FiniteState;
use super::theodorsen::theodorsen;
use crate::aero::section::{Section, PITCH};

/// The structure in generalised coordinates.
#[derive(Clone, Debug)]
pub struct Structure {
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
}

/// One aerodynamic strip: its section, its width, and how it moves: rows plunge (up) and
/// pitch (nose up) per generalised coordinate.
#[derive(Clone, Debug)]
pub struct Strip {
    pub section: Section,
    pub width: f64,
    pub motion: Matrix2xX<f64>,
    /// The share of the free-stream speed normal to the strip's span (cos of the sweep; 1
    /// for an unswept strip): the section sees U_n = ratio U (sweep independence, as the
    /// trim's strips do).
    pub speed_ratio: f64,
}

/// A strip reduced to the three vectors its loads need (see the module's equations).
#[derive(Clone, Debug)]
struct Reduced {
    f: DVector<f64>,
    r: DVector<f64>,
    p: DVector<f64>,
    /// The semichord over the speed ratio, b / ratio: where the free-stream speed U meets
    /// it (the wake's U / b, the reduced frequency omega b / U), U_n / b results.
    semichord: f64,
}

/// The aeroelastic system at one air density.
#[derive(Clone, Debug)]
pub struct AeroelasticSystem {
    pub structure: Structure,
    pub density: f64,
    /// M + Ma, independent of speed.
    mass: DMatrix<f64>,
    /// The non-circulatory damping per unit speed.
    cnc: DMatrix<f64>,
    fr: DMatrix<f64>,
    fp: DMatrix<f64>,
    strips: Vec<Reduced>,
}

/// How the wake is represented.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wake {
    /// lambda0 = 0: C(k) = 1.
    QuasiSteady,
    /// Peters' finite-state inflow with this many states per strip.
    Peters(usize),
    /// Theodorsen's exact C(k), by p-k iteration.
    Theodorsen,
}

impl AeroelasticSystem {
    pub fn new(structure: Structure, strips: &[Strip], density: f64) -> Result<Self, String> {
        let n = structure.mass.nrows();
        for (name, m) in [
            ("mass", &structure.mass),
            ("damping", &structure.damping),
            ("stiffness", &structure.stiffness),
        ] {
            if m.nrows() != n || m.ncols() != n {
                return Err(format!("the structure's {name} matrix is not {n} x {n}"));
            }
        }
        if !(density > 0.0 && density.is_finite()) {
            return Err(format!("the air density {density} is not positive"));
        }
        let mut mass = structure.mass.clone();
        let mut cnc = DMatrix::zeros(n, n);
        let (mut fr, mut fp) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        let mut reduced = Vec::with_capacity(strips.len());
        for (i, s) in strips.iter().enumerate() {
            if s.motion.ncols() != n {
                return Err(format!(
                    "strip {i} moves with {} coordinates, not {n}",
                    s.motion.ncols()
                ));
            }
            let sec = &s.section;
            if !(sec.semichord > 0.0 && s.width > 0.0 && sec.lift_slope.is_finite()) {
                return Err(format!(
                    "strip {i}: the semichord ({}) and width ({}) must be positive",
                    sec.semichord, s.width
                ));
            }
            if !(s.speed_ratio > 0.0 && s.speed_ratio <= 1.0 + 1e-12) {
                return Err(format!(
                    "strip {i}: the normal share of the speed ({}) is not in (0, 1]",
                    s.speed_ratio
                ));
            }
            // Every speed in the section's loads is U_n = ratio U: the apparent damping
            // and the circulation scale with it, the pitch's downwash U_n theta too, and
            // the wake's time scale b / U_n.
            let (t, kappa) = (&s.motion, s.speed_ratio);
            mass += t.transpose() * sec.apparent_mass(density) * t * s.width;
            cnc += t.transpose() * sec.apparent_damping(density, kappa) * t * s.width;
            let f = t.transpose() * sec.circulation(density, kappa) * s.width;
            let r = t.transpose() * sec.downwash_rate();
            let p = t.transpose() * PITCH * kappa;
            fr += &f * r.transpose();
            fp += &f * p.transpose();
            reduced.push(Reduced {
                f,
                r,
                p,
                semichord: sec.semichord / kappa,
            });
        }
        Ok(AeroelasticSystem {
            structure,
            density,
            mass,
            cnc,
            fr,
            fp,
            strips: reduced,
        })
    }

    /// The number of generalised coordinates.
    pub fn size(&self) -> usize {
        self.mass.nrows()
    }

    /// Damping and stiffness at speed u with lambda0 = 0.
    fn quasi_steady(&self, u: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let c = &self.structure.damping + &self.cnc * u - &self.fr * u;
        let k = &self.structure.stiffness - &self.fp * (u * u);
        (c, k)
    }

    /// The first-order state matrix at speed u, states [q, q', lambda (per strip)]; its
    /// eigenvalues are the aeroelastic roots p (1/s). `inflow` None is quasi-steady.
    pub fn state_matrix(
        &self,
        u: f64,
        inflow: Option<&FiniteState>,
    ) -> Result<DMatrix<f64>, String> {
        let n = self.size();
        let ns = inflow.map_or(0, |fs| fs.len());
        let size = 2 * n + ns * self.strips.len();
        let minv = self
            .mass
            .clone()
            .try_inverse()
            .ok_or("the mass matrix (with apparent mass) is singular")?;
        let (c, k) = self.quasi_steady(u);
        let mut x = DMatrix::zeros(size, size);
        for i in 0..n {
            x[(i, n + i)] = 1.0;
        }
        // q'' = -M^-1 (K q + C q' + G lambda), G's block for strip j = U f_j (b^T / 2).
        let mut acc = DMatrix::zeros(n, size);
        acc.view_mut((0, 0), (n, n)).copy_from(&(-&minv * k));
        acc.view_mut((0, n), (n, n)).copy_from(&(-&minv * c));
        if let Some(fs) = inflow {
            for (j, s) in self.strips.iter().enumerate() {
                let g = -&minv * &s.f * (0.5 * u) * fs.b.transpose();
                acc.view_mut((0, 2 * n + j * ns), (n, ns)).copy_from(&g);
            }
        }
        x.view_mut((n, 0), (n, size)).copy_from(&acc);
        if let Some(fs) = inflow {
            // lambda' = A^-1 c (r . q'' + U p . q') - (U/b) A^-1 lambda.
            let ainv =
                fs.a.clone()
                    .try_inverse()
                    .ok_or("the inflow matrix A is singular")?;
            let ac = &ainv * &fs.c;
            for (j, s) in self.strips.iter().enumerate() {
                let row0 = 2 * n + j * ns;
                let mut wdot = acc.transpose() * &s.r;
                for i in 0..n {
                    wdot[n + i] += u * s.p[i];
                }
                let block = &ac * wdot.transpose();
                let mut v = x.view_mut((row0, 0), (ns, size));
                v += block;
                let mut d = x.view_mut((row0, row0), (ns, ns));
                d -= &ainv * (u / s.semichord);
            }
        }
        Ok(x)
    }

    /// The p-k matrices at speed u and frequency omega: the circulatory loads scaled by
    /// Theodorsen's C(k) of each strip, k = omega b / U, split into an effective damping and
    /// stiffness so that the quadratic problem is exact where Re p = 0.
    pub fn pk_matrices(&self, u: f64, omega: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.size();
        let mut c = &self.structure.damping + &self.cnc * u;
        let mut k = self.structure.stiffness.clone();
        for s in &self.strips {
            let ck = theodorsen(omega.abs() * s.semichord / u);
            let (f, g) = (ck.re, ck.im);
            // U f [C(k)(i w r + U p)]: stiffness U f (F U p - G w r), damping U f (F r + G U/w p).
            let gw = if omega.abs() > 1e-12 {
                g * u / omega.abs()
            } else {
                0.0
            };
            let damp = &s.r * f + &s.p * gw;
            let stiff = &s.p * (f * u) - &s.r * (g * omega.abs());
            c -= &s.f * damp.transpose() * u;
            k -= &s.f * stiff.transpose() * u;
        }
        debug_assert_eq!(c.nrows(), n);
        (c, k)
    }

    /// The quadratic eigenproblem (M + Ma) p^2 + C p + K = 0 as a first-order matrix.
    pub fn quadratic_state(
        &self,
        c: &DMatrix<f64>,
        k: &DMatrix<f64>,
    ) -> Result<DMatrix<f64>, String> {
        let n = self.size();
        let minv = self
            .mass
            .clone()
            .try_inverse()
            .ok_or("the mass matrix (with apparent mass) is singular")?;
        let mut x = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            x[(i, n + i)] = 1.0;
        }
        x.view_mut((n, 0), (n, n)).copy_from(&(-&minv * k));
        x.view_mut((n, n), (n, n)).copy_from(&(-&minv * c));
        Ok(x)
    }

    /// The static divergence speed: the lowest U with K - U^2 F P singular (the steady
    /// circulatory stiffness, which no wake model changes at k = 0). None if no real
    /// positive U exists or the structure is not restrained (K singular).
    pub fn divergence_speed(&self) -> Option<f64> {
        let kinv = self.structure.stiffness.clone().try_inverse()?;
        if kinv.iter().any(|v| !v.is_finite()) {
            return None;
        }
        // K v = U^2 FP v  <=>  K^-1 FP v = (1/U^2) v.
        let mu = eigenvalues(&(kinv * &self.fp)).ok()?;
        let scale = mu.iter().map(|z| z.norm()).fold(0.0, f64::max);
        mu.iter()
            .filter(|z| z.re > 1e-9 * scale && z.im.abs() <= 1e-9 * scale.max(z.re))
            .map(|z| 1.0 / z.re.sqrt())
            .min_by(|a, b| a.total_cmp(b))
    }
}

/// Eigenvalues and right eigenvectors of a real square matrix (faer's dense solver).
pub fn eigen(x: &DMatrix<f64>) -> Result<(Vec<Complex64>, Vec<DVector<Complex64>>), String> {
    let n = x.nrows();
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| x[(i, j)]);
    let e = m
        .eigen()
        .map_err(|e| format!("the eigenvalue solver did not converge: {e:?}"))?;
    let s = e.S().column_vector();
    let u = e.U();
    let values = (0..n).map(|i| Complex64::new(s[i].re, s[i].im)).collect();
    let vectors = (0..n)
        .map(|j| DVector::from_fn(n, |i, _| Complex64::new(u[(i, j)].re, u[(i, j)].im)))
        .collect();
    Ok((values, vectors))
}

/// Eigenvalues only.
pub fn eigenvalues(x: &DMatrix<f64>) -> Result<Vec<Complex64>, String> {
    let n = x.nrows();
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| x[(i, j)]);
    let v = m
        .eigenvalues()
        .map_err(|e| format!("the eigenvalue solver did not converge: {e:?}"))?;
    Ok(v.into_iter().map(|z| Complex64::new(z.re, z.im)).collect())
}
