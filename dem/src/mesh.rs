//! Triangle meshes for the DEM walls: the Abrams slump cone and a Z-bend pipe (as five
//! open segments, so the engine reports the force on each bend), written as ASCII STL for
//! LIGGGHTS (`fix mesh/surface`). Units: metres.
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

/// A Z-bend pipe in the x–z plane (gravity along −z): a straight inlet from the origin
/// along +x, a bend turning upwards (towards +z) by `angle` with centre-line radius
/// `bend_radius`, a straight middle, the opposite bend back to +x, and a straight outlet.
/// Lengths and radii in metres, `angle` in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZBend {
    /// Inner pipe radius.
    pub radius: f64,
    /// Centre-line radius of both bends.
    pub bend_radius: f64,
    /// Turn of each bend (rad), in (0, π).
    pub angle: f64,
    /// Inlet straight length.
    pub inlet: f64,
    /// Middle straight length.
    pub middle: f64,
    /// Outlet straight length.
    pub outlet: f64,
}

/// The names of the five pipe segments, in flow order (also the STL file stems).
pub const SEGMENTS: [&str; 5] = ["inlet", "bend1", "middle", "bend2", "outlet"];

impl ZBend {
    /// Refuses non-physical geometry, naming the parameter.
    pub fn validate(&self) -> super::error::Result<()> {
        let bad = |m: String| Err(super::error::Error::Input(m));
        if !(self.radius > 0.0 && self.radius.is_finite()) {
            return bad(format!("pipe radius = {} m: must be > 0", self.radius));
        }
        if !(self.bend_radius > self.radius && self.bend_radius.is_finite()) {
            return bad(format!(
                "bend radius = {} m: must exceed the pipe radius {} m",
                self.bend_radius, self.radius
            ));
        }
        if !(self.angle > 0.0 && self.angle < std::f64::consts::PI) {
            return bad(format!(
                "bend angle = {}°: must be in (0°, 180°)",
                self.angle.to_degrees()
            ));
        }
        for (name, l) in [
            ("inlet length", self.inlet),
            ("middle length", self.middle),
            ("outlet length", self.outlet),
        ] {
            if !(l > 0.0 && l.is_finite()) {
                return bad(format!("{name} = {l} m: must be > 0"));
            }
        }
        Ok(())
    }

    /// Centre-line frames (point, tangent angle in the x–z plane) of each segment, the
    /// last frame of a segment repeated as the first of the next.
    fn frames(&self, bend_steps: usize) -> Vec<Vec<([f64; 3], f64)>> {
        let advance =
            |p: [f64; 3], phi: f64, d: f64| [p[0] + d * phi.cos(), 0.0, p[2] + d * phi.sin()];
        let mut out = Vec::new();
        let (mut p, mut phi) = ([0.0, 0.0, 0.0], 0.0f64);
        let lengths = [self.inlet, self.middle, self.outlet];
        for (k, sign) in [1.0, -1.0, 0.0].into_iter().enumerate() {
            let q = advance(p, phi, lengths[k]);
            out.push(vec![(p, phi), (q, phi)]);
            p = q;
            if sign == 0.0 {
                break;
            }
            // arc about the centre of curvature, turning by sign·angle
            let normal = phi + sign * std::f64::consts::FRAC_PI_2;
            let centre = [
                p[0] + self.bend_radius * normal.cos(),
                0.0,
                p[2] + self.bend_radius * normal.sin(),
            ];
            let start = normal + std::f64::consts::PI;
            let mut arc = vec![(p, phi)];
            for s in 1..=bend_steps {
                let turn = sign * self.angle * s as f64 / bend_steps as f64;
                let a = start + turn;
                arc.push((
                    [
                        centre[0] + self.bend_radius * a.cos(),
                        0.0,
                        centre[2] + self.bend_radius * a.sin(),
                    ],
                    phi + turn,
                ));
            }
            phi += sign * self.angle;
            p = arc.last().expect("arc").0;
            out.push(arc);
        }
        out
    }

