#include "apps/draw_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/commands.h"
#include "common/input_error.h"
#include "dataset/mot_file.h"
#include "dataset/seqinfo.h"
#include "harness/report_images.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

struct DrawArguments {
  std::string sequence;
  int frame{1};
  std::string tracker;
  std::string out;
};

// MOTChallenge boxes are 1-based: pixel column left - 1 is the first one covered.
cv::Rect ToRect(const dataset::MotRow& row) {
  const int x0 = static_cast<int>(std::floor(row.x - 1.0));
  const int y0 = static_cast<int>(std::floor(row.y - 1.0));
  const int x1 = static_cast<int>(std::ceil(row.x - 1.0 + row.width)) - 1;
  const int y1 = static_cast<int>(std::ceil(row.y - 1.0 + row.height)) - 1;
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1));
}

void Label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 4);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2);
}

void RunDraw(const DrawArguments& args) {
  const fs::path dir = args.sequence;
  const dataset::SeqInfo info = dataset::ReadSeqInfo(dir / "seqinfo.ini");
  if (args.frame < 1 || args.frame > info.seq_length) {
    throw InputError("draw: --frame must lie in 1.." + std::to_string(info.seq_length) + ", got " + std::to_string(args.frame));
  }
  char name[32];
  std::snprintf(name, sizeof(name), "%06d", args.frame);
  const fs::path image_path = dir / info.image_dir / (name + info.image_ext);
  cv::Mat image = cv::imread(image_path.string(), cv::IMREAD_COLOR);
  if (image.empty()) throw InputError(image_path.string() + ": no such image (generated with --no-images?)");
  const auto wb = dataset::ReadMotFile(dir / "gt" / "gt.txt", dataset::MotFileKind::kGroundTruth, info.seq_length);
  std::vector<dataset::MotRow> hs;
  if (fs::exists(dir / "gt" / "gt_hs.txt")) {
    hs = dataset::ReadMotFile(dir / "gt" / "gt_hs.txt", dataset::MotFileKind::kGroundTruth, info.seq_length);
  }
  for (const dataset::MotRow& row : hs) {
    if (row.frame_index == args.frame) cv::rectangle(image, ToRect(row), cv::Scalar(0, 230, 255), 2);
  }
  for (const dataset::MotRow& row : wb) {
    if (row.frame_index != args.frame) continue;
    const cv::Scalar colour = row.zero_marked != 0 ? harness::IdColour(row.id) : cv::Scalar(150, 150, 150);
    const cv::Rect rect = ToRect(row);
    cv::rectangle(image, rect, colour, 2);
    char text[48];
    std::snprintf(text, sizeof(text), "%d %.0f%%", row.id, 100.0 * row.visibility);
    Label(image, text, {rect.x + 2, std::max(14, rect.y - 6)}, colour);
  }
  if (!args.tracker.empty()) {
    for (const dataset::MotRow& row : dataset::ReadMotFile(args.tracker, dataset::MotFileKind::kTracker, info.seq_length)) {
      if (row.frame_index != args.frame) continue;
      const cv::Rect rect = ToRect(row);
      cv::rectangle(image, rect, cv::Scalar(255, 255, 255), 1);
      Label(image, "t" + std::to_string(row.id), {rect.x + 2, rect.y + rect.height - 6}, cv::Scalar(255, 255, 255));
    }
  }
  const fs::path out = args.out;
  const fs::path temporary = out.parent_path() / (".tmp-tgrsim-" + out.filename().string());
  if (!cv::imwrite(temporary.string(), image)) throw InputError(out.string() + ": cannot be written");
  std::error_code error;
  fs::rename(temporary, out, error);
  if (error) {
    fs::remove(temporary, error);
    throw InputError(out.string() + ": cannot be written");
  }
  std::cout << "Drew frame " << args.frame << " of " << dir.string() << " into " << out.string() << "\n";
}

}  // namespace

void AddDrawCommand(CLI::App& app) {
  auto args = std::make_shared<DrawArguments>();
  CLI::App* cmd = app.add_subcommand("draw", std::string(CommandSummary("draw")));
  cmd->add_option("sequence", args->sequence, "Sequence folder (seqinfo.ini, img1/, gt/)")->required();
  cmd->add_option("--frame", args->frame, "Frame number (1-based)");
  cmd->add_option("--tracker", args->tracker, "A MOTChallenge tracker file to draw too");
  cmd->add_option("--out", args->out, "PNG (or JPEG) file to write")->required();
  cmd->callback([args] { RunDraw(*args); });
}

}  // namespace tgrsim::apps
