#include "sim/physics/corridor_solids.h"

#include <algorithm>

namespace corridor::sim::physics {

const char* solidKindName(SolidKind kind) {
  switch (kind) {
    case SolidKind::kFloor:
      return "floor";
    case SolidKind::kWall:
      return "wall";
    case SolidKind::kSkirting:
      return "skirting";
    case SolidKind::kBox:
      return "box";
    case SolidKind::kPillar:
      return "pillar";
    case SolidKind::kDoor:
      return "door";
  }
  return "unknown";
}

namespace {

// How far the floor runs past each open end of the corridor, so a robot leaving it stays upright.
constexpr double kFloorLandingM = 3.0;
constexpr double kFloorThicknessM = 0.1;

// Builds the solids of one side. Coordinates along the side: x along the corridor, u outward
// from the centre line (y = sign * u), z up.
class SideBuilder {
 public:
  SideBuilder(const spec::WorldSpec& spec, spec::WallSide side, std::vector<Solid>& out)
      : spec_(spec),
        side_(side),
        sign_(side == spec::WallSide::kLeft ? 1.0 : -1.0),
        face_u_(0.5 * spec.corridor.width_m),
        out_(out) {}

  void build() {
    struct Feature {
      double x0, x1;
      enum { kWindow, kRecess, kPillar } type;
      std::size_t index;
    };
    std::vector<Feature> features;
    for (std::size_t i = 0; i < spec_.windows.size(); ++i) {
      const auto& w = spec_.windows[i];
      if (w.side == side_) {
        features.push_back(
            {w.center_x_m - 0.5 * w.width_m, w.center_x_m + 0.5 * w.width_m, Feature::kWindow, i});
      }
    }
    for (std::size_t i = 0; i < spec_.door_recesses.size(); ++i) {
      const auto& d = spec_.door_recesses[i];
      if (d.side == side_) {
        features.push_back(
            {d.center_x_m - 0.5 * d.width_m, d.center_x_m + 0.5 * d.width_m, Feature::kRecess, i});
      }
    }
    for (std::size_t i = 0; i < spec_.pillars.size(); ++i) {
      const auto& p = spec_.pillars[i];
      if (p.side == side_) {
        features.push_back(
            {p.center_x_m - 0.5 * p.width_m, p.center_x_m + 0.5 * p.width_m, Feature::kPillar, i});
      }
    }
    std::sort(features.begin(), features.end(),
              [](const Feature& a, const Feature& b) { return a.x0 < b.x0; });

    const double wall_h = spec_.corridor.wall_height_m;
    double x = 0.0;
    for (const auto& f : features) {
      plainWall(x, f.x0);
      switch (f.type) {
        case Feature::kWindow: {
          const auto& w = spec_.windows[f.index];
          wallPiece(f.x0, f.x1, 0.0, w.sill_height_m);
          wallPiece(f.x0, f.x1, w.sill_height_m + w.height_m, wall_h);
          skirtingAlongFace(f.x0, f.x1, face_u_);
          break;
        }
        case Feature::kRecess:
          recess(spec_.door_recesses[f.index], f.x0, f.x1);
          break;
        case Feature::kPillar:
          // The wall runs on behind the pillar; the skirting follows the pillar's faces instead.
          wallPiece(f.x0, f.x1, 0.0, wall_h);
          pillar(spec_.pillars[f.index], f.x0, f.x1);
          break;
      }
      x = f.x1;
    }
    plainWall(x, spec_.corridor.length_m);
  }

 private:
  // Adds an axis-aligned solid spanning [x0,x1] x [u0,u1] x [z0,z1] in side coordinates.
  void add(const std::string& name, SolidKind kind, double x0, double x1, double u0, double u1,
           double z0, double z1) {
    if (x1 - x0 <= 1e-9 || u1 - u0 <= 1e-9 || z1 - z0 <= 1e-9) return;
    Solid s;
    s.name = name;
    s.kind = kind;
    s.center_m = {0.5 * (x0 + x1), sign_ * 0.5 * (u0 + u1), 0.5 * (z0 + z1)};
    s.half_extents_m = {0.5 * (x1 - x0), 0.5 * (u1 - u0), 0.5 * (z1 - z0)};
    out_.push_back(std::move(s));
  }

  std::string nextName(const char* kind) {
    return std::string(kind) + "_" + spec::wallSideName(side_) + "_" + std::to_string(++counter_);
  }

