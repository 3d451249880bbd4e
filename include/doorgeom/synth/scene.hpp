// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Synthetic indoor scenes: the scene model and the builders that put walls, doors, skirting,
/// distractors and furniture into it.
///
/// Units are metres and radians. The world frame follows REP 103: x forward along a corridor,
/// y to the left, z up, the floor is z = 0. Every solid is an oriented box (`box`); thin things
/// (posters, glass) are boxes a few millimetres thick, so a single exact ray-box test renders
/// everything. Builders also record what the ground truth needs: each door's doorway, leaf,
/// hinge and handle (`door_model`), each distractor's outline (`distractor_model`), each
/// articulated furniture part (`part_model`) and the visible feature edges (`feature_edge`) from
/// which render.hpp derives ground-truth line segments.
///
/// A wall is built in its own frame (`wall_frame`): u along the wall, n its front normal (towards
/// the viewer's side), z up; the wall body spans n in [-thickness, 0]. Openings (doorways,
/// windows, niches) are cut as rectangles in (u, z).
///
/// Door sizes follow DIN 18101: leaf widths 0.61, 0.735, 0.86, 0.985, 1.11 m and heights 1.985,
/// 2.11 m; the wall opening is the leaf plus 7.5 mm gaps at the sides and 10 mm at top and bottom
/// plus the frame's jamb linings (so the clear opening is 0.625 ... 1.125 m by 2.005 / 2.13 m, the
/// standard's nominal sizes). Table I of door-leaf-detection-3d-sensor gives the handle height
/// (d_floor = 1.05 m) used as default.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/plane.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom::synth {

using vec2d = vec2<double>;
using vec3d = vec3<double>;
using mat3d = mat3<double>;
using isometry3d = isometry3<double>;

/// Per-pixel class label (the `label` image holds these values).
enum class surface_class : std::uint8_t {
  none = 0,  ///< no surface hit (never happens inside closed scenes)
  wall = 1,
  floor = 2,
  ceiling = 3,
  door_leaf = 4,
  door_frame = 5,
  handle = 6,
  glass = 7,
  skirting = 8,
  distractor = 9,
  furniture = 10,  ///< carcass of a piece of furniture
  furniture_door = 11,
  furniture_drawer = 12,
  light = 13,    ///< ceiling light tube
  outside = 14,  ///< what is seen through a window
  person = 15,   ///< a person in the scene (the demonstrator of teaching-doors-drawers-ddd §IV)
};

/// Name of a class as used in the JSON ground truth.
inline const char* to_string(surface_class c) noexcept {
  switch (c) {
    case surface_class::none:
      return "none";
    case surface_class::wall:
      return "wall";
    case surface_class::floor:
      return "floor";
    case surface_class::ceiling:
      return "ceiling";
    case surface_class::door_leaf:
      return "door_leaf";
    case surface_class::door_frame:
      return "door_frame";
    case surface_class::handle:
      return "handle";
    case surface_class::glass:
      return "glass";
    case surface_class::skirting:
      return "skirting";
    case surface_class::distractor:
      return "distractor";
    case surface_class::furniture:
      return "furniture";
    case surface_class::furniture_door:
      return "furniture_door";
    case surface_class::furniture_drawer:
      return "furniture_drawer";
    case surface_class::light:
      return "light";
    case surface_class::outside:
      return "outside";
    case surface_class::person:
      return "person";
  }
  return "none";
}

/// Linear RGB reflectance (albedo) or radiance, each channel in [0, 1].
struct colour {
  double r = 0.5;  ///< red
  double g = 0.5;  ///< green
  double b = 0.5;  ///< blue
};

/// How a surface reflects light (and how depth sensors see it, see sensors.hpp).
enum class finish : std::uint8_t {
  matte,     ///< Lambertian
  glossy,    ///< Lambertian plus a weak highlight (painted doors, laminate)
  metal,     ///< strong highlight; structured light loses it (door-leaf-detection-3d-sensor §V)
  glass,     ///< transparent pane: the image blends what lies behind; no structured-light depth
  emissive,  ///< light source: shows its albedo as radiance
};

struct material {
  colour albedo;                ///< reflectance (radiance for emissive)
  finish kind = finish::matte;  ///< reflection model
  double texture = 0.0;         ///< amplitude of procedural value noise on the albedo, 0 = flat
  double texture_scale = 0.05;  ///< lattice spacing of that noise, m
};

/// An oriented solid box: the set T_world_box * [-half, half]. Its box frame's axes are the
/// box's edge directions.
struct box {
  isometry3d T_world_box = isometry3d::Identity();  ///< pose of the box centre
  vec3d half = vec3d(0.5, 0.5, 0.5);                ///< half extents along the box axes, m
  int material = 0;                                 ///< index into scene::materials
  surface_class cls = surface_class::wall;          ///< per-pixel class
  int instance = 0;                                 ///< object id (0 = scenery)
};

/// What a ground-truth line segment belongs to.
enum class edge_kind : std::uint8_t {
  door_frame_outer,  ///< outline of the frame (casing) on the wall face
  door_frame_inner,  ///< the clear opening's edges (doorway)
  door_leaf,         ///< leaf outline
  glass,             ///< outline of a glass inlay
  handle,            ///< outline of the handle's rose/plate
  skirting,          ///< top and bottom lines of the skirting board, end lines at doorways
  wall_junction,     ///< wall-floor, wall-ceiling and wall-wall corners
  distractor,        ///< outline of a door-like distractor
  window,            ///< window opening
  furniture,         ///< outline of furniture carcass and fronts
};

inline const char* to_string(edge_kind k) noexcept {
  switch (k) {
    case edge_kind::door_frame_outer:
      return "door_frame_outer";
    case edge_kind::door_frame_inner:
      return "door_frame_inner";
    case edge_kind::door_leaf:
      return "door_leaf";
    case edge_kind::glass:
      return "glass";
    case edge_kind::handle:
      return "handle";
    case edge_kind::skirting:
      return "skirting";
    case edge_kind::wall_junction:
      return "wall_junction";
    case edge_kind::distractor:
      return "distractor";
    case edge_kind::window:
      return "window";
    case edge_kind::furniture:
      return "furniture";
  }
  return "none";
}

/// A 3-D edge that shows as an intensity edge where it is seen: a crease or silhouette of a box,
/// or a material boundary on one face. It is a ground-truth segment candidate when at least one
/// of its adjacent faces (normals n1, n2; n2 = 0 for a boundary on a single face) faces the
/// camera; occlusion is tested by ray casting (render.hpp).
struct feature_edge {
  vec3d a = vec3d::Zero();   ///< first end, world frame
  vec3d b = vec3d::Zero();   ///< second end, world frame
  vec3d n1 = vec3d::Zero();  ///< outward normal of one adjacent face
  vec3d n2 = vec3d::Zero();  ///< outward normal of the other adjacent face, or zero
  edge_kind kind = edge_kind::door_leaf;
  int instance = 0;  ///< object the edge belongs to
};

enum class handle_kind : std::uint8_t { none, lever, knob };
enum class hinge_side : std::uint8_t { left, right };  ///< seen from the wall's front side

inline const char* to_string(handle_kind k) noexcept {
  return k == handle_kind::lever ? "lever" : (k == handle_kind::knob ? "knob" : "none");
}

/// DIN 18101 leaf widths (m).
inline constexpr std::array<double, 5> din18101_leaf_widths{{0.61, 0.735, 0.86, 0.985, 1.11}};
/// DIN 18101 leaf heights (m).
inline constexpr std::array<double, 2> din18101_leaf_heights{{1.985, 2.11}};