    /// The segment ends P0 … P5 on the centre line (P0 the inlet, P5 the outlet).
    pub fn points(&self) -> [[f64; 3]; 6] {
        let f = self.frames(8);
        let mut p = [[0.0; 3]; 6];
        p[0] = f[0][0].0;
        for (k, seg) in f.iter().enumerate() {
            p[k + 1] = seg.last().expect("segment").0;
        }
        p
    }

    /// Centre-line length (m).
    pub fn length(&self) -> f64 {
        self.inlet + self.middle + self.outlet + 2.0 * self.bend_radius * self.angle
    }

    /// Inner volume (m³): area × centre-line length (Pappus for the bends).
    pub fn volume(&self) -> f64 {
        std::f64::consts::PI * self.radius * self.radius * self.length()
    }

    /// Flow directions (x, z) into and out of bend 1 and bend 2.
    pub fn bend_directions(&self) -> [([f64; 2], [f64; 2]); 2] {
        let up = [self.angle.cos(), self.angle.sin()];
        [([1.0, 0.0], up), (up, [1.0, 0.0])]
    }

    /// Each segment as an open tube mesh (no caps), in [`SEGMENTS`] order, with
    /// `around` vertices per ring and `bend_steps` rings per bend.
    pub fn segment_meshes(&self, around: usize, bend_steps: usize) -> Vec<TriMesh> {
        self.frames(bend_steps)
            .iter()
            .map(|frames| {
                let mut m = TriMesh::default();
                let rings = rings(&mut m, frames, self.radius, around);
                m.tube(&rings);
                m
            })
            .collect()
    }

    /// The whole pipe as one mesh; `closed` adds end caps (for the checks).
    pub fn mesh(&self, around: usize, bend_steps: usize, closed: bool) -> TriMesh {
        let mut frames: Vec<([f64; 3], f64)> = Vec::new();
        for seg in self.frames(bend_steps) {
            let skip = usize::from(!frames.is_empty());
            frames.extend(seg.into_iter().skip(skip));
        }
        let mut m = TriMesh::default();
        let rings = rings(&mut m, &frames, self.radius, around);
        m.tube(&rings);
        if closed {
            let (first, last) = (frames[0].0, frames.last().expect("frames").0);
            m.cap(&rings[0], first, true);
            m.cap(rings.last().expect("rings"), last, false);
        }
        m
    }
}

/// Rings of `around` vertices in the planes normal to the centre line at each frame.
fn rings(
    m: &mut TriMesh,
    frames: &[([f64; 3], f64)],
    radius: f64,
    around: usize,
) -> Vec<Vec<usize>> {
    frames
        .iter()
        .map(|(c, phi)| {
            // axes of the ring plane normal to (cos φ, 0, sin φ): e1 = y, e2 = (−sin φ, 0, cos φ)
            let e2 = [-phi.sin(), 0.0, phi.cos()];
            (0..around)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / around as f64;
                    let (s, co) = a.sin_cos();
                    m.push([
                        c[0] + radius * s * e2[0],
                        c[1] + radius * co,
                        c[2] + radius * s * e2[2],
                    ])
                })
                .collect()
        })
        .collect()
}

