//! The working poses of an envelope: D-H joint angles q2..q(N+1) (deg) within the working
//! ranges, as a Latin hypercube (default), a grid, or a list from a CSV file; the geometry
//! of a pose (pins, tip, ground clearance).
//!
//! Latin hypercube, pose i a pure function of (seed, N, i): in every joint d the stratum of
//! pose i is π_d(i), π_d a pseudo-random permutation of 0..N given by a keyed Feistel
//! network on the next power of four (cycle-walking back into 0..N), and the position in the
//! stratum a uniform draw keyed by (seed, d, i). So any shard computes its poses without the
//! others, and every joint's N strata are each hit once.

use crate::error::{Error, Result};
use rand::{Rng, SeedableRng};
use std::path::Path;

/// The working range of every joint 2..N+1 (deg), one per section.
#[derive(Debug, Clone, PartialEq)]
pub struct Ranges(pub Vec<(f64, f64)>);

impl Ranges {
    /// The ranges of the `sections` joints 2..N+1 of a boom (deg): `pose_lower[j]`..
    /// `pose_upper[j]` of its parameters (the Boom FMU's, a boom file's), the envelope's
    /// default.
    pub fn of_boom(boom: &impl model_params::Parameters, sections: usize) -> Result<Ranges> {
        let mut r = vec![(0.0, 0.0); sections];
        for (d, range) in r.iter_mut().enumerate() {
            let end = |side: &str| {
                boom.real(&format!("pose_{side}[{}]", d + 2))
                    .map_err(|e| Error::parameters(crate::naming::BOOM, e))
            };
            *range = (end("lower")?, end("upper")?);
        }
        Ok(Ranges(r))
    }