/// A door in a wall. Defaults: the commonest DIN 18101 size, a closed leaf flush with the wall,
/// a lever handle at Table I's height.
struct door_spec {
  double leaf_width = 0.86;      ///< leaf width, m (DIN 18101)
  double leaf_height = 1.985;    ///< leaf height, m (DIN 18101)
  double leaf_thickness = 0.04;  ///< m
  double side_gap = 0.0075;      ///< gap between leaf and jamb at each side, m
  double top_gap = 0.01;         ///< gap above the leaf, m
  double bottom_gap = 0.01;      ///< gap under the leaf, m
  double recess = 0.0;    ///< closed leaf's front face behind the wall's front face, m (0 ... 0.15)
  bool has_frame = true;  ///< jamb linings and casings; false: bare opening
  bool has_leaf = true;   ///< false: an empty doorway
  double jamb_thickness = 0.02;         ///< lining thickness, m
  double casing_width = 0.06;           ///< width of the frame face on the wall, m
  double casing_depth = 0.012;          ///< how far the frame face stands proud of the wall, m
  hinge_side hinge = hinge_side::left;  ///< hinge side seen from the front
  int opens_towards = -1;               ///< +1: leaf swings to the front side, -1: to the back side
  double angle = 0.0;                   ///< opening angle theta >= 0, rad (0 = closed)
  handle_kind handle = handle_kind::lever;
  double handle_height = 1.05;  ///< handle above the floor, m (Table I, d_floor)
  double handle_inset = 0.065;  ///< handle centre from the latch edge, m
  bool glass = false;           ///< glass inlay in the leaf
  std::array<double, 4> glass_rect{
      {0.2, 0.45, 0.8, 0.9}};  ///< inlay (u0, v0, u1, v1) as fractions of leaf width/height
  material leaf_material{{0.55, 0.38, 0.22}, finish::glossy, 0.06, 0.03};
  material frame_material{{0.85, 0.85, 0.82}, finish::glossy, 0.0, 0.05};
  material handle_material{{0.8, 0.8, 0.82}, finish::metal, 0.0, 0.05};
  material glass_material{{0.7, 0.8, 0.85}, finish::glass, 0.0, 0.05};
};

/// A rectangular opening in a wall, in wall coordinates (u along the wall, z up).
struct wall_opening {
  double u0 = 0, u1 = 0;    ///< extent along the wall, m
  double z0 = 0, z1 = 0;    ///< extent in height, m
  double niche = -1;        ///< < 0: through the wall; >= 0: a niche this deep (m) with an infill
  int infill_material = 0;  ///< material of the niche's back (niche >= 0)
  int instance = 0;         ///< object whose class the infill takes
  surface_class infill_class = surface_class::wall;
};

/// A straight wall: its frame and size.
struct wall_frame {
  vec3d origin = vec3d::Zero();  ///< start of the wall's front face at floor level
  vec3d u = vec3d::UnitX();      ///< unit direction along the wall
  vec3d n = vec3d::UnitY();      ///< unit front normal (horizontal)
  double length = 5.0;           ///< m
  double height = 2.7;           ///< m
  double thickness = 0.15;       ///< m
  /// World point at wall coordinates (u, n, z).
  vec3d at(double su, double sn, double sz) const {
    return origin + su * u + sn * n + sz * vec3d::UnitZ();
  }
  /// Rotation whose columns are u, n, z (wall frame to world).
  mat3d rotation() const {
    mat3d R;
    R.col(0) = u;
    R.col(1) = n;
    R.col(2) = vec3d::UnitZ();
    return R;
  }
};

/// Ground truth of a door as built (world frame); render.hpp projects it per frame.
struct door_model {
  int instance = 0;
  door_spec spec;
  wall_frame wall;
  double centre_u = 0;  ///< opening centre along the wall, m
  std::array<vec3d, 4>
      doorway{};  ///< clear opening on the wall's front plane: bl, br, tr, tl (seen from the front)
  std::array<vec3d, 4>
      frame_outline{};                ///< outer casing outline on the casing face (bl, br, tr, tl)
  std::array<vec3d, 4> leaf_front{};  ///< leaf front-face corners in its current pose (bl, br, tr,
                                      ///< tl in the closed pose)
  isometry3d T_world_leaf =
      isometry3d::Identity();  ///< leaf box centre; x = normal (thickness), y = width, z = height
  vec3d leaf_size = vec3d::Zero();   ///< (thickness, width, height), m
  vec3d axis_point = vec3d::Zero();  ///< a point on the hinge axis (at floor level)
  vec3d axis_direction = vec3d::UnitZ();
  double signed_angle = 0;  ///< rotation about +z of the leaf from closed, rad
  bool has_handle_box = false;
  isometry3d T_world_handle = isometry3d::Identity();  ///< front handle bounding box centre
  vec3d handle_size = vec3d::Zero();  ///< its size (x = normal, y = along leaf width, z = up)
};

/// Kinds of door-like distractors (negatives).
enum class distractor_kind : std::uint8_t {
  fire_cabinet,
  poster,
  painting,
  window,
  bricked_doorway,
  standing_banner,
  stacked_boxes,
};

inline const char* to_string(distractor_kind k) noexcept {
  switch (k) {
    case distractor_kind::fire_cabinet:
      return "fire_cabinet";
    case distractor_kind::poster:
      return "poster";
    case distractor_kind::painting:
      return "painting";
    case distractor_kind::window:
      return "window";
    case distractor_kind::bricked_doorway:
      return "bricked_doorway";
    case distractor_kind::standing_banner:
      return "standing_banner";
    case distractor_kind::stacked_boxes:
      return "stacked_boxes";
  }
  return "none";
}

struct distractor_model {
  int instance = 0;
  distractor_kind kind = distractor_kind::poster;
  std::array<vec3d, 4> outline{};  ///< front outline (bl, br, tr, tl), world frame
};

/// An articulated furniture part (teaching-doors-drawers-ddd §II): a door panel turning about a
/// revolute joint or a drawer front sliding along a prismatic joint.
struct part_model {
  int instance = 0;
  std::string furniture;  ///< "kitchen_cabinet", "wardrobe", "nightstand", "room_door"
  bool revolute = true;   ///< door (true) or drawer (false)
  isometry3d T_world_panel = isometry3d::Identity();  ///< S_B: panel centre, x = panel normal
                                                      ///< (thickness), z parallel to the joint axis
  vec3d size = vec3d::Zero();                         ///< s = (s_x thickness, s_y, s_z), m
  isometry3d T_world_joint = isometry3d::Identity();  ///< S_A: on the joint axis, z = axis
                                                      ///< (revolute) or x = pull direction (drawer)
  double state = 0;           ///< theta (rad, signed) or drawer extension (m)
  int opening_direction = 1;  ///< o in {-1, 1}
};

/// A person standing in the scene, built of boxes of class surface_class::person (the
/// demonstrator of teaching-doors-drawers-ddd §IV, whose pixels a per-frame mask removes).
struct person_model {
  int instance = 0;
  vec3d hand = vec3d::Zero();  ///< where the reaching hand is (the handle of the moving part), m
  double height = 1.75;        ///< standing height, m
};

/// A point light (light tubes are rows of these).
struct light {
  vec3d position = vec3d(0, 0, 2.6);  ///< m
  double intensity = 1.0;             ///< radiance scale
  double falloff = 2.0;               ///< distance (m) at which the light has fallen to 1/2
};

/// A scene: solids, their materials, the lights and the ground-truth models.
struct scene {
  std::vector<material> materials;
  std::vector<box> boxes;
  std::vector<light> lights;
  std::vector<feature_edge> edges;
  std::vector<door_model> doors;
  std::vector<distractor_model> distractors;
  std::vector<part_model> parts;
  std::vector<person_model> people;  ///< render() writes frame::person_mask when not empty
  double ambient = 0.25;             ///< ambient light level
  double bounce =
      0.3;  ///< light reflected up from the floor onto downward-facing surfaces (ceilings)
  double floor_reflectivity =
      0.0;  ///< mirror reflection of a polished floor (lsd-door-detection §1), 0 ... 1
  int next_instance = 1;

