//! Exact response bounds over the interval process in O(N): the covariance recursion of
//! `bounds.md` section 4, for the held inputs of co-simulation (section 4.1).
//!
//! The force on channel b is F_b = Fm_b + Fr_b u_b with the unit process u. Its history on
//! the communication grid t_0, t_1, … lies in the ellipsoid uᵀ P⁻¹ u ≤ 1 with
//! P[(b,n),(c,m)] = exp(−|t_n − t_m|/ℓ) R_c[b,c]. Any output y = gᵀ d_k is affine in u, and
//! its exact bounds over the ellipsoid are y_mid ± sqrt(gᵀ Σ_dd g), where Σ is the second
//! moment the response would have if u were the Gaussian AR(1) process with that
//! covariance (no random numbers are drawn: Σ is propagated deterministically):
//!
//! - at each communication point after the first, u_new = a u_old + sqrt(1 − a²) L_c w with
//!   a = exp(−Δ/ℓ): the cross-moment S = E[z uᵀ] scales by a; E[u uᵀ] stays R_c;
//! - over the sub-steps of a communication step u is held, and each Newmark sub-step
//!   z' = A z + B τ', τ' = G D u propagates Σ exactly.
//!
//! What the runs use: a whole communication step at once, z_m = A^m z + L_m G D u over the
//! m held sub-steps ([`Lift`], [`Covariance::lifted_step`], for m = 1 too), whose arithmetic
//! is `crate::kernel`'s: 14 202 multiply-adds for the boom (z of 18 entries, six
//! channels), vectorised. The u-block of Σ stays R_c and is never propagated. The sub-step
//! form ([`Covariance::substep`]: z = (d, v, a) in three N-blocks, the Newmark step
//! δ = d' − d = Σ_c Ad_c z_c + W u, z'_b = e_b δ + Σ_c f_bc z_c with scalar e, f) is the
//! independent reference the tests hold the lifted step against.

use crate::kernel;
use crate::newmark::Newmark;
use crate::{Mat, Vector};

/// Writes block `a` (N rows) of a 3N-row column-major matrix with C columns, stored with
/// `kernel::padded``(3N)` rows per column.
fn flatten_into<const N: usize, const C: usize>(block: &Mat<N, C>, a: usize, out: &mut [f64]) {
    let stride = kernel::padded(3 * N);
    for k in 0..C {
        for i in 0..N {
            out[k * stride + a * N + i] = block[(i, k)];
        }
    }
}

/// Second moments of the augmented state (z, u) for one ellipsoid, z = (d, v, a) of 3N
/// entries.
#[derive(Debug, Clone)]
pub struct Covariance<const N: usize, const C: usize> {
    /// P = E[z zᵀ]: 3N × 3N, column-major with [`Self::STRIDE`] rows per column (the rows
    /// beyond 3N zero), exactly symmetric.
    p: Vec<f64>,
    /// S = E[z uᵀ]: 3N × C, stored like P.
    s: Vec<f64>,
    /// R_c = E[u uᵀ] (constant).
    r: Mat<C, C>,
    /// The lifted step's scratch, 3N × (3N + C), and its W, W R (3N × C each).
    scratch: Vec<f64>,
    w: Vec<f64>,
    w_r: Vec<f64>,
}

impl<const N: usize, const C: usize> Covariance<N, C> {
    /// Rows of z.
    const Z: usize = 3 * N;
    /// Stored rows per column.
    const STRIDE: usize = kernel::padded(3 * N);

    /// Zero moments with the correlation `r`.
    fn zero(r: Mat<C, C>) -> Self {
        const {
            assert!(
                N >= 1 && N <= 7,
                "the kernel serves 1 to 7 degrees of freedom"
            )
        };
        let (z, stride) = (Self::Z, Self::STRIDE);
        Covariance {
            p: vec![0.0; stride * z],
            s: vec![0.0; stride * C],
            r,
            scratch: vec![0.0; stride * (z + C)],
            w: vec![0.0; stride * C],
            w_r: vec![0.0; stride * C],
        }
    }

    /// The moments at the start: d = v = 0 exactly, the initial acceleration
    /// a_0 = M⁻¹ G (Fm + D u_0) depends on u_0 through `accel_per_u` = M⁻¹ G D.
    pub fn start(r: Mat<C, C>, accel_per_u: &Mat<N, C>) -> Self {
        let zero = Mat::<N, N>::zeros();
        let mut p = [[zero; 3]; 3];
        p[2][2] = accel_per_u * r * accel_per_u.transpose();
        let zc = Mat::<N, C>::zeros();
        Covariance::from_blocks(p, [zc, zc, accel_per_u * r], r)
    }

    /// The moments from their blocks: P[a][b] = E[z_a z_bᵀ] (symmetric as a whole),
    /// S[a] = E[z_a uᵀ], R = E[u uᵀ] (e.g. a periodic steady state).
    pub fn from_blocks(p: [[Mat<N, N>; 3]; 3], s: [Mat<N, C>; 3], r: Mat<C, C>) -> Self {
        let mut cov = Covariance::zero(r);
        cov.set_blocks(&p, &s);
        cov
    }

