#include "sim/person.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

// Segment lengths as fractions of height (Drillis & Contini 1966, as tabulated by Winter).
constexpr double kAnkle = 0.039;
constexpr double kKnee = 0.285;
constexpr double kHip = 0.530;
constexpr double kShoulder = 0.818;
constexpr double kChin = 0.870;
constexpr double kShoulderWidth = 0.259;
constexpr double kHipWidth = 0.191;
constexpr double kUpperArm = 0.186;
constexpr double kForearm = 0.146;
constexpr double kHeadRadius = 0.062;  // skull as a sphere: 0.124 H tall, chin to crown 0.13 H
constexpr double kHairThickness_m = 0.012;

constexpr std::array<BodyPart, 20> kAllParts = {
    BodyPart::kHead,        BodyPart::kHair,         BodyPart::kHat,       BodyPart::kGlasses,      BodyPart::kNeck,
    BodyPart::kShoulders,   BodyPart::kTorso,        BodyPart::kPelvis,    BodyPart::kUpperArmLeft, BodyPart::kUpperArmRight,
    BodyPart::kForearmLeft, BodyPart::kForearmRight, BodyPart::kHandLeft,  BodyPart::kHandRight,    BodyPart::kThighLeft,
    BodyPart::kThighRight,  BodyPart::kShinLeft,     BodyPart::kShinRight, BodyPart::kFootLeft,     BodyPart::kFootRight};

std::string Num(double value) { return ShortestText(value); }

std::string Rgba(const Eigen::Vector3f& rgb) { return Num(rgb.x()) + " " + Num(rgb.y()) + " " + Num(rgb.z()) + " 1"; }

// Writes one geom: no contacts (people are moved kinematically), group 1 (visible, ray-castable).
class GeomWriter {
 public:
  GeomWriter(std::ostringstream& out, int person_id) : out_(out), prefix_("person" + std::to_string(person_id) + "/") {}
  void Capsule(BodyPart part, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, const Eigen::Vector3f& rgb) {
    out_ << "<geom name=\"" << prefix_ << BodyPartName(part) << "\" type=\"capsule\" fromto=\"" << Vec(from) << " " << Vec(to)
         << "\" size=\"" << Num(radius) << "\"" << Tail(rgb);
  }
  void Shape(BodyPart part, const char* type, const Eigen::Vector3d& pos, const std::string& size, const Eigen::Vector3f& rgb) {
    out_ << "<geom name=\"" << prefix_ << BodyPartName(part) << "\" type=\"" << type << "\" pos=\"" << Vec(pos) << "\" size=\""
         << size << "\"" << Tail(rgb);
  }
  const std::string& prefix() const { return prefix_; }

 private:
  static std::string Vec(const Eigen::Vector3d& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }
  static std::string Tail(const Eigen::Vector3f& rgb) {
    return " rgba=\"" + Rgba(rgb) + "\" contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n";
  }
  std::ostringstream& out_;
  std::string prefix_;
};

Eigen::Vector3f Jitter(std::mt19937_64& rng, const Eigen::Vector3f& rgb, float amount) {
  std::uniform_real_distribution<float> d(-amount, amount);
  Eigen::Vector3f out = rgb;
  const float shift = d(rng);  // one brightness shift keeps the hue
  for (int k = 0; k < 3; ++k) out[k] = std::clamp(out[k] + shift, 0.0f, 1.0f);
  return out;
}

}  // namespace

const std::vector<Outfit>& SharedOutfits() {
  static const std::vector<Outfit> outfits = {
      {"black_black", {0.08f, 0.08f, 0.09f}, {0.07f, 0.07f, 0.08f}, true},
      {"blue_black", {0.15f, 0.25f, 0.6f}, {0.07f, 0.07f, 0.08f}, true},
      {"color_black", {0.85f, 0.55f, 0.1f}, {0.07f, 0.07f, 0.08f}, false},
      {"color_gray", {0.2f, 0.6f, 0.35f}, {0.45f, 0.45f, 0.47f}, false},
      {"suit_black", {0.12f, 0.12f, 0.16f}, {0.1f, 0.1f, 0.13f}, true},
      {"red_gray", {0.7f, 0.12f, 0.12f}, {0.45f, 0.45f, 0.47f}, true},
      {"white_black", {0.9f, 0.9f, 0.88f}, {0.07f, 0.07f, 0.08f}, false},
      {"gray_gray", {0.55f, 0.55f, 0.56f}, {0.4f, 0.4f, 0.42f}, true},
  };
  return outfits;
}

