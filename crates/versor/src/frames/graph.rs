//! [`FrameGraph`]: named frames connected by rigid transforms in a tree (a forest), queried for
//! the transform between any two of them.

use alloc::collections::BTreeMap;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use crate::{AxisConvention, Error, Real, RigidTransform};

/// One frame: its name, its optional axis convention, and its parent with `parent_from_self`.
#[derive(Clone, Debug)]
struct Node<T> {
    name: String,
    axes: Option<AxisConvention>,
    parent: Option<(usize, RigidTransform<T>)>,
}

/// Named coordinate frames connected by rigid transforms, as a tree (ROS's tf): each frame has
/// at most one parent and stores `parent_from_frame`; [`transform`](Self::transform) gives
/// `target_from_source` between any two frames of the same tree, through their nearest common
/// ancestor.
///
/// Frames are added under a parent ([`add_frame`](Self::add_frame)) or as roots
/// ([`add_root`](Self::add_root)) and a root can be attached later
/// ([`connect`](Self::connect)). Names are unique and case-sensitive. Each frame may carry its
/// [`AxisConvention`] (`FLU` for a ROS link, `RDF` for a camera's optical frame), and
/// [`add_axes_frame`](Self::add_axes_frame) adds a frame that only renames its parent's axes.
///
/// The tree is kept without cycles by construction: a frame added under a parent is new, and
/// [`connect`](Self::connect) refuses to attach a frame below itself.
///
/// A hand-written parent-pointer tree with a name map: simpler than a general graph crate for
/// the one query it answers (walk up to the common ancestor).
///
/// ```
/// use versor::{FrameGraph, Quat, RigidTransform, Vec3};
/// let mut tf = FrameGraph::new();
/// tf.add_root("map", None)?;
/// tf.add_frame("base", "map", RigidTransform::from_translation(Vec3::new(1.0, 0.0, 0.0)), None)?;
/// tf.add_frame("lidar", "base", RigidTransform::from_translation(Vec3::new(0.0, 0.0, 0.5)), None)?;
/// // A point 2 m ahead of the lidar, in the map.
/// let map_from_lidar = tf.transform("map", "lidar")?;
/// assert_eq!(map_from_lidar.transform_point(Vec3::new(2.0, 0.0, 0.0)), Vec3::new(3.0, 0.0, 0.5));
/// assert_eq!(tf.path("lidar", "map")?, ["lidar", "base", "map"]);
/// # Ok::<(), versor::Error>(())
/// ```
#[derive(Clone, Debug, Default)]
pub struct FrameGraph<T> {
    nodes: Vec<Node<T>>,
    index: BTreeMap<String, usize>,
}

impl<T: Real> FrameGraph<T> {
    /// An empty graph.
    pub fn new() -> Self {
        Self {
            nodes: Vec::new(),
            index: BTreeMap::new(),
        }
    }

    /// The number of frames.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether there are no frames.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Whether a frame of this name exists.
    pub fn contains(&self, name: &str) -> bool {
        self.index.contains_key(name)
    }