    /// P and S in 3 × 3 and 3 blocks of N rows.
    pub fn to_blocks(&self) -> ([[Mat<N, N>; 3]; 3], [Mat<N, C>; 3]) {
        let z = Self::STRIDE;
        let p = std::array::from_fn(|a| {
            std::array::from_fn(|b| {
                Mat::<N, N>::from_fn(|i, j| self.p[(b * N + j) * z + a * N + i])
            })
        });
        let s = std::array::from_fn(|a| Mat::<N, C>::from_fn(|i, k| self.s[k * z + a * N + i]));
        (p, s)
    }

    /// Sets P and S from their blocks.
    fn set_blocks(&mut self, p: &[[Mat<N, N>; 3]; 3], s: &[Mat<N, C>; 3]) {
        let z = Self::STRIDE;
        for a in 0..3 {
            for b in 0..3 {
                for j in 0..N {
                    for i in 0..N {
                        self.p[(b * N + j) * z + a * N + i] = p[a][b][(i, j)];
                    }
                }
            }
            flatten_into(&s[a], a, &mut self.s);
        }
    }

    /// Advances the process to the next communication point: u_new = a u_old + noise.
    pub fn advance_process(&mut self, a: f64) {
        for s in &mut self.s {
            *s *= a;
        }
    }

    /// One Newmark sub-step with u held; `w` = K̂⁻¹ G D and `w_r` = w R_c for this step: the
    /// reference form of the recursion (the runs take [`Covariance::lifted_step`]).
    ///
    /// With δ = Σ_c Ad_c z_c + W u: X_b = Cov(δ, z_b), Y = Cov(δ, u), Rr = Cov(δ, δ) take
    /// 19 N×N products; the new blocks are then scalar combinations (f has the pattern
    /// [[1,0,0],[0,·,·],[0,·,·]] of the δ form), done in one pass over the entries.
    #[allow(clippy::needless_range_loop)] // block indices a, b read as in the formulas
    pub fn substep(&mut self, nm: &Newmark<N>, w: &Mat<N, C>, w_r: &Mat<N, C>) {
        let (p, s) = self.to_blocks();
        let (ad, ad_t) = (&nm.ad, &nm.ad_t);
        let mut x = [Mat::<N, N>::zeros(); 3];
        for (b, xb) in x.iter_mut().enumerate() {
            // every block is stored (the lower ones as exact transposes of the upper ones)
            for c in 0..3 {
                xb.gemm(1.0, &ad[c], &p[c][b], 1.0);
            }
            xb.gemm(1.0, w, &s[b].transpose(), 1.0);
        }
        let mut y = *w_r;
        for c in 0..3 {
            y.gemm(1.0, &ad[c], &s[c], 1.0);
        }
        let mut rr = Mat::<N, N>::zeros();
        for c in 0..3 {
            rr.gemm(1.0, &x[c], &ad_t[c], 1.0);
        }
        rr.gemm(1.0, &y, &w.transpose(), 1.0);

        let e = nm.e;
        let [_, [_, al, be], [_, ga, et]] = nm.f;
        assert!(nm.f[0] == [1.0, 0.0, 0.0] && nm.f[1][0] == 0.0 && nm.f[2][0] == 0.0);
        let mut next = [[Mat::<N, N>::zeros(); 3]; 3];
        for i in 0..N {
            for j in 0..N {
                let (p00, p01, p02) = (p[0][0][(i, j)], p[0][1][(i, j)], p[0][2][(i, j)]);
                let (p11, p12, p22) = (p[1][1][(i, j)], p[1][2][(i, j)], p[2][2][(i, j)]);
                let p21 = p[1][2][(j, i)];
                let r = rr[(i, j)];
                // (F X)_b at (i, j) and at (j, i)
                let fx = |m: (usize, usize)| {
                    let (x1, x2) = (x[1][m], x[2][m]);
                    [x[0][m], al * x1 + be * x2, ga * x1 + et * x2]
                };
                let (fij, fji) = (fx((i, j)), fx((j, i)));
                let fpf = [
                    [p00, al * p01 + be * p02, ga * p01 + et * p02],
                    [
                        0.0,
                        al * al * p11 + al * be * (p12 + p21) + be * be * p22,
                        al * ga * p11 + al * et * p12 + be * ga * p21 + be * et * p22,
                    ],
                    [
                        0.0,
                        0.0,
                        ga * ga * p11 + ga * et * (p12 + p21) + et * et * p22,
                    ],
                ];
                for a in 0..3 {
                    for b in a..3 {
                        next[a][b][(i, j)] =
                            e[a] * e[b] * r + e[a] * fij[b] + e[b] * fji[a] + fpf[a][b];
                    }
                }
            }
        }
        for a in 0..3 {
            // keep the diagonal blocks exactly symmetric: the formula assumes it, and a
            // rounding asymmetry would otherwise grow from step to step
            let d = next[a][a];
            next[a][a] = (d + d.transpose()) * 0.5;
            for b in 0..a {
                next[a][b] = next[b][a].transpose();
            }
        }
        let mut s_next = [Mat::<N, C>::zeros(); 3];
        for i in 0..N {
            for k in 0..C {
                let (yy, s1, s2) = (y[(i, k)], s[1][(i, k)], s[2][(i, k)]);
                s_next[0][(i, k)] = yy + s[0][(i, k)];
                s_next[1][(i, k)] = e[1] * yy + al * s1 + be * s2;
                s_next[2][(i, k)] = e[2] * yy + ga * s1 + et * s2;
            }
        }
        self.set_blocks(&next, &s_next);
    }

