//! Triangle meshes for the DEM walls (groundwork for `boomsim dem`, not yet wired to a
//! command): the Abrams slump cone and a Z-bend pipe, written as ASCII STL for LIGGGHTS
//! (`fix mesh/surface`). Units: metres.
//!
//! Checks used by the tests and available to callers: a closed mesh is watertight when
//! every undirected edge is shared by exactly two triangles that traverse it in opposite
//! directions; its normals point outwards when the signed volume (divergence theorem,
//! Σ v0·(v1 × v2)/6 over the triangles) is positive.

use std::collections::HashMap;

/// A triangle mesh (counter-clockwise triangles seen from outside).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions (m).
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[usize; 3]>,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

impl TriMesh {
    /// Signed volume (m³); positive for a closed mesh with outward normals.
    pub fn volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.vertices[i]);
                dot(a, cross(b, c)) / 6.0
            })
            .sum()
    }

    /// Every undirected edge used by exactly two triangles in opposite directions.
    pub fn is_watertight(&self) -> bool {
        let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        directed
            .iter()
            .all(|(&(a, b), &n)| n == 1 && directed.get(&(b, a)) == Some(&1))
    }

    /// ASCII STL with one facet per triangle (normals from the vertex order).
    pub fn to_stl(&self, name: &str) -> String {
        let mut s = format!("solid {name}\n");
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| self.vertices[i]);
            let n = cross(sub(b, a), sub(c, a));
            let l = norm(n).max(1e-300);
            s.push_str(&format!(
                "  facet normal {:e} {:e} {:e}\n    outer loop\n",
                n[0] / l,
                n[1] / l,
                n[2] / l
            ));
            for v in [a, b, c] {
                s.push_str(&format!("      vertex {:e} {:e} {:e}\n", v[0], v[1], v[2]));
            }
            s.push_str("    endloop\n  endfacet\n");
        }
        s.push_str(&format!("endsolid {name}\n"));
        s
    }

    fn push(&mut self, v: [f64; 3]) -> usize {
        self.vertices.push(v);
        self.vertices.len() - 1
    }

    /// Joins consecutive rings (each `n` vertices, counter-clockwise about the axis seen
    /// from the start) into a tube wall with outward normals.
    fn tube(&mut self, rings: &[Vec<usize>]) {
        for w in rings.windows(2) {
            let (r0, r1) = (&w[0], &w[1]);
            let n = r0.len();
            for k in 0..n {
                let (a, b, c, d) = (r0[k], r0[(k + 1) % n], r1[(k + 1) % n], r1[k]);
                self.triangles.push([a, b, c]);
                self.triangles.push([a, c, d]);
            }
        }
    }

    /// Closes a ring with a fan around a centre vertex, facing backwards at the `start` of
    /// a tube and forwards at its end (outward normals).
    fn cap(&mut self, ring: &[usize], centre: [f64; 3], start: bool) {
        let c = self.push(centre);
        let n = ring.len();
        for k in 0..n {
            let (a, b) = (ring[k], ring[(k + 1) % n]);
            if start {
                self.triangles.push([c, b, a]);
            } else {
                self.triangles.push([c, a, b]);
            }
        }
    }
}

/// The Abrams slump cone as a frustum about the z axis, base (radius `r_bottom`) on z = 0,
/// top (radius `r_top`) at z = `height`; `closed` adds both caps (for checks and volume).
pub fn slump_cone(
    r_bottom: f64,
    r_top: f64,
    height: f64,
    segments: usize,
    closed: bool,
) -> TriMesh {
    let mut m = TriMesh::default();
    let ring = |m: &mut TriMesh, r: f64, z: f64| -> Vec<usize> {
        (0..segments)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / segments as f64;
                m.push([r * a.cos(), r * a.sin(), z])
            })
            .collect()
    };
    let bottom = ring(&mut m, r_bottom, 0.0);
    let top = ring(&mut m, r_top, height);
    m.tube(&[bottom.clone(), top.clone()]);
    if closed {
        m.cap(&bottom, [0.0, 0.0, 0.0], true);
        m.cap(&top, [0.0, 0.0, height], false);
    }
    m
}