/// A flat disk of `radius` centred at `centre`, normal along +x (an outlet or inlet face).
pub fn disk_x(centre: [f64; 3], radius: f64, around: usize) -> TriMesh {
    let mut m = TriMesh::default();
    let ring: Vec<usize> = (0..around)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / around as f64;
            m.push([
                centre[0],
                centre[1] + radius * a.cos(),
                centre[2] + radius * a.sin(),
            ])
        })
        .collect();
    m.cap(&ring, centre, false);
    m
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

    fn zbend(angle_deg: f64) -> ZBend {
        ZBend {
            radius: 0.0625,
            bend_radius: 0.5,
            angle: angle_deg.to_radians(),
            inlet: 0.4,
            middle: 0.3,
            outlet: 0.2,
        }
    }

    #[test]
    fn z_bend_pipe_is_watertight_with_the_swept_volume() {
        let z = zbend(60.0);
        let m = z.mesh(96, 48, true);
        assert!(m.is_watertight());
        let v = m.volume();
        assert!(v > 0.0, "outward normals");
        // swept volume of a tube: area × centre-line length (Pappus for the bends)
        assert!(
            (v - z.volume()).abs() < 2e-3 * z.volume(),
            "{v} vs {}",
            z.volume()
        );
        assert!((z.length() - (0.9 + 2.0 * 0.5 * 60f64.to_radians())).abs() < 1e-12);
        assert!(!z.mesh(32, 8, false).is_watertight(), "open ends");
    }

    #[test]
    fn z_bend_directions_turn_by_the_bend_angle() {
        for deg in [30.0f64, 60.0, 90.0, 135.0] {
            let z = zbend(deg);
            let p = z.points();
            let inlet = sub(p[1], p[0]);
            let middle = sub(p[3], p[2]);
            let outlet = sub(p[5], p[4]);
            assert!(
                (angle_between(inlet, middle).to_degrees() - deg).abs() < 1e-9,
                "{deg}"
            );
            assert!(
                angle_between(inlet, outlet) < 1e-9,
                "a Z returns to the inlet direction"
            );
            assert!(middle[2] > 0.0, "bend 1 turns upwards");
            assert!((norm(middle) - 0.3).abs() < 1e-12 && (norm(outlet) - 0.2).abs() < 1e-12);
            // bend chord: 2 R sin(α/2)
            let chord = norm(sub(p[2], p[1]));
            assert!((chord - 2.0 * 0.5 * (deg.to_radians() / 2.0).sin()).abs() < 1e-12);
            let [(a, b), (c, d)] = z.bend_directions();
            assert_eq!(
                b, c,
                "bend 1 leaves along the middle, bend 2 enters along it"
            );
            assert!((b[0] - middle[0] / 0.3).abs() + (b[1] - middle[2] / 0.3).abs() < 1e-12);
            assert!((a[0] - 1.0).abs() + (d[0] - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn segments_join_into_the_whole_pipe() {
        let z = zbend(90.0);
        let parts = z.segment_meshes(24, 10);
        assert_eq!(parts.len(), SEGMENTS.len());
        let triangles: usize = parts.iter().map(|m| m.triangles.len()).sum();
        assert_eq!(triangles, z.mesh(24, 10, false).triangles.len());
        // segment ends meet: the last ring of one is the first ring of the next
        for k in 0..4 {
            let (a, b) = (&parts[k].vertices, &parts[k + 1].vertices);
            let tail = &a[a.len() - 24..];
            for (u, v) in tail.iter().zip(&b[..24]) {
                assert!(norm(sub(*u, *v)) < 1e-12);
            }
        }
    }

    #[test]
    fn bad_geometry_is_refused_by_name() {
        for (z, word) in [
            (
                ZBend {
                    angle: 0.0,
                    ..zbend(90.0)
                },
                "bend angle",
            ),
            (
                ZBend {
                    angle: std::f64::consts::PI,
                    ..zbend(90.0)
                },
                "(0°, 180°)",
            ),
            (
                ZBend {
                    radius: -0.1,
                    ..zbend(90.0)
                },
                "pipe radius",
            ),
            (
                ZBend {
                    bend_radius: 0.05,
                    ..zbend(90.0)
                },
                "bend radius",
            ),
            (
                ZBend {
                    middle: 0.0,
                    ..zbend(90.0)
                },
                "middle length",
            ),
        ] {
            let e = z.validate().unwrap_err().to_string();
            assert!(e.contains(word), "{e}");
        }
        assert!(zbend(45.0).validate().is_ok());
    }

    #[test]
    fn disk_faces_along_x() {
        let d = disk_x([1.0, 0.0, 0.5], 0.1, 32);
        assert_eq!(d.triangles.len(), 32);
        assert!(d.vertices.iter().all(|v| (v[0] - 1.0).abs() < 1e-15));
    }

    #[test]
    fn stl_has_one_facet_per_triangle() {
        let m = slump_cone(0.1, 0.05, 0.3, 16, true);
        let stl = m.to_stl("cone");
        assert_eq!(stl.matches("facet normal").count(), m.triangles.len());
        assert!(stl.starts_with("solid cone\n") && stl.trim_end().ends_with("endsolid cone"));
    }
}