    /// A whole communication step of `m` sub-steps at once with u held (see [`Lift`]):
    /// z_m = A^m z + W_m u with W_m = L_m F, F = G D the generalised force per unit
    /// process (N × C: the force map times the radii), so that
    /// P' = A^m P A^mᵀ + A^m S W_mᵀ + W_m Sᵀ A^mᵀ + W_m R W_mᵀ and S' = A^m S + W_m R.
    /// Equal to `m` calls of [`Covariance::substep`] up to rounding; the arithmetic is
    /// `crate::kernel`'s (14 202 multiply-adds for the boom).
    pub fn lifted_step(&mut self, lift: &Lift<N>, force_per_u: &Mat<N, C>) {
        let f_r = force_per_u * self.r;
        let load = kernel::Load {
            l: &lift.l,
            f: force_per_u.as_slice(),
            f_r: f_r.as_slice(),
        };
        self.kernel_step(&lift.a, Some(load));
    }

    /// Σ ↦ T Σ Tᵀ for the augmented map T = [[A, W], [0, α I]]: P' = A P Aᵀ + A S Wᵀ +
    /// W Sᵀ Aᵀ + W R Wᵀ, S' = α (A S + W R), R' = α² R (R here any symmetric second moment
    /// of u, not only a correlation). `w(i, k)` is entry (i, k) of W (3N × C).
    pub fn transform(&mut self, a: &KernelMatrix, w: impl Fn(usize, usize) -> f64, alpha: f64) {
        assert_eq!(a.rows, Self::Z, "the map's size is the moments' (3N)");
        let r = self.r;
        for k in 0..C {
            for i in 0..Self::Z {
                let at = k * Self::STRIDE + i;
                self.w[at] = w(i, k);
                self.w_r[at] = 0.0;
            }
        }
        // W R, column by column, in the kernel's storage
        for k in 0..C {
            for c in 0..C {
                for i in 0..Self::Z {
                    self.w_r[k * Self::STRIDE + i] += self.w[c * Self::STRIDE + i] * r[(c, k)];
                }
            }
        }
        self.kernel_step(a, None);
        self.advance_process(alpha);
        self.r *= alpha * alpha;
    }

    /// The kernel's step with A (`a`) and W from `load` or already in the work space.
    fn kernel_step(&mut self, a: &KernelMatrix, load: Option<kernel::Load>) {
        let op = kernel::LiftedOperands {
            a: &a.a,
            a_t: &a.a_t,
            load,
        };
        let m = kernel::Moments {
            p: &mut self.p,
            s: &mut self.s,
            w: &mut self.w,
            w_r: &mut self.w_r,
            scratch: &mut self.scratch,
        };
        match Self::Z {
            3 => kernel::lifted_step::<3, 4>(&op, m),
            6 => kernel::lifted_step::<6, 8>(&op, m),
            9 => kernel::lifted_step::<9, 12>(&op, m),
            12 => kernel::lifted_step::<12, 12>(&op, m),
            15 => kernel::lifted_step::<15, 16>(&op, m),
            18 => kernel::lifted_step::<18, 20>(&op, m),
            21 => kernel::lifted_step::<21, 24>(&op, m),
            _ => unreachable!("N is checked when the moments are built"),
        }
    }

    /// Adds another set of moments (P, S and R each).
    pub fn add(&mut self, other: &Self) {
        for (x, y) in self.p.iter_mut().zip(&other.p) {
            *x += y;
        }
        for (x, y) in self.s.iter_mut().zip(&other.s) {
            *x += y;
        }
        self.r += other.r;
    }

    /// The Frobenius norm of the whole second moment [[P, S], [Sᵀ, R]].
    pub fn norm(&self) -> f64 {
        let squares = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>();
        (squares(&self.p) + 2.0 * squares(&self.s) + self.r.norm_squared()).sqrt()
    }

    /// gᵀ E[d dᵀ] g: the squared half-width of the output gᵀ d.
    pub fn displacement_variance(&self, g: &Vector<N>) -> f64 {
        let z = Self::STRIDE;
        let mut q = 0.0;
        for j in 0..N {
            let column: f64 = (0..N).map(|i| g[i] * self.p[j * z + i]).sum();
            q += column * g[j];
        }
        q.max(0.0)
    }