  void wallPiece(double x0, double x1, double z0, double z1) {
    add(nextName("wall"), SolidKind::kWall, x0, x1, face_u_,
        face_u_ + spec_.corridor.wall_thickness_m, z0, z1);
  }

  void skirtingAlongFace(double x0, double x1, double face_u) {
    add(nextName("skirting"), SolidKind::kSkirting, x0, x1, face_u - spec_.skirting.thickness_m,
        face_u, 0.0, spec_.skirting.height_m);
  }

  void plainWall(double x0, double x1) {
    wallPiece(x0, x1, 0.0, spec_.corridor.wall_height_m);
    skirtingAlongFace(x0, x1, face_u_);
  }

  void recess(const spec::DoorRecessSpec& d, double x0, double x1) {
    const double t = spec_.corridor.wall_thickness_m;
    const double st = spec_.skirting.thickness_m;
    const double sh = spec_.skirting.height_m;
    const double back_u = face_u_ + d.depth_m;
    const double wall_h = spec_.corridor.wall_height_m;
    add(d.name + "_door", SolidKind::kDoor, x0, x1, back_u, back_u + t, 0.0, wall_h);
    add(d.name + "_jamb_start", SolidKind::kWall, x0 - t, x0, face_u_, back_u + t, 0.0, wall_h);
    add(d.name + "_jamb_end", SolidKind::kWall, x1, x1 + t, face_u_, back_u + t, 0.0, wall_h);
    // A threshold strip, not skirting, spans the doorway; the skirting turns into the alcove.
    add(d.name + "_skirting_back", SolidKind::kSkirting, x0, x1, back_u - st, back_u, 0.0, sh);
    add(d.name + "_skirting_start", SolidKind::kSkirting, x0, x0 + st, face_u_, back_u - st, 0.0,
        sh);
    add(d.name + "_skirting_end", SolidKind::kSkirting, x1 - st, x1, face_u_, back_u - st, 0.0, sh);
  }

  void pillar(const spec::PillarSpec& p, double x0, double x1) {
    const double st = spec_.skirting.thickness_m;
    const double sh = spec_.skirting.height_m;
    const double front_u = face_u_ - p.depth_m;
    add(p.name, SolidKind::kPillar, x0, x1, front_u, face_u_, 0.0, spec_.corridor.wall_height_m);
    add(p.name + "_skirting_front", SolidKind::kSkirting, x0 - st, x1 + st, front_u - st, front_u,
        0.0, sh);
    add(p.name + "_skirting_start", SolidKind::kSkirting, x0 - st, x0, front_u, face_u_ - st, 0.0,
        sh);
    add(p.name + "_skirting_end", SolidKind::kSkirting, x1, x1 + st, front_u, face_u_ - st, 0.0,
        sh);
  }

  const spec::WorldSpec& spec_;
  spec::WallSide side_;
  double sign_;
  double face_u_;
  std::vector<Solid>& out_;
  int counter_ = 0;
};

}  // namespace

std::vector<Solid> buildCorridorSolids(const spec::WorldSpec& spec) {
  std::vector<Solid> solids;
  double deepest_recess_m = 0.0;
  for (const auto& d : spec.door_recesses) deepest_recess_m = std::max(deepest_recess_m, d.depth_m);
  const double half_floor_width =
      0.5 * spec.corridor.width_m + deepest_recess_m + 2.0 * spec.corridor.wall_thickness_m;
  Solid floor;
  floor.name = "floor";
  floor.kind = SolidKind::kFloor;
  floor.center_m = {0.5 * spec.corridor.length_m, 0.0, -0.5 * kFloorThicknessM};
  floor.half_extents_m = {0.5 * spec.corridor.length_m + kFloorLandingM, half_floor_width,
                          0.5 * kFloorThicknessM};
  solids.push_back(floor);

  SideBuilder(spec, spec::WallSide::kLeft, solids).build();
  SideBuilder(spec, spec::WallSide::kRight, solids).build();

  for (const auto& b : spec.boxes) {
    Solid s;
    s.name = b.name;
    s.kind = SolidKind::kBox;
    s.center_m = {b.x_m, b.y_m, 0.5 * b.size_m[2]};
    s.half_extents_m = {0.5 * b.size_m[0], 0.5 * b.size_m[1], 0.5 * b.size_m[2]};
    s.yaw_rad = b.yaw_rad;
    s.mass_kg = b.mass_kg;
    solids.push_back(std::move(s));
  }
  return solids;
}

}  // namespace corridor::sim::physics
