//! An Euler-angle rotation taken apart: the frame after each elementary rotation, the three
//! gimbal rings of the convention, and how far the middle angle is from gimbal lock. Shared by
//! `versor plot euler` and `versor serve`'s `/api/euler`.

use serde_json::{json, Value};
use versor::{EulerAngles, EulerConvention, Frame, Quat, Vec3};

/// The middle-angle distance to lock (radians) below which the rings are called "near lock":
/// ten degrees.
pub const NEAR_LOCK: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// One elementary rotation of an Euler sequence.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// Which of the three angles it turns by (0, 1, 2: the order written).
    pub angle_index: usize,
    /// The body/world axis it turns about: 0 = x, 1 = y, 2 = z.
    pub axis_index: usize,
    /// The axis it turns about, in world coordinates (a moving axis for intrinsic sequences,
    /// a fixed one for extrinsic).
    pub axis_world: Vec3<f64>,
    /// The angle, radians.
    pub angle: f64,
    /// The rotation `world_from_body` after this step (and the ones before it).
    pub after: Quat<f64>,
}

/// One gimbal ring: it turns about `axis_world` by its angle and carries the rings inside it.
#[derive(Clone, Copy, Debug)]
pub struct Ring {
    /// The angle that turns this ring (0, 1, 2: the order written in the convention).
    pub angle_index: usize,
    /// The ring's axis in its own frame: 0 = x, 1 = y, 2 = z.
    pub axis_index: usize,
    /// The ring's pivot axis in world coordinates; the ring lies in the plane perpendicular
    /// to it.
    pub axis_world: Vec3<f64>,
    /// The ring's frame (`world_from_ring`): its columns other than `axis_index` span the
    /// ring's plane.
    pub frame: Quat<f64>,
}

/// An Euler rotation taken apart.
#[derive(Clone, Debug)]
pub struct Gimbal {
    /// The convention.
    pub convention: EulerConvention,
    /// The three angles, radians, as given.
    pub angles: [f64; 3],
    /// The three elementary rotations in the order they are applied.
    pub steps: [Step; 3],
    /// The rings from outermost to innermost. A physical gimbal is intrinsic: for an extrinsic
    /// sequence `ijk` the outer ring is `k` (the dual convention `KJI`).
    pub rings: [Ring; 3],
    /// How far the middle angle is from the nearest gimbal-lock value, radians (the angle
    /// wrapped to (-pi, pi] first): 0 when the outer and inner rings are coplanar.
    pub distance_to_lock: f64,
    /// The angle between the outer and the inner ring's axes folded to [0, pi/2] (0: parallel,
    /// the two rings turn the body about the same axis), measured from the rings themselves.
    pub ring_axes_angle: f64,
}

fn elementary(axis: usize, angle: f64) -> Quat<f64> {
    match axis {
        0 => Quat::from_rotation_x(angle),
        1 => Quat::from_rotation_y(angle),
        _ => Quat::from_rotation_z(angle),
    }
}

/// Wraps an angle to (-pi, pi].
fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let r = a.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// A unit vector perpendicular to `axis`, as close as possible to `hint`.
pub fn perpendicular(axis: Vec3<f64>, hint: Vec3<f64>) -> Vec3<f64> {
    let p = hint - axis * hint.dot(axis);
    p.try_normalize().unwrap_or_else(|_| axis.any_orthonormal())
}

/// `n + 1` points of the arc that `start` sweeps turning by `turn` radians about the unit
/// `axis`, scaled by `radius`.
pub fn arc(axis: Vec3<f64>, start: Vec3<f64>, radius: f64, turn: f64, n: usize) -> Vec<Vec3<f64>> {
    (0..=n)
        .map(|k| {
            let a = turn * k as f64 / n.max(1) as f64;
            let q = Quat::from_axis_angle(axis, a).unwrap_or(Quat::IDENTITY);
            q.rotate(start) * radius
        })
        .collect()
}

impl Step {
    /// The arc of this turn at `radius`: swept by the axis after the turned one of the frame
    /// before the step (made perpendicular to the turn's axis).
    pub fn arc(&self, before: Quat<f64>, radius: f64, n: usize) -> Vec<Vec3<f64>> {
        let hint = before.rotate(Vec3::unit((self.axis_index + 1) % 3));
        arc(
            self.axis_world,
            perpendicular(self.axis_world, hint),
            radius,
            self.angle,
            n,
        )
    }
}

impl Gimbal {
    /// The frame before step `k` (the identity before the first).
    pub fn before(&self, k: usize) -> Quat<f64> {
        if k == 0 {
            Quat::IDENTITY
        } else {
            self.steps[k.min(3) - 1].after
        }
    }