    /// Squared half-width of displacement component i.
    pub fn component_variance(&self, i: usize) -> f64 {
        self.p[i * Self::STRIDE + i].max(0.0)
    }

    /// The channel correlation R_c this ellipsoid was built with.
    pub fn correlation(&self) -> &Mat<C, C> {
        &self.r
    }
}

/// The map of `m` Newmark sub-steps with a held load, in 3×3 blocks of N×N:
/// z_m = A^m z_0 + L_m τ, L_m = Σ_{i<m} A^i B (A_bc = e_b Ad_c + f_bc I, B_b = e_b K̂⁻¹).
/// Built once per (sub-step, m); the bound of a communication step then costs one lifted
/// update instead of m sub-step updates.
#[derive(Debug, Clone)]
pub struct Lift<const N: usize> {
    /// Sub-steps per communication step.
    pub m: usize,
    /// Sub-step size (s).
    pub h: f64,
    /// A^m.
    pub am: [[Mat<N, N>; 3]; 3],
    /// Transposed blocks: am_t[b][d] = am[b][d]ᵀ.
    pub am_t: [[Mat<N, N>; 3]; 3],
    /// L_m (block rows).
    pub lm: [Mat<N, N>; 3],
    /// A^m in the kernel's storage.
    pub(crate) a: KernelMatrix,
    /// L_m (3N × N) stored like A^m's columns.
    pub(crate) l: Vec<f64>,
}

/// A 3N × 3N matrix as the bound kernel reads it: column-major with
/// `kernel::padded``(3N)` rows per column (the rows beyond 3N zero), and its transpose.
#[derive(Debug, Clone)]
pub struct KernelMatrix {
    rows: usize,
    a: Vec<f64>,
    a_t: Vec<f64>,
}

impl KernelMatrix {
    /// The matrix of `z` rows and columns with entries `entry(i, j)`.
    pub fn new(z: usize, entry: impl Fn(usize, usize) -> f64) -> KernelMatrix {
        KernelMatrix {
            rows: z,
            a: kernel::stored(z, z, &entry),
            a_t: kernel::stored(z, z, |i, j| entry(j, i)),
        }
    }
}

#[allow(clippy::needless_range_loop)] // block indices read as in the formulas
fn block_mul<const N: usize>(
    x: &[[Mat<N, N>; 3]; 3],
    y: &[[Mat<N, N>; 3]; 3],
) -> [[Mat<N, N>; 3]; 3] {
    let mut z = [[Mat::<N, N>::zeros(); 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            for c in 0..3 {
                z[a][b].gemm(1.0, &x[a][c], &y[c][b], 1.0);
            }
        }
    }
    z
}

impl<const N: usize> Lift<N> {
    /// The lifted map of `m` ≥ 1 sub-steps of `nm`.
    pub fn new(nm: &Newmark<N>, m: usize) -> Lift<N> {
        let eye = Mat::<N, N>::identity();
        let a: [[Mat<N, N>; 3]; 3] =
            std::array::from_fn(|b| std::array::from_fn(|c| nm.ad[c] * nm.e[b] + eye * nm.f[b][c]));
        let bm: [Mat<N, N>; 3] = std::array::from_fn(|b| nm.khat_inv * nm.e[b]);
        let mut am = a;
        let mut term = bm;
        let mut lm = bm;
        for _ in 1..m {
            term = std::array::from_fn(|r| {
                (0..3)
                    .map(|c| a[r][c] * term[c])
                    .fold(Mat::<N, N>::zeros(), |acc, x| acc + x)
            });
            for r in 0..3 {
                lm[r] += term[r];
            }
            am = block_mul(&a, &am);
        }
        let am_t = std::array::from_fn(|b| std::array::from_fn(|d| am[b][d].transpose()));
        let z = 3 * N;
        let a = KernelMatrix::new(z, |i, j| am[i / N][j / N][(i % N, j % N)]);
        let l = kernel::stored(z, N, |i, j| lm[i / N][(i % N, j)]);
        Lift {
            m,
            h: nm.h,
            am,
            am_t,
            lm,
            a,
            l,
        }
    }
}

/// The uniform correlation matrix (1 on the diagonal, ρ elsewhere).
pub fn uniform_correlation<const C: usize>(rho: f64) -> Mat<C, C> {
    Mat::<C, C>::from_fn(|i, j| if i == j { 1.0 } else { rho })
}

#[cfg(test)]
mod tests {
    //! The recursion against the direct O(N²) ellipsoid form (bounds.md section 3) on the
    //! boom: same Newmark integrator, but the sensitivity g_k of every output to every u
    //! component is built column by column from deterministic runs, and the bound is
    //! sqrt(gᵀ P g) with P assembled explicitly.
    use super::*;
    use crate::kinematics::Chain;
    use crate::newmark::Motion;
    use crate::params::BoomParams;
    use crate::structure::Structure;
    use crate::DOF;
    use rand::{Rng, SeedableRng};

