#include "sim/person.h"

#include <set>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/input_error.h"
#include "sim/mujoco_model.h"

namespace tgrsim::sim {
namespace {

// A world with one person per look, standing 1.5 m apart along +y.
struct Crowd {
  ModelPtr model;
  DataPtr data;
};

Crowd MakeCrowd(const std::vector<PersonLook>& looks, const std::vector<Outfit>& outfits) {
  std::string xml = "<mujoco><worldbody><geom name='floor' type='plane' size='10 10 0.1'/>";
  for (size_t k = 0; k < looks.size(); ++k) xml += PersonBodyXml(static_cast<int>(k + 1), looks[k], outfits[k]);
  xml += "</worldbody></mujoco>";
  Crowd crowd{LoadModelFromXml(xml, "crowd.xml"), nullptr};
  crowd.data = MakeData(*crowd.model);
  for (size_t k = 0; k < looks.size(); ++k) {
    const int body = mj_name2id(crowd.model.get(), mjOBJ_BODY, ("person" + std::to_string(k + 1)).c_str());
    crowd.data->mocap_pos[3 * crowd.model->body_mocapid[body] + 1] = 1.5 * static_cast<double>(k);
  }
  mj_forward(crowd.model.get(), crowd.data.get());
  return crowd;
}

std::vector<PersonLook> SomeLooks() {
  std::mt19937_64 rng(42);
  std::vector<PersonLook> looks;
  for (int k = 0; k < 8; ++k) looks.push_back(SampleLook(rng));
  looks[0].hair = HairStyle::kShort;
  looks[1].hair = HairStyle::kLong;
  looks[2].hair = HairStyle::kBun;
  looks[3].hair = HairStyle::kBald;
  for (PersonLook& look : looks) look.hat = false;
  return looks;
}

TEST(PersonTest, HeadTopIsWhereTheLookSays) {
  const std::vector<PersonLook> looks = SomeLooks();
  const Crowd crowd = MakeCrowd(looks, std::vector<Outfit>(looks.size(), SharedOutfits()[0]));
  for (size_t k = 0; k < looks.size(); ++k) {
    // a ray straight down the head's axis meets the top of the head
    const mjtNum from[3] = {0.0, 1.5 * static_cast<double>(k), 3.0};
    const mjtNum down[3] = {0.0, 0.0, -1.0};
    int geom = -1;
    const mjtNum distance = mj_ray(crowd.model.get(), crowd.data.get(), from, down, nullptr, 1, -1, &geom);
    EXPECT_NEAR(3.0 - distance, HeadTopHeight(looks[k]), 0.005) << "person " << k + 1;
    const auto part = ParsePersonGeomName(mj_id2name(crowd.model.get(), mjOBJ_GEOM, geom));
    ASSERT_TRUE(part.has_value());
    EXPECT_EQ(part->first, static_cast<int>(k + 1));
    EXPECT_EQ(part->second, looks[k].hair == HairStyle::kBald ? BodyPart::kHead : BodyPart::kHair);
  }
}

TEST(PersonTest, EveryGeomNamesItsPersonAndPart) {
  const std::vector<PersonLook> looks = SomeLooks();
  const Crowd crowd = MakeCrowd(looks, std::vector<Outfit>(looks.size(), SharedOutfits()[1]));
  int person_geoms = 0;
  for (int g = 0; g < crowd.model->ngeom; ++g) {
    const char* name = mj_id2name(crowd.model.get(), mjOBJ_GEOM, g);
    if (std::string_view(name) == "floor") continue;
    const auto parsed = ParsePersonGeomName(name);
    ASSERT_TRUE(parsed.has_value()) << name;
    EXPECT_EQ(std::string("person") + std::to_string(parsed->first) + "/" + std::string(BodyPartName(parsed->second)), name);
    ++person_geoms;
  }
  EXPECT_GE(person_geoms, 8 * 17);
  EXPECT_FALSE(ParsePersonGeomName("person/head").has_value());
  EXPECT_FALSE(ParsePersonGeomName("person3/tail").has_value());
  EXPECT_FALSE(ParsePersonGeomName("robot/head").has_value());
  EXPECT_TRUE(IsHeadShoulderPart(BodyPart::kShoulders));
  EXPECT_FALSE(IsHeadShoulderPart(BodyPart::kTorso));
}

TEST(PersonTest, SameClothRoundDressesEveryoneAlikeButHeadsDiffer) {
  const std::vector<PersonLook> looks = SomeLooks();
  const Crowd crowd = MakeCrowd(looks, std::vector<Outfit>(looks.size(), SharedOutfits()[5]));
  auto rgba = [&](int person, const char* part) {
    const int geom = mj_name2id(crowd.model.get(), mjOBJ_GEOM, ("person" + std::to_string(person) + "/" + part).c_str());
    const float* c = &crowd.model->geom_rgba[4 * geom];
    return std::array<float, 3>{c[0], c[1], c[2]};
  };
  std::set<std::array<float, 3>> skins;
  for (int k = 1; k <= 8; ++k) {
    EXPECT_EQ(rgba(k, "torso"), rgba(1, "torso"));
    EXPECT_EQ(rgba(k, "thigh_left"), rgba(1, "thigh_left"));
    skins.insert(rgba(k, "head"));
  }
  EXPECT_GE(skins.size(), 5u);  // heads tell them apart
}

TEST(PersonTest, PositiveHipAngleSwingsTheFootForward) {
  const std::vector<PersonLook> looks = {SomeLooks()[0]};
  Crowd crowd = MakeCrowd(looks, {SharedOutfits()[0]});
  const int foot = mj_name2id(crowd.model.get(), mjOBJ_GEOM, "person1/foot_left");
  const double before = crowd.data->geom_xpos[3 * foot];
  const int hip = crowd.model->jnt_qposadr[mj_name2id(crowd.model.get(), mjOBJ_JOINT, PersonJointName(1, "hip_left").c_str())];
  crowd.data->qpos[hip] = 0.5;
  mj_forward(crowd.model.get(), crowd.data.get());
  EXPECT_GT(crowd.data->geom_xpos[3 * foot], before + 0.3);
}

TEST(PersonTest, LooksAreDeterministicAndRealistic) {
  std::mt19937_64 a(7);
  std::mt19937_64 b(7);
  for (int k = 0; k < 200; ++k) {
    const PersonLook x = SampleLook(a);
    const PersonLook y = SampleLook(b);
    EXPECT_EQ(x.height_m, y.height_m);
    EXPECT_EQ(x.hair_rgb, y.hair_rgb);
    EXPECT_GE(x.height_m, 1.5);
    EXPECT_LE(x.height_m, 1.95);
    EXPECT_NO_THROW(x.ValidateOrThrow());
  }
  PersonLook bad;
  bad.height_m = 2.5;
  EXPECT_THROW(bad.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace tgrsim::sim
