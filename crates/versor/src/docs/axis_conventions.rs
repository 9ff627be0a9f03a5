//! # Axis conventions, handedness and frames
//!
//! Which way is "x"? ROS says forward, OpenCV says right, Unity says right but its frames are
//! left-handed, aerospace puts z down. versor names each convention by the physical directions
//! of its `+x`, `+y`, `+z` axes and converts between them exactly. This page has the table of
//! the named conventions with a picture of each, the formulas, what a positive angle means in a
//! left-handed frame, and examples that run as tests. It contains no items.
//!
//! ## Codes and aliases
//!
//! A body code is three letters over `R L U D F B` (right, left, up, down, forward, back), a
//! world code three letters over `E W N S U D` (east, west, north, south, up, down), one letter
//! of each pair: 48 codes each, half of them right-handed ([`AxisConvention::all`]). `FLU` is x
//! forward, y left, z up. Aliases are case-insensitive ([`AxisConvention::parse`]):
//!
//! | alias | code | x | y | z | handedness | used by |
//! | --- | --- | --- | --- | --- | --- | --- |
//! | `ros` | `FLU` | forward | left | up | right | ROS body frames (REP 103) |
//! | `frd` | `FRD` | forward | right | down | right | aerospace bodies (PX4, ArduPilot) |
//! | `opencv`, `ros-optical` | `RDF` | right | down | forward | right | OpenCV, ROS optical frames |
//! | `opengl`, `threejs` | `RUB` | right | up | back | right | OpenGL and three.js cameras (look along -z) |
//! | `unity`, `directx` | `RUF` | right | up | forward | **left** | Unity, DirectX |
//! | `unreal` | `FRU` | forward | right | up | **left** | Unreal Engine |
//! | `gltf` | `LUF` | left | up | forward | right | glTF assets (front +z, right -x) |
//! | `enu` | `ENU` | east | north | up | right | ROS world frames (REP 103) |
//! | `ned` | `NED` | north | east | down | right | aerospace world frames |
//!
//! `versor frames` prints the list and `versor frames CODE` the picture. In each picture up is
//! up, right (east) is right and forward (north) goes into the page, drawn as `/`:
//!
//! FLU: x forward, y left, z up, right-handed (alias ros)
//!
//! ```text
//!              z (U)
//!               |   x (F)
//!               |  /
//!               | /
//!               |/
//! y (L) --------+
//! ```
//!
//! FRD: x forward, y right, z down, right-handed
//!
//! ```text
//!      x (F)
//!     /
//!    /
//!   /
//!  +-------- y (R)
//!  |
//!  |
//!  |
//!  |
//! z (D)
//! ```
//!
//! RDF: x right, y down, z forward, right-handed (alias opencv, ros-optical)
//!
//! ```text
//!      z (F)
//!     /
//!    /
//!   /
//!  +-------- x (R)
//!  |
//!  |
//!  |
//!  |
//! y (D)
//! ```
//!
//! RUB: x right, y up, z back, right-handed (alias opengl, threejs)
//!
//! ```text
//!        y (U)
//!         |
//!         |
//!         |
//!         |
//!         +-------- x (R)
//!        /
//!       /
//!      /
//! z (B)
//! ```
//!
//! RUF: x right, y up, z forward, left-handed (alias unity, directx)
//!
//! ```text
//! y (U)
//!  |   z (F)
//!  |  /
//!  | /
//!  |/
//!  +-------- x (R)
//! ```
//!
//! FRU: x forward, y right, z up, left-handed (alias unreal)
//!
//! ```text
//! z (U)
//!  |   x (F)
//!  |  /
//!  | /
//!  |/
//!  +-------- y (R)
//! ```
//!
//! LUF: x left, y up, z forward, right-handed (alias gltf)
//!
//! ```text
//!              y (U)
//!               |   z (F)
//!               |  /
//!               | /
//!               |/
//! x (L) --------+
//! ```
//!
//! ENU: x east, y north, z up, right-handed
//!
//! ```text
//! z (U)
//!  |   y (N)
//!  |  /
//!  | /
//!  |/
//!  +-------- x (E)
//! ```
//!
//! NED: x north, y east, z down, right-handed
//!
//! ```text
//!      x (N)
//!     /
//!    /
//!   /
//!  +-------- y (E)
//!  |
//!  |
//!  |
//!  |
//! z (D)
//! ```
//!
//! ## Changing convention
//!
//! The basis matrix `C` of a convention ([`AxisConvention::basis`]) has the physical
//! directions of the axes as columns, in the alphabet's reference basis (`FLU` for body codes,
//! `ENU` for world codes). The same physical vector written in convention `a` is, in `b`,
//!
//! `v_b = C_b^T C_a v_a = M v_a`,
//!
//! a signed permutation ([`AxisChange`]): coordinates move and change sign, nothing rounds.
//!
//! ```
//! use versor::{AxisConvention, Vec3};
//! // Unity: right 1, up 2, forward 3. ROS: forward 3, left -1, up 2.
//! let m = AxisConvention::parse("unity")?.change_to(AxisConvention::parse("ros")?)?;
//! assert_eq!(m.vector(Vec3::new(1.0, 2.0, 3.0)), Vec3::new(3.0, -1.0, 2.0));
//! // East 1, north 2, up 3 is north 2, east 1, down -3.
//! let m = AxisConvention::ENU.change_to(AxisConvention::NED)?;
//! assert_eq!(m.vector(Vec3::new(1.0, 2.0, 3.0)), Vec3::new(2.0, 1.0, -3.0));
//! # Ok::<(), versor::Error>(())
//! ```
//!
//! An attitude or a pose `world_from_body` has two conventions, the world's and the body's
//! ([`PoseConvention`], written `WORLD/BODY` or one code for both). Given in `Wa/Ba`, it is in
//! `Wb/Bb` ([`ConventionChange`])
//!
//! `R' = C_Wb^T C_Wa R C_Ba^T C_Bb = M_W R M_B^T`,
//!
//! and the translation becomes `M_W t`. With one code for world and body this is the similarity
//! `R_b = M R_a M^T`. World and body may use different alphabets (REP 103 pairs an ENU world
//! with an FLU body), but each side converts within its own: a world code cannot become a body
//! code ([`Error::AlphabetMismatch`](crate::Error::AlphabetMismatch)), and world and body must
//! change handedness together, or a rotation would become a reflection
//! ([`Error::HandednessMismatch`](crate::Error::HandednessMismatch)).
//!
//! **Exactness.** Rotation matrices, 4x4 matrices, translations and points convert without
//! rounding, and back bit for bit (tested for every pair of the 48 codes). Quaternions convert
//! by a signed permutation of `x y z w` too when world and body change alike (every single-code
//! conversion: Unity to ROS, OpenCV to OpenGL, ...); when the two changes differ by a quarter
//! turn, as ENU/FLU to NED/FRD does, the quaternion is multiplied by that turn's (components
//! `√½`): a few ulps.
//!
//! ```
//! use versor::{EulerConvention, PoseConvention, Quat};
//! // MAVROS: an ENU/FLU attitude to NED/FRD. Yaw 30 degrees (from east, to the left) is heading
//! // 60 degrees (from north, to the right); pitch changes sign (about left vs about right).
//! let c = PoseConvention::parse("enu/flu")?.change_to(PoseConvention::parse("ned/frd")?)?;
//! let zyx = EulerConvention::INTRINSIC_ZYX;
//! let enu = Quat::from_euler(zyx, [30f64.to_radians(), 0.1, 0.2]);
//! let ned = c.convert_quat(enu);
//! let expected = Quat::from_euler(zyx, [60f64.to_radians(), -0.1, 0.2]);
//! assert!(ned.eq_rotation(expected, 1e-15));
//! # Ok::<(), versor::Error>(())
//! ```
//!
//! ## Positive angles in a left-handed frame
//!
//! Quaternions and matrices act on coordinates by the same formulas in every convention, so in
//! a left-handed frame a positive angle turns by the **left-hand rule**: left thumb along the
//! axis, the fingers curl the positive way (clockwise seen from the axis tip). Unity's +90
//! degrees about up (`y`) turns forward (`z`) into right (`x`): clockwise seen from above. In
//! ROS axes the same turn is -90 degrees about `z`, and the conversion is exact:
//!
//! ```
//! use versor::{PoseConvention, Quat};
//! let c = PoseConvention::parse("unity")?.change_to(PoseConvention::parse("ros")?)?;
//! let yaw = Quat::new(0.0, 0.7071067811865476, 0.0, 0.7071067811865476);
//! assert_eq!(c.convert_quat(yaw).to_array(), [0.0, 0.0, -0.7071067811865476, 0.7071067811865476]);
//! # Ok::<(), versor::Error>(())
//! ```
//!
//! The command line does the same: `versor convert --from quat --to quat --from-frame unity
//! --to-frame ros 0 0.7071067811865476 0 0.7071067811865476` prints
//! `0.0 0.0 -0.7071067811865476 0.7071067811865476`.
//!
//! ## Looking at a target
//!
//! [`PoseConvention::look_to`] builds the `world_from_body` attitude whose forward axis (the
//! body code's `F`, wherever it is) points along a direction, with up as close to a given up as
//! possible; [`PoseConvention::look_at`] the pose with the eye as translation, and
//! [`PoseConvention::view_matrix`] its inverse (glam's `look_at_rh` for `RUB`). Parallel or
//! zero directions are named errors.
//!
//! ```
//! use versor::{AxisConvention, PoseConvention, Vec3};
//! let cam = PoseConvention::new(AxisConvention::ENU, AxisConvention::RDF); // OpenCV camera
//! let pose = cam.look_at(Vec3::new(0.0, -5.0, 1.0), Vec3::new(0.0, 0.0, 1.0), Vec3::Z)?;
//! // The image's down (+y) is the world's down.
//! assert!(pose.transform_vector(Vec3::Y).max_abs_diff(-Vec3::Z) < 1e-15);
//! # Ok::<(), versor::Error>(())
//! ```
//!
//! ## Frame trees
//!
//! [`FrameGraph`] (with `alloc`) keeps named frames with their `parent_from_frame` transforms
//! and optional conventions, and answers `target_from_source` for any two frames through their
//! common ancestor; duplicate and unknown names, loops and frames in different trees are named
//! errors. `cargo run -p versor --example robot_frames` has a robot with a camera and an IMU.
//!
//! ```
//! use versor::{AxisConvention, FrameGraph, RigidTransform, Vec3};
//! let mut tf = FrameGraph::new();
//! tf.add_root("base_link", Some(AxisConvention::FLU))?;
//! let mount = RigidTransform::from_translation(Vec3::new(0.2, 0.0, 0.5));
//! tf.add_frame("camera_link", "base_link", mount, Some(AxisConvention::FLU))?;
//! tf.add_axes_frame("camera_optical", "camera_link", AxisConvention::RDF)?;
//! // 2 m along the optical axis is 2.2 m ahead of the base, 0.5 m up.
//! let p = tf.transform("base_link", "camera_optical")?.transform_point(Vec3::new(0.0, 0.0, 2.0));
//! assert!(p.max_abs_diff(Vec3::new(2.2, 0.0, 0.5)) < 1e-15);
//! # Ok::<(), versor::Error>(())
//! ```
//!
//! [`AxisConvention`]: crate::AxisConvention
//! [`AxisConvention::all`]: crate::AxisConvention::all
//! [`AxisConvention::parse`]: crate::AxisConvention::parse
//! [`AxisConvention::basis`]: crate::AxisConvention::basis
//! [`AxisChange`]: crate::AxisChange
//! [`PoseConvention`]: crate::PoseConvention
//! [`ConventionChange`]: crate::ConventionChange
//! [`PoseConvention::look_to`]: crate::PoseConvention::look_to
//! [`PoseConvention::look_at`]: crate::PoseConvention::look_at
//! [`PoseConvention::view_matrix`]: crate::PoseConvention::view_matrix
//! [`FrameGraph`]: crate::FrameGraph