    const B: usize = 6;

    /// A small case: boom with a coarse internal step, a few communication steps.
    struct Case {
        nm: Newmark<DOF>,
        minv: Mat<DOF, DOF>,
        /// per communication step: G (DOF×B) and radius D
        g: Vec<Mat<DOF, B>>,
        rad: Vec<[f64; B]>,
        dt: Vec<f64>,
        sub: usize,
        ell: f64,
        rho: f64,
        tip: Vector<DOF>,
    }

    impl Case {
        fn new(steps: usize, sub: usize, rho: f64, vary: bool) -> Case {
            Case::of(&BoomParams::defaults(), steps, sub, rho, vary)
        }

        fn of(p: &BoomParams, steps: usize, sub: usize, rho: f64, vary: bool) -> Case {
            let chain = Chain::new(&p.length, &p.pose);
            let st = Structure::new(p, &chain).unwrap();
            let dt0 = 0.3;
            let h = dt0 / sub as f64;
            let nm = Newmark::new(&st.mass, &st.damping, &st.stiffness, h, 0.25, 0.5).unwrap();
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
            let mut g = vec![];
            let mut rad = vec![];
            let mut dirs = [[0.0, 1.0]; B];
            for n in 0..steps {
                if vary || n == 0 {
                    for d in &mut dirs {
                        let ang: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
                        *d = [ang.cos(), ang.sin()];
                    }
                }
                g.push(chain.force_map(&dirs));
                let scale = if vary {
                    1.0 + 0.5 * (n as f64).sin()
                } else {
                    1.0
                };
                rad.push(std::array::from_fn(|b| scale * 1000.0 * (1.0 + b as f64)));
            }
            Case {
                nm,
                minv: st.mass.try_inverse().unwrap(),
                g,
                rad,
                dt: vec![dt0; steps],
                sub,
                ell: 0.8,
                rho,
                tip: chain.tip_vertical_gradient(),
            }
        }

        fn wd(&self, n: usize) -> Mat<DOF, B> {
            self.nm.khat_inv
                * self.g[n]
                * Mat::<B, B>::from_diagonal(&Vector::<B>::from(self.rad[n]))
        }

        /// Deterministic response d at the end of every communication step to the
        /// unit-process history u[n][b] (the deviation part only: Fm = 0).
        fn respond(&self, u: &[[f64; B]]) -> Vec<Vector<DOF>> {
            let mut z = Motion::<DOF>::rest();
            let force = |n: usize| {
                let f = Vector::<B>::from_fn(|b, _| self.rad[n][b] * u[n][b]);
                self.g[n] * f
            };
            z.a = self.minv * force(0);
            let mut out = vec![];
            for n in 0..self.g.len() {
                let tau = force(n);
                for _ in 0..self.sub {
                    z = self.nm.step(&z, &tau);
                }
                out.push(z.d);
            }
            out
        }

        fn recursion_joint(&self) -> Vec<Covariance<DOF, B>> {
            let r = uniform_correlation::<B>(self.rho);
            let d0 = Mat::<B, B>::from_diagonal(&Vector::<B>::from(self.rad[0]));
            let mut cov = Covariance::<DOF, B>::start(r, &(self.minv * self.g[0] * d0));
            let mut out = vec![];
            for n in 0..self.g.len() {
                if n > 0 {
                    cov.advance_process((-self.dt[n - 1] / self.ell).exp());
                }
                let w = self.wd(n);
                let wr = w * r;
                for _ in 0..self.sub {
                    cov.substep(&self.nm, &w, &wr);
                }
                out.push(cov.clone());
            }
            out
        }

        fn recursion_channel(&self, b: usize) -> Vec<Covariance<DOF, 1>> {
            let r = Mat::<1, 1>::new(1.0);
            let col = |m: Mat<DOF, B>| Mat::<DOF, 1>::from_column_slice(m.column(b).as_slice());
            let a0 = col(self.minv * self.g[0]) * self.rad[0][b];
            let mut cov = Covariance::<DOF, 1>::start(r, &a0);
            let mut out = vec![];
            for n in 0..self.g.len() {
                if n > 0 {
                    cov.advance_process((-self.dt[n - 1] / self.ell).exp());
                }
                let w = col(self.wd(n));
                for _ in 0..self.sub {
                    cov.substep(&self.nm, &w, &w);
                }
                out.push(cov.clone());
            }
            out
        }

        /// Time correlation on the communication grid.
        fn rho_t(&self, n: usize, m: usize) -> f64 {
            let t = |k: usize| self.dt[..k].iter().sum::<f64>();
            (-(t(n) - t(m)).abs() / self.ell).exp()
        }