void PersonLook::ValidateOrThrow() const {
  if (!(height_m >= 1.45 && height_m <= 2.05)) {
    throw InputError("person: height_m must lie in 1.45..2.05, got " + ShortestText(height_m));
  }
  if (!(build >= 0.8 && build <= 1.3)) throw InputError("person: build must lie in 0.8..1.3, got " + ShortestText(build));
  for (const auto& [name, rgb] : {std::pair{"skin_rgb", skin_rgb}, std::pair{"hair_rgb", hair_rgb}}) {
    for (int k = 0; k < 3; ++k) {
      if (!(rgb[k] >= 0.0f && rgb[k] <= 1.0f)) {
        throw InputError(std::string("person: ") + name + " values must lie in 0..1");
      }
    }
  }
}

PersonLook SampleLook(std::mt19937_64& rng) {
  // skin tones and hair colours: palettes with a small brightness jitter
  static const Eigen::Vector3f kSkins[] = {{0.96f, 0.8f, 0.69f},  {0.9f, 0.72f, 0.6f},  {0.8f, 0.6f, 0.46f},
                                           {0.68f, 0.49f, 0.36f}, {0.5f, 0.35f, 0.25f}, {0.36f, 0.25f, 0.18f}};
  static const Eigen::Vector3f kHairs[] = {{0.05f, 0.05f, 0.05f}, {0.18f, 0.11f, 0.07f}, {0.35f, 0.22f, 0.12f},
                                           {0.75f, 0.62f, 0.38f}, {0.62f, 0.62f, 0.62f}, {0.55f, 0.22f, 0.1f}};
  std::normal_distribution<double> height(1.68, 0.085);
  std::uniform_real_distribution<double> build(0.85, 1.2);
  std::uniform_int_distribution<int> skin(0, 5);
  std::discrete_distribution<int> hair_colour({30, 25, 18, 10, 10, 7});
  std::discrete_distribution<int> style({40, 30, 15, 15});
  std::bernoulli_distribution glasses(0.25);
  std::bernoulli_distribution hat(0.1);
  PersonLook look;
  look.height_m = std::clamp(height(rng), 1.5, 1.95);
  look.build = build(rng);
  look.skin_rgb = Jitter(rng, kSkins[skin(rng)], 0.03f);
  look.hair_rgb = Jitter(rng, kHairs[hair_colour(rng)], 0.03f);
  look.hair = static_cast<HairStyle>(style(rng));
  look.glasses = glasses(rng);
  look.hat = hat(rng);
  return look;
}

Outfit SampleCasualOutfit(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> unit(0.05f, 0.95f);
  std::bernoulli_distribution long_sleeves(0.6);
  Outfit outfit;
  outfit.name = "original";
  outfit.shirt_rgb = {unit(rng), unit(rng), unit(rng)};
  outfit.trousers_rgb = {0.3f * unit(rng), 0.3f * unit(rng), 0.2f + 0.4f * unit(rng)};
  outfit.long_sleeves = long_sleeves(rng);
  return outfit;
}

std::string_view BodyPartName(BodyPart part) {
  switch (part) {
    case BodyPart::kHead: return "head";
    case BodyPart::kHair: return "hair";
    case BodyPart::kHat: return "hat";
    case BodyPart::kGlasses: return "glasses";
    case BodyPart::kNeck: return "neck";
    case BodyPart::kShoulders: return "shoulders";
    case BodyPart::kTorso: return "torso";
    case BodyPart::kPelvis: return "pelvis";
    case BodyPart::kUpperArmLeft: return "upper_arm_left";
    case BodyPart::kUpperArmRight: return "upper_arm_right";
    case BodyPart::kForearmLeft: return "forearm_left";
    case BodyPart::kForearmRight: return "forearm_right";
    case BodyPart::kHandLeft: return "hand_left";
    case BodyPart::kHandRight: return "hand_right";
    case BodyPart::kThighLeft: return "thigh_left";
    case BodyPart::kThighRight: return "thigh_right";
    case BodyPart::kShinLeft: return "shin_left";
    case BodyPart::kShinRight: return "shin_right";
    case BodyPart::kFootLeft: return "foot_left";
    case BodyPart::kFootRight: return "foot_right";
  }
  return "unknown";
}

bool IsHeadShoulderPart(BodyPart part) {
  return part == BodyPart::kHead || part == BodyPart::kHair || part == BodyPart::kHat || part == BodyPart::kGlasses ||
         part == BodyPart::kNeck || part == BodyPart::kShoulders;
}

