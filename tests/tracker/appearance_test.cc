#include "tracker/appearance.h"

#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace tgrsim::tracker {
namespace {

// A drawn "person": hair, face, shirt and trousers colours in bands (BGR).
cv::Mat Person(const cv::Scalar& hair, const cv::Scalar& skin, const cv::Scalar& shirt, const cv::Scalar& trousers) {
  cv::Mat image(240, 80, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::rectangle(image, cv::Rect(25, 0, 30, 14), hair, cv::FILLED);
  cv::rectangle(image, cv::Rect(27, 14, 26, 22), skin, cv::FILLED);
  cv::rectangle(image, cv::Rect(10, 40, 60, 90), shirt, cv::FILLED);
  cv::rectangle(image, cv::Rect(18, 130, 44, 110), trousers, cv::FILLED);
  return image;
}

double Cosine(const Eigen::VectorXf& a, const Eigen::VectorXf& b) { return a.dot(b) / (a.norm() * b.norm()); }

TEST(BuiltinEmbedderTest, HairTellsLookAlikesApartInHeadShoulderCrops) {
  const BuiltinEmbedder embedder;
  const cv::Scalar shirt(120, 60, 20);
  const cv::Scalar trousers(30, 30, 30);
  const cv::Mat a = Person({20, 40, 90}, {120, 160, 210}, shirt, trousers);     // brown hair
  const cv::Mat a2 = Person({22, 42, 92}, {118, 158, 212}, shirt, trousers);    // the same, other light
  const cv::Mat b = Person({180, 200, 230}, {120, 160, 210}, shirt, trousers);  // blond
  const cv::Rect hs(0, 0, 80, 60);
  const Eigen::VectorXf fa = embedder.Embed(a(hs));
  const Eigen::VectorXf fa2 = embedder.Embed(a2(hs));
  const Eigen::VectorXf fb = embedder.Embed(b(hs));
  EXPECT_EQ(fa.size(), embedder.Dimension());
  EXPECT_NEAR(fa.norm(), 1.0f, 1e-5f);
  // the other person is farther (cosine distance) than the same person under other light, by far
  const double same = 1.0 - Cosine(fa, fa2);
  const double other = 1.0 - Cosine(fa, fb);
  std::printf("cosine distance: same person %.4f, other hair %.4f\n", same, other);
  EXPECT_LT(same, 0.01);
  EXPECT_GT(other, 10.0 * same);
  EXPECT_GT(other, 0.05);
}

TEST(MakeDetectionsTest, FusesPairedPartsAndZeroesTheMissingHeadShoulder) {
  const BuiltinEmbedder embedder;
  cv::Mat frame(400, 400, CV_8UC3, cv::Scalar(60, 60, 60));
  Person({20, 40, 90}, {120, 160, 210}, {120, 60, 20}, {30, 30, 30}).copyTo(frame(cv::Rect(50, 100, 80, 240)));
  FrameDetections d;
  d.wb = {{50, 100, 80, 240}, {250, 100, 80, 240}};
  d.wb_confidence = {0.9, 0.9};
  d.hs = {{50, 100, 80, 60}};
  d.hs_confidence = {0.9};
  const std::vector<Detection> both = MakeDetections(d, frame, embedder, FeatureParts::kBoth, true);
  ASSERT_EQ(both.size(), 2u);
  const int n = embedder.Dimension();
  EXPECT_EQ(both[0].feature.size(), 2 * n);
  EXPECT_NEAR(both[0].feature.head(n).norm(), 1.0f, 1e-5f);
  EXPECT_NEAR(both[0].feature.tail(n).norm(), 1.0f, 1e-5f);
  EXPECT_EQ(both[1].feature.tail(n).norm(), 0.0f);  // [f_wb, 0]: no head-shoulder partner
  const std::vector<Detection> wb = MakeDetections(d, frame, embedder, FeatureParts::kWholeBody, true);
  EXPECT_EQ(wb[0].feature.size(), n);
  EXPECT_TRUE(wb[0].feature.isApprox(both[0].feature.head(n)));
}

TEST(FuseDetectionsTest, GivenFeaturesAreFusedAsThePaperSays) {
  // two wb boxes, one hs box inside the first: [f_wb / |f_wb|, f_hs / |f_hs|] and [f_wb / |f_wb|, 0]
  FrameDetections d;
  d.wb = {{0, 0, 40, 120}, {100, 0, 40, 120}};
  d.wb_confidence = {0.9, 0.8};
  d.hs = {{5, 0, 30, 30}};
  d.hs_confidence = {0.9};
  d.wb_feature = {Eigen::Vector2f(3, 4), Eigen::Vector2f(0, 2)};
  d.hs_feature = {Eigen::Vector2f(1, 0)};
  const std::vector<Detection> both = FuseDetections(d, FeatureParts::kBoth, true);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_TRUE(both[0].feature.isApprox(Eigen::Vector4f(0.6f, 0.8f, 1.0f, 0.0f)));
  EXPECT_TRUE(both[1].feature.isApprox(Eigen::Vector4f(0.0f, 1.0f, 0.0f, 0.0f)));
  EXPECT_EQ(both[1].confidence, 0.8);
  const std::vector<Detection> raw = FuseDetections(d, FeatureParts::kBoth, false);
  EXPECT_TRUE(raw[0].feature.isApprox(Eigen::Vector4f(3.0f, 4.0f, 1.0f, 0.0f)));
  const std::vector<Detection> hs = FuseDetections(d, FeatureParts::kHeadShoulder, true);
  EXPECT_TRUE(hs[0].feature.isApprox(Eigen::Vector2f(1.0f, 0.0f)));
  EXPECT_EQ(hs[1].feature.norm(), 0.0f);
  d.hs_feature = {Eigen::Vector3f(1, 0, 0)};
  EXPECT_THROW(FuseDetections(d, FeatureParts::kBoth, true), std::invalid_argument);
}

// The authors' frame that told the two pipelines apart: one hs box inside a confident large wb box
// and a weak smaller one; the weak box leaves first, so the hs box pairs with the confident one
// (pairing first would give it to the smaller box, which the confidence filter then drops).
TEST(FuseDetectionsTest, WeakWholeBodiesLeaveBeforePairing) {
  FrameDetections d;
  d.wb = {{413, 281, 243, 636}, {574, 397, 108, 352}};
  d.wb_confidence = {0.876, 0.788};
  d.hs = {{594, 400, 82, 97}};
  d.hs_confidence = {0.9};
  d.wb_feature = {Eigen::Vector2f(1, 0), Eigen::Vector2f(0, 1)};
  d.hs_feature = {Eigen::Vector2f(1, 1)};
  const std::vector<Detection> paired_first = FuseDetections(d, FeatureParts::kBoth, false);
  EXPECT_EQ(paired_first[0].feature.tail(2).norm(), 0.0f);  // the smaller wb box took the hs box
  const std::vector<Detection> dets = FuseDetections(KeepConfidentBoxes(d, 0.8), FeatureParts::kBoth, false);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].confidence, 0.876);
  EXPECT_TRUE(dets[0].feature.isApprox(Eigen::Vector4f(1, 0, 1, 1)));
}