        /// Sensitivities: sens[k][(n, b)] = ∂d_k/∂u_{n,b} (DOF vector).
        fn sensitivities(&self) -> Vec<Vec<Vector<DOF>>> {
            let steps = self.g.len();
            let mut sens = vec![vec![Vector::<DOF>::zeros(); steps * B]; steps];
            for n in 0..steps {
                for b in 0..B {
                    let mut u = vec![[0.0; B]; steps];
                    u[n][b] = 1.0;
                    for (k, d) in self.respond(&u).into_iter().enumerate() {
                        sens[k][n * B + b] = d;
                    }
                }
            }
            sens
        }

        /// Direct joint bound of gᵀ d_k: sqrt(sᵀ P s), s_(n,b) = gᵀ ∂d_k/∂u_(n,b).
        fn direct_joint(&self, sens: &[Vector<DOF>], g: &Vector<DOF>) -> f64 {
            let steps = self.g.len();
            let s: Vec<f64> = sens.iter().map(|x| g.dot(x)).collect();
            let mut q = 0.0;
            for n in 0..steps {
                for m in 0..steps {
                    for b in 0..B {
                        for c in 0..B {
                            let r = if b == c { 1.0 } else { self.rho };
                            q += s[n * B + b] * self.rho_t(n, m) * r * s[m * B + c];
                        }
                    }
                }
            }
            q.sqrt()
        }

        /// Direct independent bound: Σ_b sqrt over channel b's own ellipsoid.
        fn direct_independent(&self, sens: &[Vector<DOF>], g: &Vector<DOF>) -> f64 {
            let steps = self.g.len();
            let s: Vec<f64> = sens.iter().map(|x| g.dot(x)).collect();
            (0..B)
                .map(|b| {
                    let mut q = 0.0;
                    for n in 0..steps {
                        for m in 0..steps {
                            q += s[n * B + b] * self.rho_t(n, m) * s[m * B + b];
                        }
                    }
                    q.sqrt()
                })
                .sum()
        }
    }

    fn outputs(case: &Case) -> Vec<Vector<DOF>> {
        let mut gs: Vec<Vector<DOF>> = (0..DOF)
            .map(|i| Vector::<DOF>::from_fn(|j, _| (i == j) as u8 as f64))
            .collect();
        gs.push(case.tip);
        gs
    }

    fn assert_rel(a: f64, b: f64, what: &str) {
        let scale = a.abs().max(b.abs());
        assert!(
            (a - b).abs() <= 1e-9 * scale + 1e-300,
            "{what}: recursion {a:e} vs direct {b:e}"
        );
    }

    fn check_joint(case: &Case) {
        let rec = case.recursion_joint();
        let sens = case.sensitivities();
        for (k, cov) in rec.iter().enumerate() {
            for (o, g) in outputs(case).iter().enumerate() {
                let direct = case.direct_joint(&sens[k], g);
                assert_rel(
                    cov.displacement_variance(g).sqrt(),
                    direct,
                    &format!("step {k}, output {o}"),
                );
            }
        }
    }