  /// Add a material, return its index.
  int add_material(const material& m) {
    materials.push_back(m);
    return static_cast<int>(materials.size()) - 1;
  }
  /// A fresh object id.
  int new_instance() { return next_instance++; }
};

namespace detail {

/// Box from a rotation (columns = box axes), a centre and half extents.
inline box make_box(const mat3d& R, const vec3d& centre, const vec3d& half, int material_index,
                    surface_class cls, int instance) {
  box b;
  b.T_world_box = make_isometry<double>(R, centre);
  b.half = half.cwiseAbs();
  b.material = material_index;
  b.cls = cls;
  b.instance = instance;
  return b;
}

/// A box in a wall's frame spanning [u0,u1] x [n0,n1] x [z0,z1]; empty extents give no box.
inline void add_wall_box(scene& s, const wall_frame& w, double u0, double u1, double n0, double n1,
                         double z0, double z1, int mat, surface_class cls, int instance) {
  if (!(u1 - u0 > 1e-6) || !(n1 - n0 > 1e-6) || !(z1 - z0 > 1e-6)) return;
  const vec3d c = w.at(0.5 * (u0 + u1), 0.5 * (n0 + n1), 0.5 * (z0 + z1));
  s.boxes.push_back(make_box(w.rotation(), c,
                             vec3d(0.5 * (u1 - u0), 0.5 * (n1 - n0), 0.5 * (z1 - z0)), mat, cls,
                             instance));
}

inline void add_edge(scene& s, const vec3d& a, const vec3d& b, const vec3d& n1, const vec3d& n2,
                     edge_kind kind, int instance) {
  feature_edge e;
  e.a = a;
  e.b = b;
  e.n1 = n1;
  e.n2 = n2;
  e.kind = kind;
  e.instance = instance;
  s.edges.push_back(e);
}

/// The 4 edges of the rectangle [u0,u1] x [z0,z1] on the plane n = sn of a wall frame, with the
/// face normal `face` and, per edge (bottom, right, top, left), the normal of the other face.
inline void add_rect_edges(scene& s, const wall_frame& w, double u0, double u1, double z0,
                           double z1, double sn, const vec3d& face,
                           const std::array<vec3d, 4>& other, edge_kind kind, int instance) {
  const vec3d p00 = w.at(u0, sn, z0), p10 = w.at(u1, sn, z0), p11 = w.at(u1, sn, z1),
              p01 = w.at(u0, sn, z1);
  add_edge(s, p00, p10, face, other[0], kind, instance);
  add_edge(s, p10, p11, face, other[1], kind, instance);
  add_edge(s, p11, p01, face, other[2], kind, instance);
  add_edge(s, p01, p00, face, other[3], kind, instance);
}

/// The 12 edges of a box, each with the normals of its two faces.
inline void add_box_edges(scene& s, const box& b, edge_kind kind, int instance) {
  const mat3d R = b.T_world_box.linear();
  const vec3d c = b.T_world_box.translation();
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int s1 = -1; s1 <= 1; s1 += 2)
      for (int s2 = -1; s2 <= 1; s2 += 2) {
        vec3d off = vec3d::Zero();
        off[a1] = s1 * b.half[a1];
        off[a2] = s2 * b.half[a2];
        vec3d pa = off, pb = off;
        pa[axis] = -b.half[axis];
        pb[axis] = b.half[axis];
        add_edge(s, c + R * pa, c + R * pb, double(s1) * R.col(a1), double(s2) * R.col(a2), kind,
                 instance);
      }
  }
}

inline vec3d rotate_z(const vec3d& v, double phi) {
  const double c = std::cos(phi), sn = std::sin(phi);
  return vec3d(c * v.x() - sn * v.y(), sn * v.x() + c * v.y(), v.z());
}

}  // namespace detail

/// A straight wall from `start` to `end` (floor points, z ignored) whose front faces the side of
/// `front_point`.
inline wall_frame make_wall(const vec3d& start, const vec3d& end, const vec3d& front_point,
                            double height, double thickness) {
  wall_frame w;
  vec3d d = end - start;
  d.z() = 0;
  DOORGEOM_CHECK(d.norm() > 1e-6, "make_wall: start and end must differ");
  DOORGEOM_CHECK(height > 0 && thickness > 0, "make_wall: height and thickness must be > 0");
  w.origin = vec3d(start.x(), start.y(), 0);
  w.length = d.norm();
  w.u = d / w.length;
  w.n = vec3d(-w.u.y(), w.u.x(), 0);
  vec3d to_front = front_point - w.origin;
  if (w.n.dot(to_front) < 0) {
    // keep (u, n, z) right-handed: flip the direction of travel and restart at the end point
    w.origin = vec3d(end.x(), end.y(), 0);
    w.u = -w.u;
    w.n = vec3d(-w.u.y(), w.u.x(), 0);
  }
  w.height = height;
  w.thickness = thickness;
  return w;
}

/// Build a wall's solid pieces around `openings` (which must not overlap along u) and add the
/// wall-ceiling junction edge of its front face and, when `floor_edge`, the wall-floor junction
/// (pass false where a skirting board covers it: its bottom line is then that edge).
inline void build_wall(scene& s, const wall_frame& w, std::vector<wall_opening> openings, int mat,
                       bool floor_edge = true) {
  std::sort(openings.begin(), openings.end(),
            [](const wall_opening& a, const wall_opening& b) { return a.u0 < b.u0; });
  double u = 0;
  const double t = w.thickness;
  for (const wall_opening& o : openings) {
    DOORGEOM_CHECK(o.u0 >= u - 1e-9 && o.u1 > o.u0 && o.u1 <= w.length + 1e-9,
                   "build_wall: openings must lie in the wall and not overlap");
    DOORGEOM_CHECK(o.z0 >= 0 && o.z1 > o.z0 && o.z1 <= w.height + 1e-9,
                   "build_wall: opening heights must lie in [0, wall height]");
    detail::add_wall_box(s, w, u, o.u0, -t, 0, 0, w.height, mat, surface_class::wall, 0);
    detail::add_wall_box(s, w, o.u0, o.u1, -t, 0, o.z1, w.height, mat, surface_class::wall, 0);
    detail::add_wall_box(s, w, o.u0, o.u1, -t, 0, 0, o.z0, mat, surface_class::wall, 0);
    if (o.niche >= 0)
      detail::add_wall_box(s, w, o.u0, o.u1, -t, -std::min(o.niche, t - 0.005), o.z0, o.z1,
                           o.infill_material, o.infill_class, o.instance);
    u = o.u1;
  }
  detail::add_wall_box(s, w, u, w.length, -t, 0, 0, w.height, mat, surface_class::wall, 0);
  // floor and ceiling junctions of the front face, interrupted by openings reaching them
  const vec3d up = vec3d::UnitZ();
  double a = 0;
  for (const wall_opening& o : openings) {
    if (o.z0 <= 1e-6 && o.niche < 0) {
      if (floor_edge && o.u0 - a > 1e-3)
        detail::add_edge(s, w.at(a, 0, 0), w.at(o.u0, 0, 0), w.n, up, edge_kind::wall_junction, 0);
      a = o.u1;
    }
  }
  if (floor_edge && w.length - a > 1e-3)
    detail::add_edge(s, w.at(a, 0, 0), w.at(w.length, 0, 0), w.n, up, edge_kind::wall_junction, 0);
  detail::add_edge(s, w.at(0, 0, w.height), w.at(w.length, 0, w.height), w.n, -up,
                   edge_kind::wall_junction, 0);
}

/// Floor (class floor) and ceiling slabs covering the rectangle [x0,x1] x [y0,y1].
inline void add_floor_and_ceiling(scene& s, double x0, double x1, double y0, double y1,
                                  double ceiling_height, int floor_mat, int ceiling_mat) {
  const mat3d I = mat3d::Identity();
  s.boxes.push_back(detail::make_box(I, vec3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), -0.05),
                                     vec3d(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.05), floor_mat,
                                     surface_class::floor, 0));
  if (ceiling_height > 0)
    s.boxes.push_back(detail::make_box(
        I, vec3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), ceiling_height + 0.05),
        vec3d(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.05), ceiling_mat, surface_class::ceiling, 0));
}