// Head-shoulders tracked (the paper's hs-only row): one detection per hs box, with its own box and
// confidence; the whole-body partner lends its feature, [f_wb, f_hs] in the same order as for wb.
TEST(FuseDetectionsTest, HeadShouldersTrackedGiveOneDetectionPerHeadShoulderBox) {
  FrameDetections d;
  d.wb = {{0, 0, 40, 120}, {100, 0, 40, 120}};
  d.wb_confidence = {0.9, 0.85};
  // the first inside the second wb box, the second inside none, the third inside the first wb box
  d.hs = {{105, 2, 30, 30}, {300, 0, 30, 30}, {5, 0, 30, 30}};
  d.hs_confidence = {0.7, 0.95, 0.6};
  d.wb_feature = {Eigen::Vector2f(3, 4), Eigen::Vector2f(0, 2)};
  d.hs_feature = {Eigen::Vector2f(1, 0), Eigen::Vector2f(0, 5), Eigen::Vector2f(2, 0)};
  const std::vector<Detection> both = FuseDetections(d, FeatureParts::kBoth, true, TrackedBoxes::kHeadShoulder);
  ASSERT_EQ(both.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(both[k].box.left, d.hs[k].left) << k;
    EXPECT_EQ(both[k].confidence, d.hs_confidence[k]) << k;
  }
  EXPECT_TRUE(both[0].feature.isApprox(Eigen::Vector4f(0.0f, 1.0f, 1.0f, 0.0f)));  // partner: wb 2
  EXPECT_TRUE(both[1].feature.isApprox(Eigen::Vector4f(0.0f, 0.0f, 0.0f, 1.0f)));  // no partner: [0, f_hs]
  EXPECT_TRUE(both[2].feature.isApprox(Eigen::Vector4f(0.6f, 0.8f, 1.0f, 0.0f)));  // partner: wb 1
  const std::vector<Detection> hs = FuseDetections(d, FeatureParts::kHeadShoulder, false, TrackedBoxes::kHeadShoulder);
  EXPECT_TRUE(hs[1].feature.isApprox(Eigen::Vector2f(0.0f, 5.0f)));
  const std::vector<Detection> wb = FuseDetections(d, FeatureParts::kWholeBody, false, TrackedBoxes::kHeadShoulder);
  EXPECT_TRUE(wb[2].feature.isApprox(Eigen::Vector2f(3.0f, 4.0f)));
  EXPECT_EQ(wb[1].feature.norm(), 0.0f);
  // the tracked class is held to the threshold; with wb tracked, hs boxes are not (the authors' 0)
  const FrameDetections kept = KeepConfidentBoxes(d, 0.65, TrackedBoxes::kHeadShoulder);
  ASSERT_EQ(kept.hs.size(), 2u);
  EXPECT_EQ(kept.hs_confidence[1], 0.95);
  EXPECT_EQ(kept.hs_feature[1], d.hs_feature[1]);
  EXPECT_EQ(kept.wb.size(), 2u);
  EXPECT_EQ(KeepConfidentBoxes(d, 0.65).hs.size(), 3u);
  EXPECT_EQ(KeepConfidentBoxes(d, 0.88).wb.size(), 1u);
}

TEST(BuiltinEmbedderTest, ABatchGivesWhatOneCropAtATimeGives) {
  const BuiltinEmbedder embedder;
  std::vector<cv::Mat> crops;
  for (int k = 0; k < 7; ++k)
    crops.push_back(Person({20.0 * k, 40, 90}, {120, 160, 210}, {120, 60, 20.0 + 30 * k}, {30, 30, 30}));
  crops.push_back(cv::Mat());
  const std::vector<Eigen::VectorXf> batch = embedder.EmbedBatch(crops);
  ASSERT_EQ(batch.size(), crops.size());
  for (size_t k = 0; k + 1 < crops.size(); ++k) EXPECT_EQ(batch[k], embedder.Embed(crops[k])) << k;
  EXPECT_EQ(batch.back().norm(), 0.0f);
}

}  // namespace
}  // namespace tgrsim::tracker
