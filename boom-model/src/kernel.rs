//! The dense kernel of the bound recursion's lifted step ([`crate::bounds`]), on
//! column-major matrices with Z = 3N rows held as their columns (`[f64; Z]` each).
//!
//! P' = A P Aᵀ + X Wᵀ + W Xᵀ and S' = A S + W R with X = A S + ½ W R: the same second
//! moments as A P Aᵀ + A S Wᵀ + W Sᵀ Aᵀ + W R Wᵀ (R symmetric), in two products —
//! Y = A [P | S], then the upper triangle of P' = [Y_P | X | W] [Aᵀ; Wᵀ; Xᵀ], mirrored — of
//! 14 202 multiply-adds for the boom (Z = 18, six channels; `cargo bench -p boom-model
//! --bench step_cost` counts them). Each product builds two result columns at a time, so
//! that a column of the left factor is read once for both.
//!
//! On x86-64 processors with AVX-512 or AVX2 the same code is compiled for them (eight or
//! four lanes instead of SSE2's two) and chosen at run time. Fused multiply-adds are not
//! used: every entry is accumulated in the same order by separate multiplications and
//! additions on every path, so the results are the same to the bit on every x86-64
//! processor (tested).

/// The rows of a stored column for a matrix of `z` rows: the next multiple of four (the
/// vector width of AVX2), the rows beyond `z` zero.
pub(crate) const fn padded(z: usize) -> usize {
    z.div_ceil(4) * 4
}

/// A `rows` × `cols` matrix with entries `entry(i, j)` in the kernel's storage: column-major,
/// [`padded`]`(rows)` rows per column, the rows beyond `rows` zero.
pub(crate) fn stored(rows: usize, cols: usize, entry: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    let stride = padded(rows);
    let mut out = vec![0.0; stride * cols];
    for j in 0..cols {
        for i in 0..rows {
            out[j * stride + i] = entry(i, j);
        }
    }
    out
}

/// The columns of a column-major matrix stored with ZP rows per column.
pub(crate) fn columns<const ZP: usize>(x: &[f64]) -> &[[f64; ZP]] {
    let (cols, rest) = x.as_chunks::<ZP>();
    debug_assert!(rest.is_empty());
    cols
}

/// The columns of a column-major matrix stored with ZP rows per column, mutable.
pub(crate) fn columns_mut<const ZP: usize>(x: &mut [f64]) -> &mut [[f64; ZP]] {
    let (cols, rest) = x.as_chunks_mut::<ZP>();
    debug_assert!(rest.is_empty());
    cols
}

/// The operands of one lifted step: A^m and its transpose (Z × Z), stored with [`padded`]
/// rows per column, and where W comes from.
pub(crate) struct LiftedOperands<'a> {
    /// A^m.
    pub a: &'a [f64],
    /// Its transpose.
    pub a_t: &'a [f64],
    /// W = L_m F and W R = L_m (F R) from these; `None`: W and W R are already in the
    /// moments' work space.
    pub load: Option<Load<'a>>,
}

/// L_m (Z × N, stored like A^m), F = G D and F R (N × C, column-major).
pub(crate) struct Load<'a> {
    /// L_m.
    pub l: &'a [f64],
    /// F = G D.
    pub f: &'a [f64],
    /// F R.
    pub f_r: &'a [f64],
}

/// The moments the step updates in place, stored like A^m: P (Z × Z, symmetric), S
/// (Z × C); and its work space: W = L_m F, W R (Z × C each) and a scratch of Z × (Z + C).
pub(crate) struct Moments<'a> {
    /// P, updated in place.
    pub p: &'a mut [f64],
    /// S, updated in place.
    pub s: &'a mut [f64],
    /// W (written here from a [`Load`], or given).
    pub w: &'a mut [f64],
    /// W R (likewise).
    pub w_r: &'a mut [f64],
    /// The products' work space.
    pub scratch: &'a mut [f64],
}

/// y[0] += x b[0], y[1] += x b[1] over the first R rows of x: two result columns from one
/// left column.
#[inline(always)]
fn accumulate_pair<const R: usize>(y: &mut [[f64; R]; 2], x: &[f64], b: [f64; 2]) {
    let x: &[f64; R] = x.first_chunk().expect("a column has at least R rows");
    for i in 0..R {
        y[0][i] += x[i] * b[0];
        y[1][i] += x[i] * b[1];
    }
}