/// The wall opening a door needs (clear opening plus jamb linings), centred at `centre_u`.
inline wall_opening door_opening(const door_spec& d, double centre_u) {
  const double jt = d.has_frame ? d.jamb_thickness : 0.0;
  const double half = 0.5 * d.leaf_width + d.side_gap + jt;
  wall_opening o;
  o.u0 = centre_u - half;
  o.u1 = centre_u + half;
  o.z0 = 0;
  o.z1 = d.bottom_gap + d.leaf_height + d.top_gap + jt;
  return o;
}

/// Add a door (frame, leaf with handles and glass, ground truth) into an opening made by
/// door_opening(d, centre_u) in wall w. Returns the door's instance id.
inline int add_door(scene& s, const wall_frame& w, const door_spec& d, double centre_u) {
  DOORGEOM_CHECK(d.leaf_width > 0.2 && d.leaf_height > 0.5,
                 "add_door: leaf_width, leaf_height too small");
  DOORGEOM_CHECK(d.recess >= 0 && d.recess + d.leaf_thickness <= w.thickness + 1e-9,
                 "add_door: recess + leaf_thickness must fit in the wall thickness");
  DOORGEOM_CHECK(d.opens_towards == 1 || d.opens_towards == -1,
                 "add_door: opens_towards must be +1 or -1");
  const int id = s.new_instance();
  const int frame_mat = s.add_material(d.frame_material);
  const int leaf_mat = s.add_material(d.leaf_material);
  const int handle_mat = s.add_material(d.handle_material);
  const int glass_mat = s.add_material(d.glass_material);
  const double t = w.thickness;
  const double jt = d.has_frame ? d.jamb_thickness : 0.0;
  const double cu0 = centre_u - 0.5 * d.leaf_width - d.side_gap;  // clear opening
  const double cu1 = centre_u + 0.5 * d.leaf_width + d.side_gap;
  const double ch = d.bottom_gap + d.leaf_height + d.top_gap;
  const vec3d U = w.u, N = w.n, Z = vec3d::UnitZ();

  door_model m;
  m.instance = id;
  m.spec = d;
  m.wall = w;
  m.centre_u = centre_u;
  m.doorway = {w.at(cu0, 0, 0), w.at(cu1, 0, 0), w.at(cu1, 0, ch), w.at(cu0, 0, ch)};
  m.frame_outline = m.doorway;

  if (d.has_frame) {
    // jamb linings through the wall and the head lining
    detail::add_wall_box(s, w, cu0 - jt, cu0, -t, 0, 0, ch, frame_mat, surface_class::door_frame,
                         id);
    detail::add_wall_box(s, w, cu1, cu1 + jt, -t, 0, 0, ch, frame_mat, surface_class::door_frame,
                         id);
    detail::add_wall_box(s, w, cu0 - jt, cu1 + jt, -t, 0, ch, ch + jt, frame_mat,
                         surface_class::door_frame, id);
    // casings on both faces
    const double cw = d.casing_width, cd = d.casing_depth;
    const double ou0 = cu0 - jt - cw, ou1 = cu1 + jt + cw, oh = ch + jt + cw;
    for (int side = 0; side < 2; ++side) {
      const double n0 = side == 0 ? 0.0 : -t - cd, n1 = side == 0 ? cd : -t;
      detail::add_wall_box(s, w, ou0, cu0, n0, n1, 0, oh, frame_mat, surface_class::door_frame, id);
      detail::add_wall_box(s, w, cu1, ou1, n0, n1, 0, oh, frame_mat, surface_class::door_frame, id);
      detail::add_wall_box(s, w, cu0, cu1, n0, n1, ch, oh, frame_mat, surface_class::door_frame,
                           id);
      const double face_n = side == 0 ? cd : -t - cd;
      const vec3d fn = side == 0 ? N : vec3d(-N);
      // outer outline: left, top, right of the casing face (bottom stands on the floor)
      detail::add_edge(s, w.at(ou0, face_n, 0), w.at(ou0, face_n, oh), fn, -U,
                       edge_kind::door_frame_outer, id);
      detail::add_edge(s, w.at(ou0, face_n, oh), w.at(ou1, face_n, oh), fn, Z,
                       edge_kind::door_frame_outer, id);
      detail::add_edge(s, w.at(ou1, face_n, oh), w.at(ou1, face_n, 0), fn, U,
                       edge_kind::door_frame_outer, id);
      // where the casing's sides and top meet the wall (seen when those faces are)
      const double wall_n = side == 0 ? 0.0 : -t;
      detail::add_edge(s, w.at(ou0, wall_n, 0), w.at(ou0, wall_n, oh), -U, vec3d::Zero(),
                       edge_kind::door_frame_outer, id);
      detail::add_edge(s, w.at(ou0, wall_n, oh), w.at(ou1, wall_n, oh), Z, vec3d::Zero(),
                       edge_kind::door_frame_outer, id);
      detail::add_edge(s, w.at(ou1, wall_n, oh), w.at(ou1, wall_n, 0), U, vec3d::Zero(),
                       edge_kind::door_frame_outer, id);
      // inner outline = the doorway's edges on the casing face
      detail::add_edge(s, w.at(cu0, face_n, 0), w.at(cu0, face_n, ch), fn, U,
                       edge_kind::door_frame_inner, id);
      detail::add_edge(s, w.at(cu0, face_n, ch), w.at(cu1, face_n, ch), fn, -Z,
                       edge_kind::door_frame_inner, id);
      detail::add_edge(s, w.at(cu1, face_n, ch), w.at(cu1, face_n, 0), fn, -U,
                       edge_kind::door_frame_inner, id);
    }
    m.frame_outline = {w.at(ou0, cd, 0), w.at(ou1, cd, 0), w.at(ou1, cd, oh), w.at(ou0, cd, oh)};
  } else {
    // bare opening: its reveal edges on both faces
    for (int side = 0; side < 2; ++side) {
      const double sn = side == 0 ? 0.0 : -t;
      const vec3d fn = side == 0 ? N : vec3d(-N);
      detail::add_edge(s, w.at(cu0, sn, 0), w.at(cu0, sn, ch), fn, U, edge_kind::door_frame_inner,
                       id);
      detail::add_edge(s, w.at(cu0, sn, ch), w.at(cu1, sn, ch), fn, -Z, edge_kind::door_frame_inner,
                       id);
      detail::add_edge(s, w.at(cu1, sn, ch), w.at(cu1, sn, 0), fn, -U, edge_kind::door_frame_inner,
                       id);
    }
  }

  if (d.has_leaf) {
    // Leaf frame L (closed pose, wall coordinates): hinge edge at lu, leaf extends along
    // `along` (+u for a left hinge) by the width; front face at n = -recess.
    const bool left = d.hinge == hinge_side::left;
    const double lu_hinge = left ? centre_u - 0.5 * d.leaf_width : centre_u + 0.5 * d.leaf_width;
    const double axis_n = d.opens_towards > 0 ? -d.recess : -d.recess - d.leaf_thickness;
    const double phi = d.angle * (left ? 1.0 : -1.0) * double(d.opens_towards);
    const vec3d axis_w = w.at(lu_hinge, axis_n, 0);
    const mat3d Rz = Eigen::AngleAxisd(phi, Z).toRotationMatrix();
    auto place = [&](const vec3d& p_world_closed) -> vec3d {
      return axis_w + Rz * (p_world_closed - axis_w);
    };
    const mat3d Rw = w.rotation();
    const mat3d R_leaf = Rz * Rw;  // leaf axes: u', n', z
    const double z0 = d.bottom_gap, z1 = d.bottom_gap + d.leaf_height;
    const double lu0 = centre_u - 0.5 * d.leaf_width, lu1 = centre_u + 0.5 * d.leaf_width;
    const double n0 = -d.recess - d.leaf_thickness, n1 = -d.recess;
    auto add_leaf_box = [&](double a0, double a1, double b0, double b1, double zz0, double zz1,
                            double m0, double m1, int mat, surface_class cls) {
      if (!(a1 - a0 > 1e-6) || !(b1 - b0 > 1e-6) || !(zz1 - zz0 > 1e-6)) return;
      const vec3d c = place(w.at(0.5 * (a0 + a1), 0.5 * (m0 + m1), 0.5 * (zz0 + zz1)));
      (void)b0;
      (void)b1;
      s.boxes.push_back(detail::make_box(
          R_leaf, c, vec3d(0.5 * (a1 - a0), 0.5 * (m1 - m0), 0.5 * (zz1 - zz0)), mat, cls, id));
    };
    if (d.glass) {
      const double gu0 = lu0 + d.glass_rect[0] * d.leaf_width,
                   gu1 = lu0 + d.glass_rect[2] * d.leaf_width;
      const double gz0 = z0 + d.glass_rect[1] * d.leaf_height,
                   gz1 = z0 + d.glass_rect[3] * d.leaf_height;
      add_leaf_box(lu0, gu0, 0, 1, z0, z1, n0, n1, leaf_mat, surface_class::door_leaf);
      add_leaf_box(gu1, lu1, 0, 1, z0, z1, n0, n1, leaf_mat, surface_class::door_leaf);
      add_leaf_box(gu0, gu1, 0, 1, z0, gz0, n0, n1, leaf_mat, surface_class::door_leaf);
      add_leaf_box(gu0, gu1, 0, 1, gz1, z1, n0, n1, leaf_mat, surface_class::door_leaf);
      const double gm = 0.5 * (n0 + n1);
      add_leaf_box(gu0, gu1, 0, 1, gz0, gz1, gm - 0.003, gm + 0.003, glass_mat,
                   surface_class::glass);
      for (int side = 0; side < 2; ++side) {
        const double sn = side == 0 ? n1 : n0;
        const vec3d fn = Rz * (side == 0 ? N : vec3d(-N));
        const vec3d q00 = place(w.at(gu0, sn, gz0)), q10 = place(w.at(gu1, sn, gz0)),
                    q11 = place(w.at(gu1, sn, gz1)), q01 = place(w.at(gu0, sn, gz1));
        detail::add_edge(s, q00, q10, fn, Rz * Z, edge_kind::glass, id);
        detail::add_edge(s, q10, q11, fn, Rz * (-U), edge_kind::glass, id);
        detail::add_edge(s, q11, q01, fn, Rz * (-Z), edge_kind::glass, id);
        detail::add_edge(s, q01, q00, fn, Rz * U, edge_kind::glass, id);
      }
    } else {
      add_leaf_box(lu0, lu1, 0, 1, z0, z1, n0, n1, leaf_mat, surface_class::door_leaf);
    }
    // the whole leaf box (for edges and ground truth)
    box whole =
        detail::make_box(R_leaf, place(w.at(centre_u, 0.5 * (n0 + n1), 0.5 * (z0 + z1))),
                         vec3d(0.5 * d.leaf_width, 0.5 * d.leaf_thickness, 0.5 * d.leaf_height),
                         leaf_mat, surface_class::door_leaf, id);
    detail::add_box_edges(s, whole, edge_kind::door_leaf, id);
    m.leaf_front = {place(w.at(lu0, n1, z0)), place(w.at(lu1, n1, z0)), place(w.at(lu1, n1, z1)),
                    place(w.at(lu0, n1, z1))};
    mat3d R_gt;  // x = leaf normal (front), y = along width (u'), z = up
    R_gt.col(0) = Rz * N;
    R_gt.col(1) = Rz * U;
    R_gt.col(2) = Z;
    m.T_world_leaf = make_isometry<double>(R_gt, whole.T_world_box.translation());
    m.leaf_size = vec3d(d.leaf_thickness, d.leaf_width, d.leaf_height);
    m.axis_point = axis_w;
    m.axis_direction = Z;
    m.signed_angle = phi;

    if (d.handle != handle_kind::none) {
      const double hu = left ? lu1 - d.handle_inset : lu0 + d.handle_inset;
      const double toward_hinge = left ? -1.0 : 1.0;
      bool first = true;
      for (int side = 0; side < 2; ++side) {
        const double face = side == 0 ? n1 : n0;
        const double out = side == 0 ? 1.0 : -1.0;
        // rose / back plate
        const double pw = d.handle == handle_kind::knob ? 0.055 : 0.045;
        const double ph = d.handle == handle_kind::knob ? 0.055 : 0.17;
        const double pz = d.handle == handle_kind::knob ? d.handle_height : d.handle_height - 0.045;
        add_leaf_box(hu - 0.5 * pw, hu + 0.5 * pw, 0, 1, pz - 0.5 * ph, pz + 0.5 * ph,
                     side == 0 ? face : face - 0.008, side == 0 ? face + 0.008 : face, handle_mat,
                     surface_class::handle);
        double hx0, hx1, hn0, hn1, hz0, hz1;
        if (d.handle == handle_kind::knob) {
          hx0 = hu - 0.028;
          hx1 = hu + 0.028;
          hz0 = d.handle_height - 0.028;
          hz1 = d.handle_height + 0.028;
          hn0 = out > 0 ? face + 0.008 : face - 0.065;
          hn1 = out > 0 ? face + 0.065 : face - 0.008;
        } else {
          const double lx = hu + toward_hinge * 0.12;
          hx0 = std::min(hu - 0.011, lx);
          hx1 = std::max(hu + 0.011, lx);
          hz0 = d.handle_height - 0.011;
          hz1 = d.handle_height + 0.011;
          hn0 = out > 0 ? face + 0.045 : face - 0.067;
          hn1 = out > 0 ? face + 0.067 : face - 0.045;
          // neck from the rose to the lever
          add_leaf_box(hu - 0.01, hu + 0.01, 0, 1, hz0 + 0.001, hz1 - 0.001,
                       out > 0 ? face + 0.008 : face - 0.045, out > 0 ? face + 0.045 : face - 0.008,
                       handle_mat, surface_class::handle);
        }
        add_leaf_box(hx0, hx1, 0, 1, hz0, hz1, hn0, hn1, handle_mat, surface_class::handle);
        // plate outline edges
        const vec3d fn = Rz * (out > 0 ? N : vec3d(-N));
        const double pf = out > 0 ? face + 0.008 : face - 0.008;
        const vec3d q00 = place(w.at(hu - 0.5 * pw, pf, pz - 0.5 * ph)),
                    q10 = place(w.at(hu + 0.5 * pw, pf, pz - 0.5 * ph)),
                    q11 = place(w.at(hu + 0.5 * pw, pf, pz + 0.5 * ph)),
                    q01 = place(w.at(hu - 0.5 * pw, pf, pz + 0.5 * ph));
        detail::add_edge(s, q00, q10, fn, Rz * (-Z), edge_kind::handle, id);
        detail::add_edge(s, q10, q11, fn, Rz * U, edge_kind::handle, id);
        detail::add_edge(s, q11, q01, fn, Rz * Z, edge_kind::handle, id);
        detail::add_edge(s, q01, q00, fn, Rz * (-U), edge_kind::handle, id);
        if (first) {
          // bounding box of the front handle set (plate + grip)
          const double bx0 = std::min(hu - 0.5 * pw, hx0), bx1 = std::max(hu + 0.5 * pw, hx1);
          const double bz0 = std::min(pz - 0.5 * ph, hz0), bz1 = std::max(pz + 0.5 * ph, hz1);
          const double bn0 = face, bn1 = hn1;
          mat3d Rh;
          Rh.col(0) = Rz * N;
          Rh.col(1) = Rz * U;
          Rh.col(2) = Z;
          m.T_world_handle = make_isometry<double>(
              Rh, place(w.at(0.5 * (bx0 + bx1), 0.5 * (bn0 + bn1), 0.5 * (bz0 + bz1))));
          m.handle_size = vec3d(bn1 - bn0, bx1 - bx0, bz1 - bz0);
          m.has_handle_box = true;
          first = false;
        }
      }
    }
  }
  s.doors.push_back(m);
  return id;
}