    /// The boom's ranges `boom` changed by `spec`: `j=lo..hi` entries, comma-separated
    /// (joint j in 2..N+1); each must be non-empty and inside the boom's range of the joint
    /// (a pose outside it the Boom refuses).
    pub fn parse(spec: Option<&str>, boom: &Ranges) -> Result<Ranges> {
        let mut r = boom.0.clone();
        let last = r.len() + 1;
        for part in spec
            .unwrap_or("")
            .split(',')
            .filter(|p| !p.trim().is_empty())
        {
            let bad = |why: &str| {
                Error::Input(format!(
                    "--ranges {part:?}: {why} (expected j=lo..hi with j in 2..{last}, deg)"
                ))
            };
            let (j, range) = part.split_once('=').ok_or_else(|| bad("no '='"))?;
            let j: usize = j
                .trim()
                .parse()
                .map_err(|_| bad("the joint is not a number"))?;
            if !(2..=last).contains(&j) {
                return Err(bad("no such joint"));
            }
            let (lo, hi) = range.split_once("..").ok_or_else(|| bad("no 'lo..hi'"))?;
            let num = |s: &str| {
                s.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| bad(&format!("{s:?} is not a number")))
            };
            let (lo, hi) = (num(lo)?, num(hi)?);
            if !(lo <= hi) {
                return Err(bad("the range is empty (lo > hi)"));
            }
            let (a, b) = boom.0[j - 2];
            if lo < a || hi > b {
                return Err(bad(&format!(
                    "outside joint {j}'s range [{a}, {b}] (the Boom's pose_lower[{j}], pose_upper[{j}])"
                )));
            }
            r[j - 2] = (lo, hi);
        }
        Ok(Ranges(r))
    }

    /// `j=lo..hi,…` for the case description.
    pub fn describe(&self) -> String {
        self.0
            .iter()
            .enumerate()
            .map(|(d, (lo, hi))| format!("{}={lo:?}..{hi:?}", d + 2))
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// A keyed pseudo-random permutation of 0..n (Feistel network with cycle-walking).
pub fn permute(key: u64, i: usize, n: usize) -> usize {
    assert!(i < n, "index {i} not below {n}");
    // the smallest even number of bits whose domain holds n
    let mut bits = 2;
    while (1u64 << bits) < n as u64 {
        bits += 2;
    }
    let half = bits / 2;
    let mask = (1u64 << half) - 1;
    let round = |r: u64, x: u64| -> u64 {
        let mut h =
            x ^ key.rotate_left(13 * r as u32 + 7) ^ (r.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        h = (h ^ (h >> 31)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        h = (h ^ (h >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (h ^ (h >> 31)) & mask
    };
    let mut x = i as u64;
    loop {
        let (mut l, mut r) = (x >> half, x & mask);
        for k in 0..4 {
            let next = l ^ round(k, r);
            l = r;
            r = next;
        }
        x = (l << half) | r;
        if x < n as u64 {
            return x as usize;
        }
    }
}

/// Pose i of an n-pose Latin hypercube over `ranges` for `seed` (deg, joints 2..N+1).
pub fn latin_hypercube(seed: u64, n: usize, i: usize, ranges: &Ranges) -> Vec<f64> {
    (0..ranges.0.len())
        .map(|d| {
            let key = seed.wrapping_mul(0x1000_0000_01B3)
                ^ (d as u64 + 1).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
            let stratum = permute(key, i, n);
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(
                key ^ (i as u64).wrapping_mul(0x1656_67B1_9E37_79F9),
            );
            let u = (stratum as f64 + rng.gen::<f64>()) / n as f64;
            let (lo, hi) = ranges.0[d];
            // within the range to the bit: the Boom refuses a pose an ulp beyond its end
            (lo + (hi - lo) * u).clamp(lo, hi)
        })
        .collect()
}

/// Pose i of a grid of `k` values per joint (k^N poses, the first joint fastest).
pub fn grid(k: usize, i: usize, ranges: &Ranges) -> Vec<f64> {
    let mut rest = i;
    (0..ranges.0.len())
        .map(|d| {
            let step = rest % k;
            rest /= k;
            let (lo, hi) = ranges.0[d];
            if k == 1 {
                0.5 * (lo + hi)
            } else {
                // within the range to the bit (the last point its upper end, not an ulp beyond)
                (lo + (hi - lo) * step as f64 / (k - 1) as f64).clamp(lo, hi)
            }
        })
        .collect()
}

/// The poses of a CSV file with columns q2..q(N+1) (deg, N the boom's sections of `boom`;
/// other columns ignored, `#` lines are comments); errors name the file and line, and a
/// pose outside the boom's ranges `boom`.
pub fn read_pose_file(path: &Path, boom: &Ranges) -> Result<Vec<Vec<f64>>> {
    let csv = cosim::csvtext::CsvText::read(path)?;
    let last = boom.0.len() + 1;
    let expected = format!("expected q2..q{last} in deg");
    let cols: Vec<usize> = (2..=last)
        .map(|j| csv.column(&format!("q{j}"), &expected))
        .collect::<cosim::error::Result<_>>()?;
    // a pose of another boom (a joint column this one lacks) is not cut to this one's
    if let Some(extra) = csv.headers().iter().find(|h| {
        h.strip_prefix('q')
            .and_then(|j| j.parse::<usize>().ok())
            .is_some_and(|j| !(2..=last).contains(&j))
    }) {
        return Err(csv
            .file_error(&format!(
                "column {extra}: a boom of {} sections has the joints q2..q{last}",
                boom.0.len()
            ))
            .into());
    }
    let mut poses = Vec::new();
    for (line, cells) in csv.rows() {
        let mut q = vec![0.0; boom.0.len()];
        for (d, &c) in cols.iter().enumerate() {
            let x = csv.number(*line, cells, c)?;
            let (a, b) = boom.0[d];
            if x < a || x > b {
                return Err(csv
                    .error(
                        *line,
                        &format!(
                            "q{} = {x} deg is outside the joint's range [{a}, {b}] (the Boom's pose_lower[{}], pose_upper[{}])",
                            d + 2,
                            d + 2,
                            d + 2
                        ),
                    )
                    .into());
            }
            q[d] = x;
        }
        poses.push(q);
    }
    if poses.is_empty() {
        return Err(csv.file_error("no poses").into());
    }
    Ok(poses)
}

/// The in-plane points of a pose (m, relative to joint 2): the pins of joints 2..N+1 and
/// the tip, for section lengths `length` (sections 2..N+1) and elevations `elevation` (rad).
pub fn points(length: &[f64], elevation: &[f64]) -> Vec<[f64; 2]> {
    let mut p = vec![[0.0; 2]; length.len() + 1];
    for i in 0..length.len() {
        p[i + 1] = [
            p[i][0] + length[i] * elevation[i].cos(),
            p[i][1] + length[i] * elevation[i].sin(),
        ];
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shipped Boom's ranges (its start values).
    fn paper() -> Ranges {
        Ranges::of_boom(&model_params::Starts(boom_model::starts::STARTS), 6).unwrap()
    }

    #[test]
    fn the_shipped_booms_ranges_are_its_working_ranges() {
        let mut want = vec![(-90.0, 30.0); 6];
        want[0] = (10.0, 85.0);
        assert_eq!(paper(), Ranges(want));
    }

    #[test]
    fn permutations_are_bijections() {
        for n in [1, 2, 3, 10, 97, 1000] {
            let mut seen = vec![false; n];
            for i in 0..n {
                let j = permute(42, i, n);
                assert!(!seen[j], "n = {n}: {j} twice");
                seen[j] = true;
            }
        }
        assert_ne!(
            (0..10).map(|i| permute(1, i, 10)).collect::<Vec<_>>(),
            (0..10).map(|i| permute(2, i, 10)).collect::<Vec<_>>()
        );
    }

    #[test]
    fn latin_hypercube_hits_every_stratum_of_every_joint_once() {
        let r = Ranges::parse(Some("2=20..40"), &paper()).unwrap();
        let n = 50;
        let poses: Vec<_> = (0..n).map(|i| latin_hypercube(7, n, i, &r)).collect();
        for d in 0..6 {
            let (lo, hi) = r.0[d];
            let mut strata: Vec<usize> = poses
                .iter()
                .map(|p| (((p[d] - lo) / (hi - lo)) * n as f64).floor() as usize)
                .collect();
            strata.sort();
            assert_eq!(strata, (0..n).collect::<Vec<_>>(), "joint {}", d + 2);
        }
        // a pure function of (seed, n, i)
        assert_eq!(latin_hypercube(7, n, 13, &r), poses[13]);
        assert_ne!(latin_hypercube(8, n, 13, &r), poses[13]);
    }

    #[test]
    fn bad_ranges_and_pose_files_are_named() {
        for (spec, want) in [
            ("2=50..40", "empty"),
            ("3=-200..0", "outside joint 3's range [-90, 30]"),
            ("8=0..1", "no such joint"),
            ("4=a..1", "is not a number"),
        ] {
            let e = Ranges::parse(Some(spec), &paper()).unwrap_err().to_string();
            assert!(e.contains(want) && e.contains("--ranges"), "{spec}: {e}");
        }
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("p.csv");
        std::fs::write(
            &f,
            "q2,q3,q4,q5,q6,q7\n50,-30,-30,-10,-25,-35\n50,-30,x,-10,-25,-35\n",
        )
        .unwrap();
        let e = read_pose_file(&f, &paper()).unwrap_err().to_string();
        assert!(
            e.contains("p.csv") && e.contains("line 3: q4 = \"x\" is not a number"),
            "{e}"
        );
        std::fs::write(&f, "q2,q3,q4,q5,q6,q7\n120,-30,-30,-10,-25,-35\n").unwrap();
        let e = read_pose_file(&f, &paper()).unwrap_err().to_string();
        assert!(
            e.contains("line 2: q2 = 120 deg is outside the joint's range [10, 85] (the Boom's pose_lower[2], pose_upper[2])"),
            "{e}"
        );
        std::fs::write(
            &f,
            "# mine\nq2,q3,q4,q5,q6,q7,name\n50,-30,-30,-10,-25,-35,a\n",
        )
        .unwrap();
        assert_eq!(
            read_pose_file(&f, &paper()).unwrap(),
            vec![[50.0, -30.0, -30.0, -10.0, -25.0, -35.0]]
        );
    }

    #[test]
    fn grid_walks_every_combination() {
        let r = paper();
        let k: usize = 3;
        let all: std::collections::HashSet<Vec<i64>> = (0..k.pow(6))
            .map(|i| {
                grid(k, i, &r)
                    .iter()
                    .map(|x| (x * 1000.0).round() as i64)
                    .collect()
            })
            .collect();
        assert_eq!(all.len(), k.pow(6));
        assert_eq!(grid(k, 0, &r)[0], 10.0);
    }

    /// A boom of four sections: the ranges of its four joints 2..5, a range of joint 6
    /// refused as no joint of it, a pose file read by its q2..q5 (a file without q5
    /// refused), and poses of four angles.
    #[test]
    fn a_four_section_boom_has_four_joints_2_to_5() {
        let mut named: Vec<(String, String)> = Vec::new();
        for j in 2..=5 {
            named.push((format!("pose_lower[{j}]"), "-80".into()));
            named.push((format!("pose_upper[{j}]"), format!("{}", 10 * j)));
        }
        let boom = Ranges::of_boom(&model_params::Named(named), 4).unwrap();
        assert_eq!(
            boom.0,
            vec![(-80.0, 20.0), (-80.0, 30.0), (-80.0, 40.0), (-80.0, 50.0)]
        );
        let e = Ranges::parse(Some("6=0..1"), &boom)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no such joint") && e.contains("j in 2..5"),
            "{e}"
        );
        let r = Ranges::parse(Some("5=0..10"), &boom).unwrap();
        assert_eq!(r.0[3], (0.0, 10.0));
        assert_eq!(latin_hypercube(3, 10, 4, &r).len(), 4);
        assert_eq!(grid(2, 15, &r), vec![20.0, 30.0, 40.0, 10.0]);
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("p.csv");
        std::fs::write(&f, "q2,q3,q4,q5\n10,-20,-30,5\n").unwrap();
        assert_eq!(
            read_pose_file(&f, &boom).unwrap(),
            vec![vec![10.0, -20.0, -30.0, 5.0]]
        );
        std::fs::write(&f, "q2,q3,q4,q5,q6,q7\n10,-20,-30,5,0,0\n").unwrap();
        let e = read_pose_file(&f, &boom).unwrap_err().to_string();
        assert!(
            e.contains("column q6: a boom of 4 sections has the joints q2..q5"),
            "{e}"
        );
        std::fs::write(&f, "q2,q3,q4\n10,-20,-30\n").unwrap();
        let e = read_pose_file(&f, &boom).unwrap_err().to_string();
        assert!(
            e.contains("q5") && e.contains("expected q2..q5 in deg"),
            "{e}"
        );
    }
}