    /// Takes apart the rotation with `angles` (radians) in `convention`.
    pub fn new(convention: EulerConvention, angles: [f64; 3]) -> Self {
        let axes = convention.axes().map(|a| a.index());
        let mut q = Quat::IDENTITY;
        let steps = std::array::from_fn(|k| {
            let e = elementary(axes[k], angles[k]);
            let axis_world = match convention.frame() {
                Frame::Intrinsic => q.rotate(Vec3::unit(axes[k])),
                Frame::Extrinsic => Vec3::unit(axes[k]),
            };
            q = match convention.frame() {
                Frame::Intrinsic => q * e,
                Frame::Extrinsic => e * q,
            };
            Step {
                angle_index: k,
                axis_index: axes[k],
                axis_world,
                angle: angles[k],
                after: q,
            }
        });
        // The rings follow the intrinsic form: outer, middle, inner.
        let order: [usize; 3] = match convention.frame() {
            Frame::Intrinsic => [0, 1, 2],
            Frame::Extrinsic => [2, 1, 0],
        };
        let mut f = Quat::IDENTITY;
        let rings = order.map(|k| {
            let axis_world = f.rotate(Vec3::unit(axes[k]));
            f = f * elementary(axes[k], angles[k]);
            Ring {
                angle_index: k,
                axis_index: axes[k],
                axis_world,
                frame: f,
            }
        });
        let mid = wrap(angles[1]);
        let distance_to_lock = if convention.is_proper() {
            let b = mid.abs();
            b.min(std::f64::consts::PI - b)
        } else {
            EulerAngles::new(convention, [0.0, mid, 0.0]).distance_to_lock()
        };
        let cos = rings[0]
            .axis_world
            .dot(rings[2].axis_world)
            .abs()
            .clamp(0.0, 1.0);
        Gimbal {
            convention,
            angles,
            steps,
            rings,
            distance_to_lock,
            ring_axes_angle: cos.acos(),
        }
    }

    /// Whether the middle angle is within [`NEAR_LOCK`] of gimbal lock.
    pub fn near_lock(&self) -> bool {
        self.distance_to_lock < NEAR_LOCK
    }

    /// The JSON of `/api/euler` (angles in degrees when `degrees`): `convention`, `frame`,
    /// `angle_unit`, `angles`, `steps` (each `arc`: 33 points of the turn at radius 0.6,
    /// `angle_index`, `axis`, `axis_world`, `angle`, `matrix` after the step), `rings` (outer to inner: `angle_index`, `axis`, `axis_index`,
    /// `axis_world`, `matrix` of the ring's frame) and `lock` (`distance`, `near`,
    /// `near_threshold`, `ring_axes_angle`, `merged_angles`: the two angles that turn about
    /// the same axis at lock).
    pub fn to_json(&self, degrees: bool) -> Value {
        let unit = |a: f64| if degrees { a.to_degrees() } else { a };
        let letter = |i: usize| ["x", "y", "z"][i.min(2)];
        let clean = |v: Vec3<f64>| v.to_array().map(|x| x + 0.0);
        let matrix = |q: Quat<f64>| {
            q.to_rotation_matrix()
                .as_mat3()
                .to_rows_array()
                .map(|r| r.map(|x| x + 0.0))
        };
        let steps: Vec<Value> = self
            .steps
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let arc: Vec<[f64; 3]> = s
                    .arc(self.before(k), 0.6, 32)
                    .into_iter()
                    .map(clean)
                    .collect();
                json!({
                    "arc": arc,
                    "angle_index": s.angle_index,
                    "axis": letter(s.axis_index),
                    "axis_world": clean(s.axis_world),
                    "angle": unit(s.angle),
                    "matrix": matrix(s.after),
                })
            })
            .collect();
        let rings: Vec<Value> = self
            .rings
            .iter()
            .map(|r| {
                json!({
                    "angle_index": r.angle_index,
                    "axis": letter(r.axis_index),
                    "axis_index": r.axis_index,
                    "axis_world": clean(r.axis_world),
                    "matrix": matrix(r.frame),
                })
            })
            .collect();
        json!({
            "convention": self.convention.name(),
            "frame": match self.convention.frame() {
                Frame::Intrinsic => "intrinsic",
                Frame::Extrinsic => "extrinsic",
            },
            "angle_unit": if degrees { "degrees" } else { "radians" },
            "angles": self.angles.map(unit),
            "steps": steps,
            "rings": rings,
            "lock": {
                "distance": unit(self.distance_to_lock),
                "near": self.near_lock(),
                "near_threshold": unit(NEAR_LOCK),
                "ring_axes_angle": unit(self.ring_axes_angle),
                "merged_angles": [0, 2],
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn steps_compose_to_the_rotation() {
        for c in EulerConvention::ALL {
            let angles = [0.3, -0.7, 1.1];
            let g = Gimbal::new(c, angles);
            let q = EulerAngles::new(c, angles).to_quat();
            assert!(g.steps[2].after.dot(q).abs() > 1.0 - 1e-12, "{c}");
            // The innermost ring carries the body.
            assert!(g.rings[2].frame.dot(q).abs() > 1.0 - 1e-12, "{c}");
        }
    }

    #[test]
    fn rings_align_at_lock() {
        for c in EulerConvention::ALL {
            let mid = if c.is_proper() { 0.0 } else { FRAC_PI_2 };
            let g = Gimbal::new(c, [0.4, mid, -0.2]);
            assert!(g.distance_to_lock < 1e-12, "{c}");
            assert!(g.ring_axes_angle < 1e-6, "{c}: {}", g.ring_axes_angle);
            assert!(g.near_lock());
            let g = Gimbal::new(c, [0.4, mid + 0.5, -0.2]);
            assert!((g.distance_to_lock - 0.5).abs() < 1e-12, "{c}");
            assert!((g.ring_axes_angle - 0.5).abs() < 1e-9, "{c}");
            assert!(!g.near_lock());
        }
    }

    #[test]
    fn proper_lock_at_a_half_turn_and_wrapped_angles() {
        let c = EulerConvention::INTRINSIC_ZXZ;
        let g = Gimbal::new(c, [0.1, -3.0, 0.2]);
        assert!((g.distance_to_lock - (std::f64::consts::PI - 3.0)).abs() < 1e-12);
        let t = EulerConvention::INTRINSIC_ZYX;
        let g = Gimbal::new(t, [0.1, 1.5 + std::f64::consts::TAU, 0.2]);
        assert!((g.distance_to_lock - (FRAC_PI_2 - 1.5)).abs() < 1e-9);
    }
}