/// A skirting board along a wall's front face from u = 0 to the wall's length, interrupted by
/// `gaps` (u intervals, e.g. doorways including their casings) - the cue of
/// lsd-door-detection-indoor-vehicle §3.1 (skirting lines SL, SR end at a door's vertical lines).
inline void add_skirting(scene& s, const wall_frame& w, double height, double depth, int mat,
                         std::vector<std::array<double, 2>> gaps) {
  std::sort(gaps.begin(), gaps.end());
  std::vector<std::array<double, 2>> runs;
  double a = 0;
  for (const auto& g : gaps) {
    if (g[0] > a + 1e-3) runs.push_back({a, g[0]});
    a = std::max(a, g[1]);
  }
  if (w.length > a + 1e-3) runs.push_back({a, w.length});
  const vec3d U = w.u, N = w.n, Z = vec3d::UnitZ();
  for (const auto& r : runs) {
    detail::add_wall_box(s, w, r[0], r[1], 0, depth, 0, height, mat, surface_class::skirting, 0);
    detail::add_edge(s, w.at(r[0], depth, height), w.at(r[1], depth, height), N, Z,
                     edge_kind::skirting, 0);
    detail::add_edge(s, w.at(r[0], depth, 0), w.at(r[1], depth, 0), N, -Z, edge_kind::skirting, 0);
    // back of the top face, where it meets the wall (seen from above)
    detail::add_edge(s, w.at(r[0], 0, height), w.at(r[1], 0, height), Z, vec3d::Zero(),
                     edge_kind::skirting, 0);
    if (r[0] > 1e-3)
      detail::add_edge(s, w.at(r[0], depth, 0), w.at(r[0], depth, height), N, -U,
                       edge_kind::skirting, 0);
    if (r[1] < w.length - 1e-3)
      detail::add_edge(s, w.at(r[1], depth, 0), w.at(r[1], depth, height), N, U,
                       edge_kind::skirting, 0);
  }
}