    /// The lifted step and the general transform against the congruence written out with
    /// dense dynamic matrices, for every size the kernel serves (1 to 7 degrees of freedom)
    /// and one or six channels.
    fn kernel_matches_dense<const N: usize, const C: usize>(seed: u64) {
        use nalgebra::DMatrix;
        let z = 3 * N;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut random =
            |r: usize, c: usize| DMatrix::<f64>::from_fn(r, c, |_, _| rng.gen_range(-1.0..1.0));
        let spd = |x: DMatrix<f64>, shift: f64| {
            &x * x.transpose() + DMatrix::<f64>::identity(N, N) * shift
        };
        let fixed = |x: &DMatrix<f64>| Mat::<N, N>::from_fn(|i, j| x[(i, j)]);
        let (m, k, c) = (
            spd(random(N, N), 1.0),
            spd(random(N, N), 50.0),
            spd(random(N, N), 0.1),
        );
        let nm = Newmark::new(&fixed(&m), &fixed(&c), &fixed(&k), 0.01, 0.25, 0.5).unwrap();
        let lift = Lift::new(&nm, 3);
        let root = random(z + C, z + C);
        let sigma = &root * root.transpose();
        let p = DMatrix::from_fn(z, z, |i, j| sigma[(i, j)]);
        let s = DMatrix::from_fn(z, C, |i, j| sigma[(i, z + j)]);
        let r = Mat::<C, C>::from_fn(|i, j| sigma[(z + i, z + j)]);
        let rd = DMatrix::from_fn(C, C, |i, j| r[(i, j)]);
        let start = Covariance::<N, C>::from_blocks(
            std::array::from_fn(|a| {
                std::array::from_fn(|b| Mat::from_fn(|i, j| p[(a * N + i, b * N + j)]))
            }),
            std::array::from_fn(|a| Mat::from_fn(|i, j| s[(a * N + i, j)])),
            r,
        );
        let assert_near =
            |cov: &Covariance<N, C>, p2: &DMatrix<f64>, s2: &DMatrix<f64>, what: &str| {
                let (pb, sb) = cov.to_blocks();
                let scale = p2.amax().max(s2.amax());
                // the storage: P exactly symmetric, the padding rows of P and S zero
                let stride = Covariance::<N, C>::STRIDE;
                for j in 0..z {
                    for i in 0..stride {
                        let got = cov.p[j * stride + i];
                        if i < z {
                            assert_eq!(got, cov.p[i * stride + j], "{what}: P[{i},{j}] asymmetric");
                        } else {
                            assert_eq!(got, 0.0, "{what}: P's padding row {i}, column {j}");
                        }
                    }
                }
                for j in 0..C {
                    for i in z..stride {
                        assert_eq!(cov.s[j * stride + i], 0.0, "{what}: S's padding row {i}");
                    }
                }
                for i in 0..z {
                    for j in 0..z {
                        let got = pb[i / N][j / N][(i % N, j % N)];
                        assert!(
                            (got - p2[(i, j)]).abs() <= 1e-13 * scale,
                            "{what} N {N} C {C}: P[{i},{j}] {got} vs {}",
                            p2[(i, j)]
                        );
                    }
                    for j in 0..C {
                        let got = sb[i / N][(i % N, j)];
                        assert!(
                            (got - s2[(i, j)]).abs() <= 1e-13 * scale,
                            "{what} N {N} C {C}: S[{i},{j}]"
                        );
                    }
                }
            };
        // the lifted step: A = A^m, W = L_m F
        let a = DMatrix::from_fn(z, z, |i, j| lift.am[i / N][j / N][(i % N, j % N)]);
        let l = DMatrix::from_fn(z, N, |i, j| lift.lm[i / N][(i % N, j)]);
        let f = random(N, C);
        let w = &l * &f;
        let dense_p = |a: &DMatrix<f64>, w: &DMatrix<f64>| {
            a * &p * a.transpose()
                + a * &s * w.transpose()
                + w * s.transpose() * a.transpose()
                + w * &rd * w.transpose()
        };
        let mut cov = start.clone();
        cov.lifted_step(&lift, &Mat::<N, C>::from_fn(|i, j| f[(i, j)]));
        assert_near(&cov, &dense_p(&a, &w), &(&a * &s + &w * &rd), "lifted step");
        // the general transform: any A, W and α
        let (a, w, alpha) = (random(z, z), random(z, C), 0.7);
        let mut cov = start;
        cov.transform(
            &KernelMatrix::new(z, |i, j| a[(i, j)]),
            |i, j| w[(i, j)],
            alpha,
        );
        assert_near(
            &cov,
            &dense_p(&a, &w),
            &((&a * &s + &w * &rd) * alpha),
            "transform",
        );
        assert!((cov.correlation() - r * (alpha * alpha)).amax() <= 1e-15 * r.amax());
    }

    #[test]
    fn kernel_matches_dense_for_every_size() {
        // every size once, one or six channels in turn, the boom's both
        kernel_matches_dense::<1, 1>(1);
        kernel_matches_dense::<2, 6>(2);
        kernel_matches_dense::<3, 1>(3);
        kernel_matches_dense::<4, 6>(4);
        kernel_matches_dense::<5, 1>(5);
        kernel_matches_dense::<6, 6>(6);
        kernel_matches_dense::<6, 1>(7);
        kernel_matches_dense::<7, 6>(8);
    }

    #[test]
    fn lifted_step_equals_its_substeps() {
        let case = Case::new(10, 7, 0.4, true);
        let r = uniform_correlation::<B>(case.rho);
        let d0 = Mat::<B, B>::from_diagonal(&Vector::<B>::from(case.rad[0]));
        let start = Covariance::<DOF, B>::start(r, &(case.minv * case.g[0] * d0));
        let (mut sub, mut lifted) = (start.clone(), start);
        let lift = Lift::new(&case.nm, case.sub);
        for n in 0..case.g.len() {
            if n > 0 {
                let a = (-case.dt[n - 1] / case.ell).exp();
                sub.advance_process(a);
                lifted.advance_process(a);
            }
            let w = case.wd(n);
            let wr = w * r;
            for _ in 0..case.sub {
                sub.substep(&case.nm, &w, &wr);
            }
            let gd = case.g[n] * Mat::<B, B>::from_diagonal(&Vector::<B>::from(case.rad[n]));
            lifted.lifted_step(&lift, &gd);
            for g in outputs(&case) {
                assert_rel(
                    lifted.displacement_variance(&g).sqrt(),
                    sub.displacement_variance(&g).sqrt(),
                    "lifted vs sub-steps",
                );
            }
        }
    }

    #[test]
    fn recursion_equals_direct_form_joint() {
        check_joint(&Case::new(12, 3, 0.0, false));
    }

    #[test]
    fn recursion_equals_direct_form_cross_correlated_time_varying() {
        check_joint(&Case::new(12, 4, 0.6, true));
        check_joint(&Case::new(10, 2, -0.15, true));
    }

