#include "sim/hall.h"

#include <cmath>
#include <sstream>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

std::string Num(double value) { return ShortestText(value); }

std::string Box(const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const char* rgba) {
  std::ostringstream xml;
  xml << "<geom name=\"" << name << "\" type=\"box\" pos=\"" << Num(centre.x()) << " " << Num(centre.y()) << " "
      << Num(centre.z()) << "\" size=\"" << Num(half.x()) << " " << Num(half.y()) << " " << Num(half.z()) << "\" rgba=\"" << rgba
      << "\"/>\n";
  return xml.str();
}

}  // namespace

std::vector<Footprint> HallFootprints(const HallConfig& c) {
  std::vector<Footprint> all;
  for (const Exhibit& e : c.exhibits) {
    all.push_back({"exhibit " + e.name, e.p_W, 0.5 * std::hypot(e.stand_size_m.x(), e.stand_size_m.y())});
  }
  for (size_t k = 0; k < c.pillars.size(); ++k) {
    all.push_back({"pillar " + std::to_string(k + 1), c.pillars[k].p_W, c.pillars[k].radius_m});
  }
  for (size_t k = 0; k < c.cases.size(); ++k) {
    all.push_back({"display case " + std::to_string(k + 1), c.cases[k].p_W,
                   0.5 * std::hypot(c.cases[k].size_m.x(), c.cases[k].size_m.y())});
  }
  return all;
}

void HallConfig::ValidateOrThrow() const {
  const std::pair<const char*, double> positive[] = {{"hall.length_m", length_m},
                                                     {"hall.width_m", width_m},
                                                     {"hall.wall_height_m", wall_height_m},
                                                     {"hall.wall_thickness_m", wall_thickness_m}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError(std::string(name) + " must be positive, got " + ShortestText(value));
    }
  }
  if (exhibits.size() != 4) {
    throw FieldError(exhibits, "hall.exhibits must list 4 exhibits, got " + std::to_string(exhibits.size()));
  }
  // inside the hall, clear of the walls by the object's own extent
  auto inside = [&](const Eigen::Vector2d& p, double radius, const std::string& what) {
    const double margin = 0.5 * wall_thickness_m + radius;
    if (!(p.x() >= margin && p.x() <= length_m - margin && p.y() >= margin && p.y() <= width_m - margin)) {
      throw InputError(what + " at (" + ShortestText(p.x()) + ", " + ShortestText(p.y()) + ") is inside a wall or outside the " +
                       ShortestText(length_m) + " x " + ShortestText(width_m) + " m hall");
    }
  };
  inside(start_W, 0.5, "hall.start_W");
  const std::vector<Footprint> all = HallFootprints(*this);
  for (const Footprint& f : all) {
    if (!(f.radius_m > 0.0)) throw InputError(f.what + ": size must be positive");
    inside(f.p_W, f.radius_m, f.what);
  }
  for (size_t i = 0; i < all.size(); ++i) {
    for (size_t j = i + 1; j < all.size(); ++j) {
      if ((all[i].p_W - all[j].p_W).norm() < all[i].radius_m + all[j].radius_m) {
        throw InputError(all[i].what + " overlaps " + all[j].what);
      }
    }
  }
}

std::string HallAssetXml() {
  return "<texture name=\"hall/floor\" type=\"2d\" builtin=\"checker\" rgb1=\"0.6 0.58 0.52\" rgb2=\"0.45 0.43 0.4\" "
         "width=\"256\" height=\"256\"/>\n"
         "<material name=\"hall/floor\" texture=\"hall/floor\" texrepeat=\"10 8\"/>\n";
}