/// A flat rectangle mounted on a wall's front face: [u0,u1] x [z0,z1], standing `proud` in front
/// of it; with edges of its front face. Returns nothing; used by the distractor builders.
inline void add_wall_panel(scene& s, const wall_frame& w, double u0, double u1, double z0,
                           double z1, double n0, double proud, int mat, surface_class cls,
                           int instance, edge_kind kind, bool edges = true) {
  detail::add_wall_box(s, w, u0, u1, n0, n0 + proud, z0, z1, mat, cls, instance);
  if (!edges) return;
  const std::array<vec3d, 4> sides{vec3d(-vec3d::UnitZ()), w.u, vec3d::UnitZ(), vec3d(-w.u)};
  detail::add_rect_edges(s, w, u0, u1, z0, z1, n0 + proud, w.n, sides, kind, instance);
  if (proud > 0.004) {
    // where the side faces meet what the panel is mounted on (seen when a side face is)
    const vec3d p00 = w.at(u0, n0, z0), p10 = w.at(u1, n0, z0), p11 = w.at(u1, n0, z1),
                p01 = w.at(u0, n0, z1);
    detail::add_edge(s, p00, p10, sides[0], vec3d::Zero(), kind, instance);
    detail::add_edge(s, p10, p11, sides[1], vec3d::Zero(), kind, instance);
    detail::add_edge(s, p11, p01, sides[2], vec3d::Zero(), kind, instance);
    detail::add_edge(s, p01, p00, sides[3], vec3d::Zero(), kind, instance);
  }
}

