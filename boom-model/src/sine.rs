//! The sine of the outputs' offsets l sin θ, computed without the C library's call.
//!
//! The rotations about the pose are small, and glibc's `sin` saves and restores the
//! floating-point rounding mode on every call (a fixed cost several times that of the
//! polynomial). For |x| ≤ π/4 this is fdlibm's kernel (`__kernel_sin`, Sun Microsystems,
//! freely distributable): a degree-13 odd polynomial with an error below one unit in the
//! last place; beyond it, the library's `sin`.

/// The polynomial's coefficients S1..S6 (fdlibm `k_sin.c`), by their bits as published
/// there: −1.66666666666666324348e−1, 8.33333333332248946124e−3, −1.98412698298579493134e−4,
/// 2.75573137070700676789e−6, −2.50507602534068634195e−8, 1.58969099521155010221e−10.
const S: [f64; 6] = [
    f64::from_bits(0xbfc5_5555_5555_5549),
    f64::from_bits(0x3f81_1111_1110_f8a6),
    f64::from_bits(0xbf2a_01a0_19c1_61d5),
    f64::from_bits(0x3ec7_1de3_57b1_fe7d),
    f64::from_bits(0xbe5a_e5e6_8a2b_9ceb),
    f64::from_bits(0x3de5_d93a_5acf_d57c),
];

/// sin x (x in rad). fdlibm states its kernel's error below one unit in the last place;
/// tested within one unit of the C library's `sin`.
pub fn sin(x: f64) -> f64 {
    if !(x.abs() <= std::f64::consts::FRAC_PI_4) {
        return x.sin();
    }
    let z = x * x;
    let r = S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5])));
    x + z * x * (S[0] + z * r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Against the C library's sin: within one ulp on |x| ≤ π/4 (where the polynomial
    /// serves), equal beyond, exact at 0 and odd.
    #[test]
    fn within_one_ulp_of_the_library_sine() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut worst: f64 = 0.0;
        for k in 0..200_000 {
            let x: f64 = if k % 2 == 0 {
                rng.gen_range(-0.8..0.8)
            } else {
                rng.gen_range(-1e-3..1e-3)
            };
            let (ours, libm) = (sin(x), x.sin());
            let ulp = (libm.abs().next_up() - libm.abs()).max(f64::MIN_POSITIVE);
            worst = worst.max((ours - libm).abs() / ulp);
            assert_eq!(sin(-x), -ours, "odd at {x}");
        }
        assert!(worst <= 1.0, "{worst} ulp");
        assert_eq!(sin(0.0), 0.0);
        for x in [1.0, -2.5, 100.0, f64::NAN] {
            assert!(sin(x) == x.sin() || (x.is_nan() && sin(x).is_nan()));
        }
    }
}