/// out[j] = Σ_c left[c] right(j, c) for every column j of `out`, two at a time: the
/// product of `left` (its columns of ZP rows) and a right factor given by its entries.
#[inline(always)]
fn product<const ZP: usize>(
    left: &[[f64; ZP]],
    right: impl Fn(usize, usize) -> f64,
    out: &mut [[f64; ZP]],
) {
    let n = out.len();
    let mut j = 0;
    while j < n {
        // an odd last column is computed as a pair with itself
        let next = (j + 1).min(n - 1);
        let mut y = [[0.0; ZP]; 2];
        for (c, x) in left.iter().enumerate() {
            accumulate_pair(&mut y, x, [right(j, c), right(next, c)]);
        }
        out[j] = y[0];
        out[next] = y[1];
        j += 2;
    }
}

/// The left factor of P' = [AP | X | W] [Aᵀ; Wᵀ; Xᵀ], by its three blocks of columns.
#[derive(Clone, Copy)]
struct Left<'a, const ZP: usize> {
    ap: &'a [[f64; ZP]],
    x: &'a [[f64; ZP]],
    w: &'a [[f64; ZP]],
}

/// Columns j and `next` of P' = [AP | X | W] [Aᵀ; Wᵀ; Xᵀ], their first R rows only (the
/// diagonal and above).
#[inline(always)]
fn upper_pair<const R: usize, const Z: usize, const ZP: usize>(
    left: Left<ZP>,
    a_t: &[[f64; ZP]],
    (j, next): (usize, usize),
    p: &mut [[f64; ZP]],
) {
    let Left { ap, x, w } = left;
    let mut y = [[0.0; R]; 2];
    for c in 0..Z {
        accumulate_pair(&mut y, &ap[c], [a_t[j][c], a_t[next][c]]);
    }
    for k in 0..w.len() {
        accumulate_pair(&mut y, &x[k], [w[k][j], w[k][next]]);
    }
    for k in 0..w.len() {
        accumulate_pair(&mut y, &w[k], [x[k][j], x[k][next]]);
    }
    *p[j].first_chunk_mut::<R>().expect("R ≤ ZP") = y[0];
    *p[next].first_chunk_mut::<R>().expect("R ≤ ZP") = y[1];
}

/// The lifted step itself (see the module documentation), for any instruction set.
#[inline(always)]
fn lifted_step_body<const Z: usize, const ZP: usize>(op: &LiftedOperands, m: Moments) {
    let (a, a_t) = (columns::<ZP>(op.a), columns::<ZP>(op.a_t));
    if let Some(load) = &op.load {
        let l = columns::<ZP>(load.l);
        let n = l.len();
        product(l, |k, c| load.f[k * n + c], columns_mut::<ZP>(m.w));
        product(l, |k, c| load.f_r[k * n + c], columns_mut::<ZP>(m.w_r));
    }
    let (w, w_r) = (columns::<ZP>(m.w), columns::<ZP>(m.w_r));
    let scratch = columns_mut::<ZP>(m.scratch);
    let (ap, x) = scratch.split_at_mut(Z);
    let (p, s) = (columns::<ZP>(m.p), columns::<ZP>(m.s));
    product(&a[..Z], |j, c| p[j][c], ap);
    product(&a[..Z], |j, c| s[j][c], x);
    let s = columns_mut::<ZP>(m.s);
    for k in 0..w.len() {
        for i in 0..ZP {
            s[k][i] = x[k][i] + w_r[k][i];
            x[k][i] += 0.5 * w_r[k][i];
        }
    }
    let left = Left { ap, x, w };
    let p = columns_mut::<ZP>(m.p);
    let mut j = 0;
    while j < Z {
        let pair = (j, (j + 1).min(Z - 1));
        // rows 0..=j+1 are the upper triangle's of the pair, in whole vectors
        match padded(j + 2).min(ZP) {
            4 => upper_pair::<4, Z, ZP>(left, a_t, pair, p),
            8 => upper_pair::<8, Z, ZP>(left, a_t, pair, p),
            12 => upper_pair::<12, Z, ZP>(left, a_t, pair, p),
            16 => upper_pair::<16, Z, ZP>(left, a_t, pair, p),
            20 => upper_pair::<20, Z, ZP>(left, a_t, pair, p),
            _ => upper_pair::<ZP, Z, ZP>(left, a_t, pair, p),
        }
        j += 2;
    }
    // the lower triangle from the upper: P' exactly symmetric, as the recursion assumes (a
    // rounding asymmetry would otherwise grow from step to step)
    for j in 0..Z {
        for i in j + 1..Z {
            p[j][i] = p[i][j];
        }
    }
}