/// Door-like distractor on (or in front of) a wall, centred at `centre_u`. The colours come from
/// `rng_values` (three numbers in [0, 1)) so that callers control the randomness. Returns the
/// instance id. Windows and bricked-up doorways need openings: use `distractor_opening` first
/// and pass its `instance` here.
inline int add_distractor(scene& s, const wall_frame& w, distractor_kind kind, double centre_u,
                          double width, double height, double bottom, std::array<double, 3> rv,
                          int instance = 0) {
  const int id = instance > 0 ? instance : s.new_instance();
  distractor_model dm;
  dm.instance = id;
  dm.kind = kind;
  const double u0 = centre_u - 0.5 * width, u1 = centre_u + 0.5 * width;
  const double z0 = bottom, z1 = bottom + height;
  double front_n = 0;
  switch (kind) {
    case distractor_kind::fire_cabinet: {
      const int red =
          s.add_material({{0.65 + 0.2 * rv[0], 0.08, 0.06}, finish::glossy, 0.02, 0.05});
      const int glass = s.add_material({{0.55, 0.62, 0.65}, finish::glossy, 0.0, 0.05});
      const int metal = s.add_material({{0.8, 0.8, 0.8}, finish::metal, 0.0, 0.05});
      const double proud = 0.02 + 0.04 * rv[1];
      add_wall_panel(s, w, u0, u1, z0, z1, 0, proud, red, surface_class::distractor, id,
                     edge_kind::distractor);
      // glazed viewing window and a latch
      add_wall_panel(s, w, u0 + 0.12 * width, u1 - 0.12 * width, z0 + 0.45 * height,
                     z1 - 0.1 * height, proud, 0.002, glass, surface_class::distractor, id,
                     edge_kind::distractor);
      add_wall_panel(s, w, u1 - 0.1 * width - 0.02, u1 - 0.1 * width, z0 + 0.4 * height - 0.05,
                     z0 + 0.4 * height + 0.05, proud, 0.01, metal, surface_class::distractor, id,
                     edge_kind::distractor, false);
      front_n = proud;
      break;
    }
    case distractor_kind::poster:
    case distractor_kind::standing_banner: {
      const bool banner = kind == distractor_kind::standing_banner;
      const int bg = s.add_material(
          {{0.3 + 0.6 * rv[0], 0.3 + 0.6 * rv[1], 0.3 + 0.6 * rv[2]}, finish::matte, 0.0, 0.05});
      const int fg = s.add_material(
          {{0.9 - 0.7 * rv[2], 0.2 + 0.5 * rv[0], 0.8 - 0.6 * rv[1]}, finish::matte, 0.0, 0.05});
      const double n0 = banner ? 0.25 + 0.2 * rv[1] : 0.0;
      const double proud = banner ? 0.01 : 0.002;
      add_wall_panel(s, w, u0, u1, z0, z1, n0, proud, bg, surface_class::distractor, id,
                     edge_kind::distractor);
      // a headline block and a picture block
      add_wall_panel(s, w, u0 + 0.1 * width, u1 - 0.1 * width, z1 - 0.25 * height,
                     z1 - 0.08 * height, n0 + proud, 0.001, fg, surface_class::distractor, id,
                     edge_kind::distractor);
      add_wall_panel(s, w, u0 + 0.15 * width, u1 - 0.15 * width, z0 + 0.2 * height,
                     z0 + 0.6 * height, n0 + proud, 0.001, fg, surface_class::distractor, id,
                     edge_kind::distractor);
      if (banner) {
        const int foot = s.add_material({{0.2, 0.2, 0.22}, finish::metal, 0.0, 0.05});
        detail::add_wall_box(s, w, u0 - 0.02, u1 + 0.02, n0 - 0.12, n0 + 0.14, 0,
                             std::max(0.02, z0), foot, surface_class::distractor, id);
      }
      front_n = n0 + proud;
      break;
    }
    case distractor_kind::painting: {
      const int frame =
          s.add_material({{0.35 + 0.3 * rv[0], 0.25, 0.12}, finish::glossy, 0.05, 0.02});
      const int canvas = s.add_material(
          {{0.2 + 0.6 * rv[1], 0.4 + 0.4 * rv[2], 0.3 + 0.3 * rv[0]}, finish::matte, 0.25, 0.04});
      const double fw = 0.05;
      add_wall_panel(s, w, u0, u1, z0, z1, 0, 0.03, frame, surface_class::distractor, id,
                     edge_kind::distractor);
      add_wall_panel(s, w, u0 + fw, u1 - fw, z0 + fw, z1 - fw, 0.03, 0.002, canvas,
                     surface_class::distractor, id, edge_kind::distractor);
      front_n = 0.03;
      break;
    }
    case distractor_kind::window:
    case distractor_kind::bricked_doorway: {
      // the opening itself was cut by build_wall (distractor_opening); add reveal edges
      const vec3d U = w.u, Z = vec3d::UnitZ();
      const edge_kind ek =
          kind == distractor_kind::window ? edge_kind::window : edge_kind::distractor;
      detail::add_rect_edges(s, w, u0, u1, z0, z1, 0, w.n, {Z, vec3d(-U), vec3d(-Z), U}, ek, id);
      if (kind == distractor_kind::window) {
        const int frame = s.add_material({{0.9, 0.9, 0.9}, finish::glossy, 0.0, 0.05});
        const int glass = s.add_material({{0.75, 0.82, 0.9}, finish::glass, 0.0, 0.05});
        const double fn = -0.5 * w.thickness;
        const double fw = 0.05;
        detail::add_wall_box(s, w, u0, u1, fn - 0.03, fn + 0.03, z0, z0 + fw, frame,
                             surface_class::distractor, id);
        detail::add_wall_box(s, w, u0, u1, fn - 0.03, fn + 0.03, z1 - fw, z1, frame,
                             surface_class::distractor, id);
        detail::add_wall_box(s, w, u0, u0 + fw, fn - 0.03, fn + 0.03, z0 + fw, z1 - fw, frame,
                             surface_class::distractor, id);
        detail::add_wall_box(s, w, u1 - fw, u1, fn - 0.03, fn + 0.03, z0 + fw, z1 - fw, frame,
                             surface_class::distractor, id);
        detail::add_wall_box(s, w, 0.5 * (u0 + u1) - 0.5 * fw, 0.5 * (u0 + u1) + 0.5 * fw,
                             fn - 0.03, fn + 0.03, z0 + fw, z1 - fw, frame,
                             surface_class::distractor, id);
        detail::add_wall_box(s, w, u0 + fw, u1 - fw, fn - 0.003, fn + 0.003, z0 + fw, z1 - fw,
                             glass, surface_class::glass, id);
        // sill
        detail::add_wall_box(s, w, u0 - 0.05, u1 + 0.05, 0, 0.04, z0 - 0.03, z0, frame,
                             surface_class::distractor, id);
        // the bright outside behind the window
        const int sky = s.add_material({{0.85, 0.9, 1.0}, finish::emissive, 0.0, 0.05});
        detail::add_wall_box(s, w, u0 - 3, u1 + 3, -w.thickness - 3.05, -w.thickness - 3.0, -1,
                             z1 + 3, sky, surface_class::outside, id);
      }
      front_n = 0;
      break;
    }
    case distractor_kind::stacked_boxes: {
      const int n_boxes = 2 + static_cast<int>(rv[0] * 2.99);
      double z = 0;
      const double depth = 0.35 + 0.2 * rv[1];
      for (int i = 0; i < n_boxes; ++i) {
        const double bw = width * (1.0 - 0.12 * i * rv[2]);
        const double bh = height / n_boxes;
        const double shift = (i % 2 == 0 ? 1 : -1) * 0.04 * rv[1];
        const int card =
            s.add_material({{0.6 + 0.1 * rv[2], 0.45 + 0.05 * i, 0.28}, finish::matte, 0.12, 0.03});
        box b = detail::make_box(
            w.rotation(), w.at(centre_u + shift, 0.05 + 0.5 * depth, z + 0.5 * bh),
            vec3d(0.5 * bw, 0.5 * depth, 0.5 * bh), card, surface_class::distractor, id);
        s.boxes.push_back(b);
        detail::add_box_edges(s, b, edge_kind::distractor, id);
        z += bh;
      }
      front_n = 0.05 + depth;
      break;
    }
  }
  dm.outline = {w.at(u0, front_n, z0), w.at(u1, front_n, z0), w.at(u1, front_n, z1),
                w.at(u0, front_n, z1)};
  s.distractors.push_back(dm);
  return id;
}

/// The wall opening a window (through) or a bricked-up doorway (a niche with a brick infill)
/// needs; pass it to build_wall together with the door openings.
inline wall_opening distractor_opening(scene& s, distractor_kind kind, double centre_u,
                                       double width, double height, double bottom,
                                       double niche_depth = 0.03) {
  wall_opening o;
  o.u0 = centre_u - 0.5 * width;
  o.u1 = centre_u + 0.5 * width;
  o.z0 = bottom;
  o.z1 = bottom + height;
  if (kind == distractor_kind::bricked_doorway) {
    o.niche = niche_depth;
    o.infill_material = s.add_material({{0.62, 0.36, 0.28}, finish::matte, 0.35, 0.06});
    o.infill_class = surface_class::distractor;
  }
  o.instance = s.new_instance();  // pass to add_distractor
  return o;
}

/// Light tubes along a line at the ceiling: `count` point lights from `a` to `b`, each with a
/// visible emissive fixture.
inline void add_light_tubes(scene& s, const vec3d& a, const vec3d& b, int count, double intensity,
                            double falloff, bool fixtures = true) {
  const int mat = s.add_material({{1.0, 1.0, 0.97}, finish::emissive, 0.0, 0.05});
  for (int i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.5 : double(i) / double(count - 1);
    const vec3d p = a + f * (b - a);
    light l;
    l.position = p - vec3d(0, 0, 0.05);
    l.intensity = intensity;
    l.falloff = falloff;
    s.lights.push_back(l);
    if (fixtures)
      s.boxes.push_back(detail::make_box(mat3d::Identity(), p - vec3d(0, 0, 0.015),
                                         vec3d(0.6, 0.08, 0.015), mat, surface_class::light, 0));
  }
}

/// Kinds of furniture with articulated parts (teaching-doors-drawers-ddd §VI, Fig. 5).
enum class furniture_kind : std::uint8_t { kitchen_cabinet, wardrobe, nightstand };

inline const char* to_string(furniture_kind k) noexcept {
  return k == furniture_kind::kitchen_cabinet
             ? "kitchen_cabinet"
             : (k == furniture_kind::wardrobe ? "wardrobe" : "nightstand");
}

