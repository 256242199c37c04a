#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace tgrsim::sim {

// Hair styles a person's head can have.
enum class HairStyle { kShort, kLong, kBun, kBald };

// Shirt and trousers.
struct Outfit {
  std::string name;  // "original" for own clothes, else TGRDB's "<shirt>_<trousers>"
  Eigen::Vector3f shirt_rgb{0.1f, 0.1f, 0.1f};
  Eigen::Vector3f trousers_rgb{0.1f, 0.1f, 0.1f};
  bool long_sleeves{true};
};

// The eight shared outfits of TGRDB's same-cloth rounds (black_black, blue_black, color_black,
// color_gray, suit_black, red_gray, white_black, gray_gray).
const std::vector<Outfit>& SharedOutfits();

// What a person looks like: body size and head, independent of clothing.
struct PersonLook {
  double height_m{1.70};  // standing height (1.45..2.05)
  double build{1.0};      // width scale of torso and limbs (0.8..1.3)
  Eigen::Vector3f skin_rgb{0.85f, 0.67f, 0.55f};
  Eigen::Vector3f hair_rgb{0.15f, 0.1f, 0.07f};
  HairStyle hair{HairStyle::kShort};
  bool glasses{false};
  bool hat{false};

  // Throws InputError naming a value out of range.
  void ValidateOrThrow() const;
};

// Draws a look: heights and builds in realistic ranges, skin tones, hair colours and styles, a few
// glasses and hats. Deterministic for a given generator state.
PersonLook SampleLook(std::mt19937_64& rng);

// Draws a casual outfit (each person's own colours).
Outfit SampleCasualOutfit(std::mt19937_64& rng);

// Parts of a person's body; every geom of person k is named "person<k>/<part>".
enum class BodyPart {
  kHead,
  kHair,
  kHat,
  kGlasses,
  kNeck,
  kShoulders,
  kTorso,
  kPelvis,
  kUpperArmLeft,
  kUpperArmRight,
  kForearmLeft,
  kForearmRight,
  kHandLeft,
  kHandRight,
  kThighLeft,
  kThighRight,
  kShinLeft,
  kShinRight,
  kFootLeft,
  kFootRight,
};

// Returns the part's name as it appears in geom names ("head", "upper_arm_left", ...).
std::string_view BodyPartName(BodyPart part);

// Returns whether a part belongs to the head-shoulder region TGRDB annotates (head, hair, hat,
// glasses, neck, shoulders).
bool IsHeadShoulderPart(BodyPart part);

// Reads "person<k>/<part>" back into (k, part); nothing for any other name.
std::optional<std::pair<int, BodyPart>> ParsePersonGeomName(std::string_view name);

// Joint names of person k: "person<k>/<joint>" for neck (yaw), hip/knee/shoulder/elbow _left/_right
// (pitch, positive swings the limb forward).
std::string PersonJointName(int person_id, std::string_view joint);

// Returns an MJCF <body> for person k: a mocap root on the floor (+x forward, +z up) with
// articulated head, arms and legs, coloured by look and outfit. Proportions after Drillis and
// Contini's segment lengths as fractions of height.
std::string PersonBodyXml(int person_id, const PersonLook& look, const Outfit& outfit);

// Height of the top of the head above the floor for a look (m), standing straight, on the head's
// axis (hair included, hat not; within a few millimetres, hair styles differ in shape).
double HeadTopHeight(const PersonLook& look);

// Centre of the head above the floor (m), standing straight.
double HeadCentreHeight(const PersonLook& look);

}  // namespace tgrsim::sim