std::optional<std::pair<int, BodyPart>> ParsePersonGeomName(std::string_view name) {
  constexpr std::string_view kPrefix = "person";
  if (name.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  const size_t slash = name.find('/');
  if (slash == std::string_view::npos || slash == kPrefix.size()) return std::nullopt;
  int id = 0;
  for (size_t k = kPrefix.size(); k < slash; ++k) {
    if (name[k] < '0' || name[k] > '9' || id > 100000) return std::nullopt;
    id = id * 10 + (name[k] - '0');
  }
  const std::string_view part_name = name.substr(slash + 1);
  for (BodyPart part : kAllParts) {
    if (BodyPartName(part) == part_name) return std::pair{id, part};
  }
  return std::nullopt;
}

std::string PersonJointName(int person_id, std::string_view joint) {
  return "person" + std::to_string(person_id) + "/" + std::string(joint);
}

double HeadTopHeight(const PersonLook& look) {
  return look.hair == HairStyle::kBald ? look.height_m - kHairThickness_m : look.height_m;
}

double HeadCentreHeight(const PersonLook& look) { return look.height_m - kHeadRadius * look.height_m - kHairThickness_m; }

std::string PersonBodyXml(int person_id, const PersonLook& look, const Outfit& outfit) {
  look.ValidateOrThrow();
  const double H = look.height_m;
  const double b = look.build;
  const double hip_z = kHip * H;
  const double shoulder_up = (kShoulder - kHip) * H;  // shoulders above the hip joint
  const double head_r = kHeadRadius * H;
  const double head_centre_z = HeadCentreHeight(look);
  const double shoulder_half = 0.5 * kShoulderWidth * H * b;
  const double hip_half = 0.5 * kHipWidth * H * b;
  const double thigh = (kHip - kKnee) * H;
  const double shin = (kKnee - kAnkle) * H;
  const Eigen::Vector3f shoe_rgb(0.12f, 0.1f, 0.09f);
  const Eigen::Vector3f forearm_rgb = outfit.long_sleeves ? outfit.shirt_rgb : look.skin_rgb;

  std::ostringstream xml;
  GeomWriter g(xml, person_id);
  const std::string& p = g.prefix();
  const std::string id = "person" + std::to_string(person_id);
  auto joint = [&](const char* name, const char* axis, double lo_deg, double hi_deg) {
    xml << "<joint name=\"" << p << name << "\" type=\"hinge\" axis=\"" << axis << "\" limited=\"true\" range=\"" << Num(lo_deg)
        << " " << Num(hi_deg) << "\"/>\n";
  };
  xml << "<body name=\"" << id << "\" mocap=\"true\">\n";
  xml << "<body name=\"" << p << "pelvis\" pos=\"0 0 " << Num(hip_z) << "\">\n";
  g.Capsule(BodyPart::kPelvis, {0, -hip_half + 0.05 * H * b, 0.02 * H}, {0, hip_half - 0.05 * H * b, 0.02 * H}, 0.06 * H * b,
            outfit.trousers_rgb);
  g.Capsule(BodyPart::kTorso, {0, 0, 0.06 * H}, {0, 0, shoulder_up - 0.05 * H}, 0.085 * H * b, outfit.shirt_rgb);
  g.Capsule(BodyPart::kShoulders, {0, -shoulder_half + 0.045 * H * b, shoulder_up - 0.03 * H},
            {0, shoulder_half - 0.045 * H * b, shoulder_up - 0.03 * H}, 0.045 * H * b, outfit.shirt_rgb);
  // neck and head (the neck turns the head to look around)
  xml << "<body name=\"" << p << "neck\" pos=\"0 0 " << Num(shoulder_up) << "\">\n";
  joint("neck", "0 0 1", -80, 80);
  const double head_z = head_centre_z - kShoulder * H;  // head centre above the neck joint
  g.Capsule(BodyPart::kNeck, {0, 0, -0.02 * H}, {0, 0, (kChin - kShoulder) * H}, 0.028 * H, look.skin_rgb);
  g.Shape(BodyPart::kHead, "sphere", {0, 0, head_z}, Num(head_r), look.skin_rgb);
  const double hair_r = head_r + kHairThickness_m;
  switch (look.hair) {
    case HairStyle::kShort:
      g.Shape(BodyPart::kHair, "ellipsoid", {-0.012, 0, head_z + 0.5 * kHairThickness_m},
              Num(hair_r - 0.004) + " " + Num(hair_r) + " " + Num(hair_r - 0.5 * kHairThickness_m), look.hair_rgb);
      break;
    case HairStyle::kLong:
      // reaches down the back of the head toward the shoulders
      g.Shape(BodyPart::kHair, "ellipsoid", {-0.015, 0, head_z - 0.02},
              Num(hair_r) + " " + Num(hair_r + 0.01) + " " + Num(hair_r + 0.02), look.hair_rgb);
      break;
    case HairStyle::kBun:
      // a cap drawn out backward into a bun
      g.Shape(BodyPart::kHair, "ellipsoid", {-0.03, 0, head_z + 0.5 * kHairThickness_m},
              Num(hair_r + 0.03) + " " + Num(hair_r - 0.004) + " " + Num(hair_r - 0.5 * kHairThickness_m), look.hair_rgb);
      break;
    case HairStyle::kBald: break;
  }
  if (look.glasses) {
    g.Shape(BodyPart::kGlasses, "box", {0.92 * head_r, 0, head_z + 0.15 * head_r},
            Num(0.012) + " " + Num(0.75 * head_r) + " " + Num(0.18 * head_r), {0.05f, 0.05f, 0.06f});
  }
  if (look.hat) {
    g.Shape(BodyPart::kHat, "cylinder", {0, 0, HeadTopHeight(look) - kShoulder * H + 0.03}, Num(hair_r + 0.01) + " 0.035",
            {0.25f, 0.2f, 0.18f});
  }
  xml << "</body>\n";
  // arms: positive shoulder and elbow angles swing forward (+x)
  for (const int side : {+1, -1}) {
    const bool left = side > 0;  // +y is the person's left
    const char* suffix = left ? "_left" : "_right";
    xml << "<body name=\"" << p << "upper_arm" << suffix << "\" pos=\"0 " << Num(side * shoulder_half) << " "
        << Num(shoulder_up - 0.03 * H) << "\">\n";
    joint((std::string("shoulder") + suffix).c_str(), "0 -1 0", -60, 80);
    g.Capsule(left ? BodyPart::kUpperArmLeft : BodyPart::kUpperArmRight, {0, 0, 0}, {0, 0, -kUpperArm * H}, 0.032 * H * b,
              outfit.shirt_rgb);
    xml << "<body name=\"" << p << "forearm" << suffix << "\" pos=\"0 0 " << Num(-kUpperArm * H) << "\">\n";
    joint((std::string("elbow") + suffix).c_str(), "0 -1 0", 0, 130);
    g.Capsule(left ? BodyPart::kForearmLeft : BodyPart::kForearmRight, {0, 0, 0}, {0, 0, -kForearm * H}, 0.026 * H * b,
              forearm_rgb);
    g.Shape(left ? BodyPart::kHandLeft : BodyPart::kHandRight, "sphere", {0, 0, -kForearm * H - 0.03 * H}, Num(0.03 * H),
            look.skin_rgb);
    xml << "</body>\n</body>\n";
  }
  // legs: positive hip angles swing forward, the knee only bends backward
  for (const int side : {+1, -1}) {
    const bool left = side > 0;
    const char* suffix = left ? "_left" : "_right";
    xml << "<body name=\"" << p << "thigh" << suffix << "\" pos=\"0 " << Num(side * (hip_half - 0.05 * H * b)) << " 0\">\n";
    joint((std::string("hip") + suffix).c_str(), "0 -1 0", -45, 60);
    g.Capsule(left ? BodyPart::kThighLeft : BodyPart::kThighRight, {0, 0, 0}, {0, 0, -thigh}, 0.055 * H * b, outfit.trousers_rgb);
    xml << "<body name=\"" << p << "shin" << suffix << "\" pos=\"0 0 " << Num(-thigh) << "\">\n";
    joint((std::string("knee") + suffix).c_str(), "0 -1 0", -120, 0);
    g.Capsule(left ? BodyPart::kShinLeft : BodyPart::kShinRight, {0, 0, 0}, {0, 0, -shin}, 0.042 * H * b, outfit.trousers_rgb);
    g.Shape(left ? BodyPart::kFootLeft : BodyPart::kFootRight, "box", {0.05 * H, 0, -shin - 0.5 * kAnkle * H},
            Num(0.075 * H) + " " + Num(0.03 * H * b) + " " + Num(0.5 * kAnkle * H), shoe_rgb);
    xml << "</body>\n</body>\n";
  }
  xml << "</body>\n</body>\n";
  return xml.str();
}

}  // namespace tgrsim::sim