/// Furniture standing against a wall's front face, centred at `centre_u`: a hollow carcass with
/// overlay door panels (0.018 m thick, the paper's s_x) and drawers. `door_angle` (rad, >= 0)
/// opens the doors, `drawer_extension` (m) pulls the drawers: all of them when `moving_part` < 0,
/// else only part number `moving_part` (doors first, then drawers, in scene::parts order).
/// Returns the instance id of the carcass; each part has its own id (see scene::parts).
inline int add_furniture(scene& s, const wall_frame& w, furniture_kind kind, double centre_u,
                         double door_angle, double drawer_extension, std::array<double, 3> rv,
                         int moving_part = -1) {
  const int id = s.new_instance();
  double W = 0.8, H = 0.9, D = 0.58;
  int doors = 2, drawers = 1;
  if (kind == furniture_kind::wardrobe) {
    W = 1.0 + 0.2 * rv[0];
    H = 1.95 + 0.1 * rv[1];
    D = 0.6;
    doors = 2;
    drawers = 0;
  } else if (kind == furniture_kind::nightstand) {
    W = 0.42 + 0.08 * rv[0];
    H = 0.55 + 0.06 * rv[1];
    D = 0.4;
    doors = 1;
    drawers = 1;
  } else {
    W = 0.8 + 0.4 * rv[0];
    H = 0.86 + 0.04 * rv[1];
  }
  const colour body{0.75 + 0.2 * rv[2], 0.72 + 0.15 * rv[2], 0.65 + 0.1 * rv[0]};
  const int carcass = s.add_material({body, finish::matte, 0.03, 0.04});
  const int inside =
      s.add_material({{body.r * 0.8, body.g * 0.8, body.b * 0.8}, finish::matte, 0.0, 0.05});
  const int front = s.add_material(
      {{0.45 + 0.4 * rv[1], 0.35 + 0.3 * rv[0], 0.3 + 0.2 * rv[2]}, finish::glossy, 0.05, 0.03});
  const int metal = s.add_material({{0.7, 0.7, 0.72}, finish::metal, 0.0, 0.05});
  const double th = 0.018, u0 = centre_u - 0.5 * W, u1 = centre_u + 0.5 * W;
  const double n_back = 0.0, n_front = D;  // carcass spans n in [0, D] in front of the wall
  const surface_class fc = surface_class::furniture;
  // hollow carcass: sides, top, bottom (on a plinth), back, one shelf
  const double plinth = kind == furniture_kind::wardrobe ? 0.06 : 0.08;
  detail::add_wall_box(s, w, u0, u0 + th, n_back, n_front, 0, H, carcass, fc, id);
  detail::add_wall_box(s, w, u1 - th, u1, n_back, n_front, 0, H, carcass, fc, id);
  detail::add_wall_box(s, w, u0 + th, u1 - th, n_back, n_front, H - th, H, carcass, fc, id);
  detail::add_wall_box(s, w, u0 + th, u1 - th, n_back, n_front - 0.04, 0, plinth, carcass, fc, id);
  detail::add_wall_box(s, w, u0 + th, u1 - th, n_back, n_front, plinth, plinth + th, inside, fc,
                       id);
  detail::add_wall_box(s, w, u0 + th, u1 - th, n_back, n_back + 0.008, plinth + th, H - th, inside,
                       fc, id);
  box outline = detail::make_box(w.rotation(), w.at(centre_u, 0.5 * D, 0.5 * H),
                                 vec3d(0.5 * W, 0.5 * D, 0.5 * H), carcass, fc, id);
  detail::add_box_edges(s, outline, edge_kind::furniture, id);
  const double drawer_h = drawers > 0 ? (kind == furniture_kind::nightstand ? 0.16 : 0.18) : 0.0;
  const double door_top = H - th - drawer_h;
  if (door_top - plinth > 0.3)
    detail::add_wall_box(s, w, u0 + th, u1 - th, n_back, n_front - 0.02,
                         plinth + 0.5 * (door_top - plinth),
                         plinth + 0.5 * (door_top - plinth) + th, inside, fc, id);
  const vec3d Z = vec3d::UnitZ();
  const std::string fname = to_string(kind);
  // doors: overlay panels on the carcass front, hinged at the outer sides
  const double gap = 0.003;
  const double dw = (W - gap * (doors + 1)) / doors;
  for (int k = 0; k < doors; ++k) {
    const int pid = s.new_instance();
    const bool left_hinge = doors == 1 ? true : (k == 0);
    const double pu0 = u0 + gap + k * (dw + gap), pu1 = pu0 + dw;
    const double pz0 = plinth + gap, pz1 = door_top - gap;
    const double hinge_u = left_hinge ? pu0 : pu1;
    const double angle_k = (moving_part < 0 || moving_part == k) ? door_angle : 0.0;
    const double phi = angle_k * (left_hinge ? 1.0 : -1.0);  // swings to the front (+n)
    const vec3d axis = w.at(hinge_u, n_front + th, 0);
    const mat3d Rz = Eigen::AngleAxisd(phi, Z).toRotationMatrix();
    const mat3d R = Rz * w.rotation();
    const vec3d c =
        axis + Rz * (w.at(0.5 * (pu0 + pu1), n_front + 0.5 * th, 0.5 * (pz0 + pz1)) - axis);
    box b = detail::make_box(R, c, vec3d(0.5 * dw, 0.5 * th, 0.5 * (pz1 - pz0)), front,
                             surface_class::furniture_door, pid);
    s.boxes.push_back(b);
    detail::add_box_edges(s, b, edge_kind::furniture, pid);
    // bar handle near the free edge
    const double hu = left_hinge ? pu1 - 0.04 : pu0 + 0.04;
    const double hz = kind == furniture_kind::wardrobe
                          ? 1.0
                          : (kind == furniture_kind::nightstand ? pz1 - 0.08 : pz1 - 0.12);
    const vec3d hc = axis + Rz * (w.at(hu, n_front + th + 0.02, hz) - axis);
    s.boxes.push_back(
        detail::make_box(R, hc, vec3d(0.006, 0.02, 0.06), metal, surface_class::handle, pid));
    part_model p;
    p.instance = pid;
    p.furniture = fname;
    p.revolute = true;
    mat3d RB;
    RB.col(0) = Rz * w.n;
    RB.col(1) = Rz * w.u;
    RB.col(2) = Z;
    p.T_world_panel = make_isometry<double>(RB, c);
    p.size = vec3d(th, dw, pz1 - pz0);
    mat3d RA0;  // S_A in the zero state: axes of S_B, origin on the axis at the panel's mid height
    RA0.col(0) = w.n;
    RA0.col(1) = w.u;
    RA0.col(2) = Z;
    p.T_world_joint = make_isometry<double>(RA0, vec3d(axis.x(), axis.y(), c.z()));
    p.state = phi;
    p.opening_direction = left_hinge ? 1 : -1;
    s.parts.push_back(p);
  }
  // drawers: fronts on top, bodies sliding along +n
  for (int k = 0; k < drawers; ++k) {
    const int pid = s.new_instance();
    const double pu0 = u0 + gap, pu1 = u1 - gap;
    const double pz0 = door_top + gap, pz1 = H - th - gap + th;
    const double e = (moving_part < 0 || moving_part == doors + k) ? drawer_extension : 0.0;
    const vec3d c = w.at(0.5 * (pu0 + pu1), n_front + 0.5 * th + e, 0.5 * (pz0 + pz1));
    box b = detail::make_box(w.rotation(), c, vec3d(0.5 * (pu1 - pu0), 0.5 * th, 0.5 * (pz1 - pz0)),
                             front, surface_class::furniture_drawer, pid);
    s.boxes.push_back(b);
    detail::add_box_edges(s, b, edge_kind::furniture, pid);
    // drawer body (sides and bottom as one block behind the front, lower than the front)
    const double body_d = std::min(0.45, D - 0.05);
    detail::add_wall_box(s, w, pu0 + 0.03, pu1 - 0.03, n_front - body_d + e, n_front + e,
                         pz0 + 0.02, pz1 - 0.04, inside, surface_class::furniture_drawer, pid);
    s.boxes.push_back(detail::make_box(
        w.rotation(), w.at(0.5 * (pu0 + pu1), n_front + th + 0.02 + e, 0.5 * (pz0 + pz1)),
        vec3d(0.08, 0.02, 0.006), metal, surface_class::handle, pid));
    part_model p;
    p.instance = pid;
    p.furniture = fname;
    p.revolute = false;
    mat3d RB;
    RB.col(0) = w.n;
    RB.col(1) = w.u;
    RB.col(2) = Z;
    p.T_world_panel = make_isometry<double>(RB, c);
    p.size = vec3d(th, pu1 - pu0, pz1 - pz0);
    p.T_world_joint = make_isometry<double>(RB, c - e * w.n);
    p.state = e;
    p.opening_direction = 1;
    s.parts.push_back(p);
  }
  return id;
}

}  // namespace doorgeom::synth