/// A Z-bend pipe in the x–z plane: a straight inlet of `straight` along +x, a bend of
/// `angle` (rad, 0 < angle < π) upwards with centre-line radius `bend_radius`, a straight
/// middle of `straight`, the opposite bend back to +x, and a straight outlet. Pipe radius
/// `radius`; `closed` adds end caps. Returns the mesh and the centre-line length.
pub fn z_bend_pipe(
    radius: f64,
    bend_radius: f64,
    angle: f64,
    straight: f64,
    segments: usize,
    bend_steps: usize,
    closed: bool,
) -> (TriMesh, f64) {
    // centre-line frames: position and tangent angle in the x–z plane
    let mut frames: Vec<([f64; 3], f64)> = Vec::new();
    let (mut p, mut phi) = ([0.0, 0.0, 0.0], 0.0f64);
    let mut length = 0.0;
    let advance = |p: [f64; 3], phi: f64, d: f64| [p[0] + d * phi.cos(), 0.0, p[2] + d * phi.sin()];
    frames.push((p, phi));
    let straight_run =
        |p: &mut [f64; 3], phi: f64, frames: &mut Vec<([f64; 3], f64)>, length: &mut f64| {
            *p = advance(*p, phi, straight);
            frames.push((*p, phi));
            *length += straight;
        };
    straight_run(&mut p, phi, &mut frames, &mut length);
    for sign in [1.0, -1.0] {
        // arc about the centre of curvature, turning by sign·angle
        let normal = phi + sign * std::f64::consts::FRAC_PI_2;
        let centre = [
            p[0] + bend_radius * normal.cos(),
            0.0,
            p[2] + bend_radius * normal.sin(),
        ];
        let start = normal + std::f64::consts::PI;
        for k in 1..=bend_steps {
            let turn = sign * angle * k as f64 / bend_steps as f64;
            let a = start + turn;
            frames.push((
                [
                    centre[0] + bend_radius * a.cos(),
                    0.0,
                    centre[2] + bend_radius * a.sin(),
                ],
                phi + turn,
            ));
        }
        phi += sign * angle;
        p = frames.last().expect("arc").0;
        length += bend_radius * angle;
        straight_run(&mut p, phi, &mut frames, &mut length);
    }
    let mut m = TriMesh::default();
    let rings: Vec<Vec<usize>> = frames
        .iter()
        .map(|(c, phi)| {
            // ring in the plane normal to the tangent (cos φ, 0, sin φ): axes e1 = y, e2 = (−sin φ, 0, cos φ)
            let e2 = [-phi.sin(), 0.0, phi.cos()];
            (0..segments)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / segments as f64;
                    let (s, co) = a.sin_cos();
                    m.push([
                        c[0] + radius * s * e2[0],
                        c[1] + radius * co,
                        c[2] + radius * s * e2[2],
                    ])
                })
                .collect()
        })
        .collect();
    m.tube(&rings);
    if closed {
        let (first, last) = (frames[0].0, frames.last().expect("frames").0);
        m.cap(&rings[0], first, true);
        m.cap(rings.last().expect("rings"), last, false);
    }
    (m, length)
}

/// The angle (rad) between two directions.
pub fn angle_between(a: [f64; 3], b: [f64; 3]) -> f64 {
    (dot(a, b) / (norm(a) * norm(b))).clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_cone_is_watertight_outward_with_the_frustum_volume() {
        let m = slump_cone(0.1, 0.05, 0.3, 256, true);
        assert!(m.is_watertight());
        let v = m.volume();
        assert!(v > 0.0, "outward normals");
        let exact =
            std::f64::consts::PI * 0.3 * (0.1f64.powi(2) + 0.1 * 0.05 + 0.05f64.powi(2)) / 3.0;
        assert!((v - exact).abs() < 2e-4 * exact, "{v} vs {exact}");
        assert!(
            !slump_cone(0.1, 0.05, 0.3, 64, false).is_watertight(),
            "the open mould has open ends"
        );
    }

    #[test]
    fn z_bend_pipe_is_watertight_with_the_swept_volume() {
        let (m, length) = z_bend_pipe(0.0625, 0.5, 60f64.to_radians(), 0.4, 96, 48, true);
        assert!(m.is_watertight());
        let v = m.volume();
        assert!(v > 0.0, "outward normals");
        // swept volume of a tube: area × centre-line length (Pappus for the bends)
        let exact = std::f64::consts::PI * 0.0625f64.powi(2) * length;
        assert!((v - exact).abs() < 2e-3 * exact, "{v} vs {exact}");
        assert!((length - (3.0 * 0.4 + 2.0 * 0.5 * 60f64.to_radians())).abs() < 1e-12);
    }

    #[test]
    fn z_bend_directions_turn_by_the_bend_angle() {
        // the middle straight is tilted by the bend angle against inlet and outlet
        for deg in [30.0f64, 60.0, 90.0] {
            let (m, _) = z_bend_pipe(0.05, 0.4, deg.to_radians(), 0.3, 32, 24, false);
            // ring centres: mean of each ring's vertices (32 per ring)
            let centres: Vec<[f64; 3]> = m
                .vertices
                .chunks(32)
                .map(|r| {
                    let n = r.len() as f64;
                    [
                        r.iter().map(|v| v[0]).sum::<f64>() / n,
                        r.iter().map(|v| v[1]).sum::<f64>() / n,
                        r.iter().map(|v| v[2]).sum::<f64>() / n,
                    ]
                })
                .collect();
            let inlet = sub(centres[1], centres[0]);
            let mid_start = 2 + 24 - 1;
            let middle = sub(centres[mid_start + 1], centres[mid_start]);
            let outlet = sub(centres[centres.len() - 1], centres[centres.len() - 2]);
            assert!(
                (angle_between(inlet, middle).to_degrees() - deg).abs() < 1e-9,
                "{deg}"
            );
            assert!(
                angle_between(inlet, outlet) < 1e-9,
                "a Z returns to the inlet direction"
            );
        }
    }

    #[test]
    fn stl_has_one_facet_per_triangle() {
        let m = slump_cone(0.1, 0.05, 0.3, 16, true);
        let stl = m.to_stl("cone");
        assert_eq!(stl.matches("facet normal").count(), m.triangles.len());
        assert!(stl.starts_with("solid cone\n") && stl.trim_end().ends_with("endsolid cone"));
    }
}