/// [`lifted_step_body`] compiled for AVX-512 (only called where the processor has it).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn lifted_step_avx512<const Z: usize, const ZP: usize>(op: &LiftedOperands, m: Moments) {
    lifted_step_body::<Z, ZP>(op, m)
}

/// [`lifted_step_body`] compiled for AVX2 (only called where the processor has it).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lifted_step_avx2<const Z: usize, const ZP: usize>(op: &LiftedOperands, m: Moments) {
    lifted_step_body::<Z, ZP>(op, m)
}

/// One lifted step of the moments with Z rows (stored with ZP = [`padded`]`(Z)`), on the
/// widest vector unit the processor has.
pub(crate) fn lifted_step<const Z: usize, const ZP: usize>(op: &LiftedOperands, m: Moments) {
    debug_assert_eq!(ZP, padded(Z));
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the processor has AVX-512 (checked just above)
            unsafe { lifted_step_avx512::<Z, ZP>(op, m) };
            return;
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2 (checked just above)
            unsafe { lifted_step_avx2::<Z, ZP>(op, m) };
            return;
        }
    }
    lifted_step_body::<Z, ZP>(op, m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Random operands and moments of Z rows and C columns, in the kernel's storage.
    fn case<const Z: usize, const ZP: usize>(c: usize, seed: u64) -> [Vec<f64>; 9] {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut stored = |cols: usize| -> Vec<f64> {
            let values: Vec<f64> = (0..Z * cols).map(|_| rng.gen_range(-1.0..1.0)).collect();
            super::stored(Z, cols, |i, j| values[j * Z + i])
        };
        let (a, l, w, w_r, mut p, s) = (
            stored(Z),
            stored(Z / 3),
            stored(c),
            stored(c),
            stored(Z),
            stored(c),
        );
        let a_t = super::stored(Z, Z, |i, j| a[i * ZP + j]);
        for j in 0..Z {
            for i in 0..j {
                p[i * ZP + j] = p[j * ZP + i];
            }
        }
        [
            a,
            a_t,
            l,
            w,
            w_r,
            p,
            s,
            vec![0.3; Z / 3 * c],
            vec![0.0; ZP * (Z + c)],
        ]
    }

    /// P and S after one step of `kernel` on the random case (`load`: W from L and F).
    fn after(kernel: fn(&LiftedOperands, Moments), c: usize, load: bool) -> Vec<f64> {
        let [a, a_t, l, mut w, mut w_r, mut p, mut s, f, mut scratch] = case::<18, 20>(c, 9);
        let op = LiftedOperands {
            a: &a,
            a_t: &a_t,
            load: load.then_some(Load {
                l: &l,
                f: &f,
                f_r: &f,
            }),
        };
        let m = Moments {
            p: &mut p,
            s: &mut s,
            w: &mut w,
            w_r: &mut w_r,
            scratch: &mut scratch,
        };
        kernel(&op, m);
        [p, s].concat()
    }

    /// The AVX-512 and AVX2 builds of the kernel and the baseline (SSE2) build give the same
    /// bits: no fused multiply-adds, every entry summed in the same order. (On a processor
    /// without AVX-512 that build is not run.)
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn vector_and_baseline_builds_agree_to_the_bit() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this processor: only the baseline build runs here");
            return;
        }
        let bits = |x: Vec<f64>| x.into_iter().map(f64::to_bits).collect::<Vec<_>>();
        for (c, load) in [(6, false), (6, true), (1, false), (1, true)] {
            let baseline = after(lifted_step_body::<18, 20>, c, load);
            assert!(baseline.iter().any(|x| *x != 0.0));
            // SAFETY (both): each build runs only where the processor has its instructions
            let avx2 = after(
                |op, m| unsafe { lifted_step_avx2::<18, 20>(op, m) },
                c,
                load,
            );
            assert_eq!(bits(avx2), bits(baseline.clone()), "AVX2, {c} channels");
            if std::arch::is_x86_feature_detected!("avx512f") {
                let avx512 = after(
                    |op, m| unsafe { lifted_step_avx512::<18, 20>(op, m) },
                    c,
                    load,
                );
                assert_eq!(
                    bits(avx512),
                    bits(baseline.clone()),
                    "AVX-512, {c} channels"
                );
            }
        }
    }
}
