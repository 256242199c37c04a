#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tgrsim::dataset {

// One image of a COCO detection file.
struct CocoImage {
  long id{0};
  std::string file_name;  // relative to the data folder
  int width{0};
  int height{0};
  std::string sequence;  // det-data's attributes (empty / 0 when absent)
  int frame{0};
};

// One ground-truth box of a COCO detection file, with det-data's attributes.
struct CocoAnnotation {
  long id{0};
  long image_id{0};
  int category_id{0};
  double x{0.0};  // bbox, 0-based pixel-edge coordinates
  double y{0.0};
  double width{0.0};
  double height{0.0};
  double area{0.0};
  bool iscrowd{false};
  int track_id{0};         // 0 when absent
  double visibility{1.0};  // 1 when absent
  double truncation{0.0};  // 0 when absent
};

struct CocoCategory {
  int id{0};
  std::string name;
};

struct CocoDataset {
  std::vector<CocoImage> images;
  std::vector<CocoAnnotation> annotations;
  std::vector<CocoCategory> categories;
};

// One detection of a COCO results file (a list of {image_id, category_id, bbox, score}).
struct CocoResult {
  long image_id{0};
  int category_id{0};
  double x{0.0};
  double y{0.0};
  double width{0.0};
  double height{0.0};
  double score{0.0};
};

// Parses a COCO detection file (images, annotations, categories). Throws InputError naming
// file_label and the bad record ("annotations[12].bbox: ...") for JSON that does not parse (with
// its line and column), a missing section, a missing or mistyped field, a negative size, a
// visibility outside [0, 1], an annotation of an unknown image or category, or duplicate ids.
CocoDataset ParseCocoDataset(std::string_view text, std::string_view file_label);
CocoDataset ReadCocoDataset(const std::filesystem::path& path);

// Parses a COCO results file; checks as ParseCocoDataset (a finite score, an image and category of
// `dataset`).
std::vector<CocoResult> ParseCocoResults(std::string_view text, std::string_view file_label, const CocoDataset& dataset);
std::vector<CocoResult> ReadCocoResults(const std::filesystem::path& path, const CocoDataset& dataset);

// The text of a COCO results file (a JSON list, one detection per line).
std::string FormatCocoResults(const std::vector<CocoResult>& results);

}  // namespace tgrsim::dataset