    /// The frames' names, in the order they were added.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.nodes.iter().map(|n| n.name.as_str())
    }

    fn find(&self, name: &str) -> Result<usize, Error> {
        self.index.get(name).copied().ok_or(Error::UnknownFrame)
    }

    fn insert(
        &mut self,
        name: &str,
        axes: Option<AxisConvention>,
        parent: Option<(usize, RigidTransform<T>)>,
    ) -> Result<(), Error> {
        if self.contains(name) {
            return Err(Error::DuplicateFrame);
        }
        self.index.insert(name.to_string(), self.nodes.len());
        self.nodes.push(Node {
            name: name.to_string(),
            axes,
            parent,
        });
        Ok(())
    }

    /// Adds a frame without a parent (a tree's root: a map, a world, or a frame to be
    /// [`connect`](Self::connect)ed later).
    ///
    /// # Errors
    /// [`Error::DuplicateFrame`] if the name is taken.
    pub fn add_root(&mut self, name: &str, axes: Option<AxisConvention>) -> Result<(), Error> {
        self.insert(name, axes, None)
    }

    /// Adds a frame below `parent`, placed by `parent_from_frame` (its pose in the parent:
    /// `p_parent = parent_from_frame * p_frame`).
    ///
    /// # Errors
    /// [`Error::DuplicateFrame`] if the name is taken; [`Error::UnknownFrame`] if `parent` is
    /// not in the graph; [`Error::NonFinite`] for a NaN or infinite transform.
    pub fn add_frame(
        &mut self,
        name: &str,
        parent: &str,
        parent_from_frame: RigidTransform<T>,
        axes: Option<AxisConvention>,
    ) -> Result<(), Error> {
        let p = self.find(parent)?;
        if !parent_from_frame.is_finite() {
            return Err(Error::NonFinite);
        }
        self.insert(name, axes, Some((p, parent_from_frame)))
    }

    /// Adds a frame at the origin of `parent` whose axes are the parent's, renamed: axes `axes`
    /// where the parent has its own convention, so `parent_from_frame` is the rotation
    /// `C_parent^T C_axes` (exact). A ROS camera link (`FLU`) and its optical frame (`RDF`).
    ///
    /// # Errors
    /// [`Error::DuplicateFrame`], [`Error::UnknownFrame`] as for
    /// [`add_frame`](Self::add_frame); [`Error::MissingAxes`] if the parent has no axis
    /// convention; [`Error::AlphabetMismatch`] if the two codes are from different alphabets;
    /// [`Error::HandednessMismatch`] if their handedness differs (no rotation relates them).
    pub fn add_axes_frame(
        &mut self,
        name: &str,
        parent: &str,
        axes: AxisConvention,
    ) -> Result<(), Error> {
        let p = self.find(parent)?;
        let parent_axes = self.nodes[p].axes.ok_or(Error::MissingAxes)?;
        let r = axes.change_to(parent_axes)?.to_rotation_matrix::<T>()?;
        let t = RigidTransform::from_rotation(r.to_quat());
        self.insert(name, Some(axes), Some((p, t)))
    }

    /// Attaches the root frame `child` below `parent` with `parent_from_child`.
    ///
    /// # Errors
    /// [`Error::UnknownFrame`] if either name is missing; [`Error::FrameHasParent`] if `child`
    /// already has a parent; [`Error::FrameCycle`] if `parent` is `child` or lies below it
    /// (the tree would close a loop); [`Error::NonFinite`] for a NaN or infinite transform.
    pub fn connect(
        &mut self,
        parent: &str,
        child: &str,
        parent_from_child: RigidTransform<T>,
    ) -> Result<(), Error> {
        let (p, c) = (self.find(parent)?, self.find(child)?);
        if self.nodes[c].parent.is_some() {
            return Err(Error::FrameHasParent);
        }
        if self.ancestors(p).any(|a| a == c) {
            return Err(Error::FrameCycle);
        }
        if !parent_from_child.is_finite() {
            return Err(Error::NonFinite);
        }
        self.nodes[c].parent = Some((p, parent_from_child));
        Ok(())
    }

    /// The frame's axis convention, if it was given one.
    ///
    /// # Errors
    /// [`Error::UnknownFrame`].
    pub fn axes(&self, name: &str) -> Result<Option<AxisConvention>, Error> {
        Ok(self.nodes[self.find(name)?].axes)
    }

    /// The frame's parent's name and `parent_from_frame`, or `None` for a root.
    ///
    /// # Errors
    /// [`Error::UnknownFrame`].
    pub fn parent(&self, name: &str) -> Result<Option<(&str, RigidTransform<T>)>, Error> {
        Ok(self.nodes[self.find(name)?]
            .parent
            .map(|(p, t)| (self.nodes[p].name.as_str(), t)))
    }

    /// `i`, its parent, its parent's parent, ... up to the root.
    fn ancestors(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        core::iter::successors(Some(i), |&n| self.nodes[n].parent.map(|(p, _)| p))
    }

    /// The chain from `a` up to and including the nearest common ancestor of `a` and `b`, and
    /// the same from `b`.
    fn chains(&self, a: usize, b: usize) -> Result<(Vec<usize>, Vec<usize>), Error> {
        let up_a: Vec<usize> = self.ancestors(a).collect();
        let up_b: Vec<usize> = self.ancestors(b).collect();
        let common = up_a
            .iter()
            .position(|n| up_b.contains(n))
            .ok_or(Error::DisconnectedFrames)?;
        let lca = up_a[common];
        let in_b = up_b.iter().position(|&n| n == lca).unwrap_or_default();
        Ok((up_a[..=common].to_vec(), up_b[..=in_b].to_vec()))
    }

    /// `ancestor_from_frame` along a chain from a frame up to one of its ancestors.
    fn up(&self, chain: &[usize]) -> RigidTransform<T> {
        chain[..chain.len() - 1]
            .iter()
            .rev()
            .fold(RigidTransform::IDENTITY, |acc, &n| {
                let (_, t) = self.nodes[n]
                    .parent
                    .unwrap_or((n, RigidTransform::IDENTITY));
                acc * t
            })
    }

    /// `target_from_source`: maps coordinates in `source` to coordinates in `target`,
    /// `(ancestor_from_target)^-1 * ancestor_from_source` through their nearest common
    /// ancestor. Rounding: one product and inverse per edge on the path.
    ///
    /// # Errors
    /// [`Error::UnknownFrame`] if a name is missing; [`Error::DisconnectedFrames`] if the two
    /// frames are in different trees.
    pub fn transform(&self, target: &str, source: &str) -> Result<RigidTransform<T>, Error> {
        let (t, s) = (self.find(target)?, self.find(source)?);
        let (from_s, from_t) = self.chains(s, t)?;
        Ok(self.up(&from_t).inverse() * self.up(&from_s))
    }

    /// The frames on the way from `from` to `to`, both included.
    ///
    /// # Errors
    /// As [`transform`](Self::transform).
    pub fn path(&self, from: &str, to: &str) -> Result<Vec<&str>, Error> {
        let (a, b) = (self.find(from)?, self.find(to)?);
        let (up_a, up_b) = self.chains(a, b)?;
        let down = up_b[..up_b.len() - 1].iter().rev();
        Ok(up_a
            .iter()
            .chain(down)
            .map(|&n| self.nodes[n].name.as_str())
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Quat, Vec3};
    use core::f64::consts::FRAC_PI_2;

    fn robot() -> FrameGraph<f64> {
        let mut g = FrameGraph::new();
        g.add_root("odom", Some(AxisConvention::FLU)).unwrap();
        let base = RigidTransform::new(Quat::from_rotation_z(FRAC_PI_2), Vec3::new(2.0, 1.0, 0.0));
        g.add_frame("base_link", "odom", base, Some(AxisConvention::FLU))
            .unwrap();
        let cam = RigidTransform::from_translation(Vec3::new(0.2, 0.0, 0.3));
        g.add_frame("camera_link", "base_link", cam, Some(AxisConvention::FLU))
            .unwrap();
        g.add_axes_frame("camera_optical", "camera_link", AxisConvention::RDF)
            .unwrap();
        let imu = RigidTransform::from_translation(Vec3::new(-0.1, 0.05, 0.1));
        g.add_frame("imu", "base_link", imu, Some(AxisConvention::FLU))
            .unwrap();
        g
    }

    #[test]
    fn transforms_compose_along_the_path() {
        let g = robot();
        // A point 1 m in front of the camera (optical z), in the IMU frame: the camera is
        // 0.3 ahead, 0.05 right and 0.2 above the IMU.
        let imu_from_optical = g.transform("imu", "camera_optical").unwrap();
        let p = imu_from_optical.transform_point(Vec3::new(0.0, 0.0, 1.0));
        assert!(p.max_abs_diff(Vec3::new(1.3, -0.05, 0.2)) < 1e-15, "{p:?}");
        // Through the root: base_link is turned 90 degrees, so camera x is odom y.
        let odom_from_cam = g.transform("odom", "camera_link").unwrap();
        let p = odom_from_cam.transform_point(Vec3::X);
        assert!(p.max_abs_diff(Vec3::new(2.0, 2.2, 0.3)) < 1e-15, "{p:?}");
        // Inverse queries are inverses.
        let back = g.transform("camera_link", "odom").unwrap() * odom_from_cam;
        assert!(back.max_abs_diff(&RigidTransform::IDENTITY) < 1e-15);
        assert_eq!(g.transform("imu", "imu").unwrap(), RigidTransform::IDENTITY);
        assert_eq!(
            g.path("camera_optical", "imu").unwrap(),
            ["camera_optical", "camera_link", "base_link", "imu"]
        );
        assert_eq!(g.axes("camera_optical"), Ok(Some(AxisConvention::RDF)));
        assert_eq!(g.parent("odom"), Ok(None));
        assert_eq!(g.len(), 5);
    }

    #[test]
    fn errors_are_named() {
        let mut g = robot();
        let id = RigidTransform::IDENTITY;
        assert_eq!(g.add_root("imu", None), Err(Error::DuplicateFrame));
        assert_eq!(g.add_frame("x", "nope", id, None), Err(Error::UnknownFrame));
        assert_eq!(g.transform("odom", "nope"), Err(Error::UnknownFrame));
        g.add_root("map", None).unwrap();
        assert_eq!(g.transform("map", "imu"), Err(Error::DisconnectedFrames));
        assert_eq!(g.connect("imu", "odom", id), Err(Error::FrameCycle));
        assert_eq!(g.connect("odom", "odom", id), Err(Error::FrameCycle));
        assert_eq!(g.connect("map", "imu", id), Err(Error::FrameHasParent));
        g.connect("map", "odom", id).unwrap();
        assert!(g.transform("map", "imu").is_ok());
        g.add_root("bare", None).unwrap();
        assert_eq!(
            g.add_axes_frame("bare_optical", "bare", AxisConvention::RDF),
            Err(Error::MissingAxes)
        );
        assert_eq!(
            g.add_axes_frame("unity", "imu", AxisConvention::RUF),
            Err(Error::HandednessMismatch)
        );
        assert_eq!(
            g.add_axes_frame("enu", "imu", AxisConvention::ENU),
            Err(Error::AlphabetMismatch)
        );
        let nan = RigidTransform::from_translation(Vec3::new(f64::NAN, 0.0, 0.0));
        assert_eq!(g.add_frame("n", "map", nan, None), Err(Error::NonFinite));
    }
}
