//! Booms of 3 to 7 sections for the crate's tests.

use crate::params::BoomParams;

/// The shipped boom cut to its first `n` sections (n ≤ 6), or with a seventh section
/// beyond its tip (n = 7: 3.5 m, 150 kg, k = 0.6 MN·m/rad, folded 30° down).
pub fn sections(n: usize) -> BoomParams {
    let p = BoomParams::defaults();
    let cut = |x: &[f64], extra: f64| -> Vec<f64> {
        let mut v: Vec<f64> = x.iter().copied().take(n + 1).collect();
        v.resize(n + 1, extra);
        v
    };
    BoomParams {
        mass: cut(&p.mass, 150.0),
        length: cut(&p.length, 3.5),
        stiffness: cut(&p.stiffness, 0.6e6),
        damping: cut(&p.damping, 800.0),
        pose: cut(&p.pose, (-30.0f64).to_radians()),
        pose_range: {
            let mut r: Vec<(f64, f64)> = p.pose_range.iter().copied().take(n + 1).collect();
            r.resize(n + 1, p.pose_range[6]);
            r
        },
        ..p
    }
}

/// Calls `$check::<N>()` for booms of 3 to 7 sections.
macro_rules! for_three_to_seven {
    ($check:ident) => {
        $check::<3>();
        $check::<4>();
        $check::<5>();
        $check::<6>();
        $check::<7>();
    };
}
pub(crate) use for_three_to_seven;