    #[test]
    fn recursion_equals_direct_form_with_mass_proportional_damping() {
        use crate::params::{Alpha, DampingModel};
        for alpha in [Alpha::FirstModeRatio(0.02), Alpha::Given(2.0)] {
            let p = BoomParams {
                damping_model: DampingModel::MassProportional(alpha),
                ..BoomParams::defaults()
            };
            check_joint(&Case::of(&p, 12, 3, 0.3, true));
        }
    }

    #[test]
    fn recursion_equals_direct_form_independent() {
        let case = Case::new(12, 3, 0.0, true);
        let per: Vec<Vec<Covariance<DOF, 1>>> = (0..B).map(|b| case.recursion_channel(b)).collect();
        let sens = case.sensitivities();
        for k in 0..case.g.len() {
            for (o, g) in outputs(&case).iter().enumerate() {
                let rec: f64 = per
                    .iter()
                    .map(|c| c[k].displacement_variance(g).sqrt())
                    .sum();
                assert_rel(
                    rec,
                    case.direct_independent(&sens[k], g),
                    &format!("step {k}, output {o}"),
                );
            }
        }
    }

    #[test]
    fn worst_case_force_attains_the_bound() {
        // u* = P s / sqrt(sᵀ P s) for output (tip, step k) reaches exactly the upper bound
        let case = Case::new(10, 3, 0.4, true);
        let steps = case.g.len();
        let sens = case.sensitivities();
        for (k, g) in [
            (4usize, case.tip),
            (9, Vector::<DOF>::from_fn(|j, _| (j == 2) as u8 as f64)),
        ] {
            let s: Vec<f64> = sens[k].iter().map(|x| g.dot(x)).collect();
            let mut ps = vec![0.0; steps * B];
            for n in 0..steps {
                for b in 0..B {
                    for m in 0..steps {
                        for c in 0..B {
                            let r = if b == c { 1.0 } else { case.rho };
                            ps[n * B + b] += case.rho_t(n, m) * r * s[m * B + c];
                        }
                    }
                }
            }
            let bound = case.recursion_joint()[k].displacement_variance(&g).sqrt();
            let norm = s.iter().zip(&ps).map(|(a, b)| a * b).sum::<f64>().sqrt();
            let u: Vec<[f64; B]> = (0..steps)
                .map(|n| std::array::from_fn(|b| ps[n * B + b] / norm))
                .collect();
            let y = g.dot(&case.respond(&u)[k]);
            assert_rel(y, bound, "worst-case response vs bound");
        }
    }

    /// uᵀ P⁻¹ u for the separable exponential kernel: R_c⁻¹-weighted AR(1) innovations.
    fn process_norm(case: &Case, u: &[[f64; B]]) -> f64 {
        let rinv = uniform_correlation::<B>(case.rho).try_inverse().unwrap();
        let v = |x: &[f64; B]| Vector::<B>::from(*x);
        let mut q = (v(&u[0]).transpose() * rinv * v(&u[0]))[(0, 0)];
        for n in 1..u.len() {
            let a = (-case.dt[n - 1] / case.ell).exp();
            let e = v(&u[n]) - v(&u[n - 1]) * a;
            q += (e.transpose() * rinv * e)[(0, 0)] / (1.0 - a * a);
        }
        q
    }

    #[test]
    fn admissible_samples_are_contained() {
        let case = Case::new(15, 3, 0.3, true);
        let rec = case.recursion_joint();
        let lc = uniform_correlation::<B>(case.rho).cholesky().unwrap().l();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            // an AR(1) path scaled onto the ellipsoid's surface (norm exactly 1)
            let mut u = vec![[0.0; B]; case.g.len()];
            let w = |rng: &mut rand_chacha::ChaCha8Rng| {
                lc * Vector::<B>::from_fn(|_, _| rng.gen_range(-1.0..1.0))
            };
            let mut x = w(&mut rng);
            for (n, un) in u.iter_mut().enumerate() {
                if n > 0 {
                    let a = (-case.dt[n - 1] / case.ell).exp();
                    x = x * a + w(&mut rng) * (1.0 - a * a).sqrt();
                }
                *un = x.into();
            }
            let norm = process_norm(&case, &u).sqrt();
            for row in &mut u {
                for x in row.iter_mut() {
                    *x /= norm;
                }
            }
            assert!((process_norm(&case, &u) - 1.0).abs() < 1e-9);
            for (k, d) in case.respond(&u).iter().enumerate() {
                for g in outputs(&case) {
                    let ratio = g.dot(d).abs() / rec[k].displacement_variance(&g).sqrt();
                    assert!(
                        ratio <= 1.0 + 1e-9,
                        "sample outside the bound: ratio {ratio}"
                    );
                    worst = worst.max(ratio);
                }
            }
        }
        assert!(
            worst > 0.3,
            "samples should come near the bound, best ratio {worst}"
        );
    }
}