std::string HallWorldXml(const HallConfig& c) {
  c.ValidateOrThrow();
  const double h = c.wall_height_m;
  const double t = 0.5 * c.wall_thickness_m;
  std::ostringstream xml;
  xml << "<light name=\"hall/sun\" directional=\"true\" pos=\"" << Num(0.5 * c.length_m) << " " << Num(0.5 * c.width_m) << " "
      << Num(h + 2) << "\" dir=\"0.3 0.2 -1\" diffuse=\"0.55 0.55 0.55\" specular=\"0.05 0.05 0.05\" castshadow=\"false\"/>\n"
      << "<light name=\"hall/fill\" directional=\"true\" pos=\"" << Num(0.5 * c.length_m) << " " << Num(0.5 * c.width_m) << " "
      << Num(h + 2) << "\" dir=\"-0.4 -0.3 -1\" diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\" castshadow=\"false\"/>\n"
      << "<geom name=\"hall/floor\" type=\"plane\" pos=\"" << Num(0.5 * c.length_m) << " " << Num(0.5 * c.width_m)
      << " 0\" size=\"" << Num(0.5 * c.length_m) << " " << Num(0.5 * c.width_m) << " 0.1\" material=\"hall/floor\"/>\n";
  xml << Box("hall/wall_south", {0.5 * c.length_m, 0.0, 0.5 * h}, {0.5 * c.length_m + t, t, 0.5 * h}, "0.78 0.74 0.66 1")
      << Box("hall/wall_north", {0.5 * c.length_m, c.width_m, 0.5 * h}, {0.5 * c.length_m + t, t, 0.5 * h}, "0.74 0.7 0.64 1")
      << Box("hall/wall_west", {0.0, 0.5 * c.width_m, 0.5 * h}, {t, 0.5 * c.width_m + t, 0.5 * h}, "0.7 0.72 0.68 1")
      << Box("hall/wall_east", {c.length_m, 0.5 * c.width_m, 0.5 * h}, {t, 0.5 * c.width_m + t, 0.5 * h}, "0.72 0.7 0.74 1")
      << Box("hall/ceiling", {0.5 * c.length_m, 0.5 * c.width_m, h + t}, {0.5 * c.length_m + t, 0.5 * c.width_m + t, t},
             "0.92 0.92 0.9 1");
  for (const Exhibit& e : c.exhibits) {
    std::ostringstream rgba;
    rgba << e.rgb.x() << " " << e.rgb.y() << " " << e.rgb.z() << " 1";
    xml << Box("hall/" + e.name, {e.p_W.x(), e.p_W.y(), 0.5 * e.stand_size_m.z()}, 0.5 * e.stand_size_m, rgba.str().c_str());
  }
  for (size_t k = 0; k < c.pillars.size(); ++k) {
    xml << "<geom name=\"hall/pillar_" << k + 1 << "\" type=\"cylinder\" pos=\"" << Num(c.pillars[k].p_W.x()) << " "
        << Num(c.pillars[k].p_W.y()) << " " << Num(0.5 * h) << "\" size=\"" << Num(c.pillars[k].radius_m) << " " << Num(0.5 * h)
        << "\" rgba=\"0.62 0.62 0.64 1\"/>\n";
  }
  for (size_t k = 0; k < c.cases.size(); ++k) {
    xml << Box("hall/case_" + std::to_string(k + 1), {c.cases[k].p_W.x(), c.cases[k].p_W.y(), 0.5 * c.cases[k].size_m.z()},
               0.5 * c.cases[k].size_m, "0.35 0.3 0.26 1");
  }
  return xml.str();
}

std::vector<Obstacle> HallObstacles(const HallConfig& c) {
  std::vector<Obstacle> obstacles = {{Obstacle::Kind::kSegment, {0.0, 0.0}, {c.length_m, 0.0}, 0.0},
                                     {Obstacle::Kind::kSegment, {c.length_m, 0.0}, {c.length_m, c.width_m}, 0.0},
                                     {Obstacle::Kind::kSegment, {c.length_m, c.width_m}, {0.0, c.width_m}, 0.0},
                                     {Obstacle::Kind::kSegment, {0.0, c.width_m}, {0.0, 0.0}, 0.0}};
  const double t = 0.5 * c.wall_thickness_m;
  // walls as their inner faces
  obstacles[0].a_W.y() = obstacles[0].b_W.y() = t;
  obstacles[1].a_W.x() = obstacles[1].b_W.x() = c.length_m - t;
  obstacles[2].a_W.y() = obstacles[2].b_W.y() = c.width_m - t;
  obstacles[3].a_W.x() = obstacles[3].b_W.x() = t;
  for (const Exhibit& e : c.exhibits) {
    for (const Obstacle& side : BoxObstacles(e.p_W, 0.5 * e.stand_size_m.head<2>())) obstacles.push_back(side);
  }
  for (const Pillar& p : c.pillars) obstacles.push_back({Obstacle::Kind::kCircle, p.p_W, Eigen::Vector2d::Zero(), p.radius_m});
  for (const DisplayCase& d : c.cases) {
    for (const Obstacle& side : BoxObstacles(d.p_W, 0.5 * d.size_m.head<2>())) obstacles.push_back(side);
  }
  return obstacles;
}

}  // namespace tgrsim::sim
