#include "dataset/coco_file.h"

#include <array>
#include <cmath>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

using nlohmann::json;

// The file's JSON, or InputError with the parser's line and column.
json ParseJson(std::string_view text, std::string_view file_label) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: ..."
    std::string what = e.what();
    const size_t at = what.find("parse error");
    throw InputError(std::string(file_label) + ": not JSON (" + (at == std::string::npos ? what : what.substr(at)) + ")");
  }
}

// Reads typed fields of one record and names the record in every message.
class Record {
 public:
  Record(const json& value, std::string_view file_label, std::string where)
      : value_(value), label_(file_label), where_(std::move(where)) {
    if (!value_.is_object()) Fail("expected an object, got " + std::string(value_.type_name()));
  }

  [[noreturn]] void Fail(const std::string& message) const { throw InputError(label_ + ": " + where_ + ": " + message); }

  bool Has(const char* key) const { return value_.contains(key); }

  double Number(const char* key) const {
    const json& v = Field(key);
    if (!v.is_number()) Fail(std::string(key) + " must be a number, got " + v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x)) Fail(std::string(key) + " must be finite, got " + v.dump());
    return x;
  }

  long Integer(const char* key) const {
    const json& v = Field(key);
    if (!v.is_number_integer()) Fail(std::string(key) + " must be an integer, got " + v.dump());
    return v.get<long>();
  }

  std::string Text(const char* key) const {
    const json& v = Field(key);
    if (!v.is_string()) Fail(std::string(key) + " must be a string, got " + v.dump());
    return v.get<std::string>();
  }

  // bbox [x, y, w, h]: four finite numbers, w and h >= 0
  std::array<double, 4> Box(const char* key) const {
    const json& v = Field(key);
    if (!v.is_array() || v.size() != 4) Fail(std::string(key) + " must be [x, y, width, height], got " + v.dump());
    std::array<double, 4> box{};
    for (size_t k = 0; k < 4; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) {
        Fail(std::string(key) + " must hold four finite numbers, got " + v.dump());
      }
      box[k] = v[k].get<double>();
    }
    if (box[2] < 0.0 || box[3] < 0.0) Fail(std::string(key) + ": width and height must be >= 0, got " + v.dump());
    return box;
  }

 private:
  const json& Field(const char* key) const {
    const auto found = value_.find(key);
    if (found == value_.end()) Fail(std::string("missing '") + key + "'");
    return *found;
  }

  const json& value_;
  std::string label_;
  std::string where_;
};

const json& Section(const json& root, const char* key, std::string_view file_label) {
  if (!root.is_object()) throw InputError(std::string(file_label) + ": not a COCO file (the top level is not an object)");
  const auto found = root.find(key);
  if (found == root.end() || !found->is_array()) {
    throw InputError(std::string(file_label) + ": not a COCO file (no '" + key + "' list)");
  }
  return *found;
}

std::string At(const char* section, size_t index) { return std::string(section) + "[" + std::to_string(index) + "]"; }

}  // namespace

CocoDataset ParseCocoDataset(std::string_view text, std::string_view file_label) {
  const json root = ParseJson(text, file_label);
  CocoDataset dataset;
  std::set<int> categories;
  const json& category_list = Section(root, "categories", file_label);
  for (size_t k = 0; k < category_list.size(); ++k) {
    const Record r(category_list[k], file_label, At("categories", k));
    CocoCategory c{static_cast<int>(r.Integer("id")), r.Text("name")};
    if (!categories.insert(c.id).second) r.Fail("duplicate category id " + std::to_string(c.id));
    dataset.categories.push_back(std::move(c));
  }
  std::set<long> images;
  const json& image_list = Section(root, "images", file_label);
  for (size_t k = 0; k < image_list.size(); ++k) {
    const Record r(image_list[k], file_label, At("images", k));
    CocoImage image;
    image.id = r.Integer("id");
    image.file_name = r.Text("file_name");
    image.width = static_cast<int>(r.Integer("width"));
    image.height = static_cast<int>(r.Integer("height"));
    if (image.width <= 0 || image.height <= 0) {
      r.Fail("width and height must be positive, got " + std::to_string(image.width) + " x " + std::to_string(image.height));
    }
    if (r.Has("sequence")) image.sequence = r.Text("sequence");
    if (r.Has("frame")) image.frame = static_cast<int>(r.Integer("frame"));
    if (!images.insert(image.id).second) r.Fail("duplicate image id " + std::to_string(image.id));
    dataset.images.push_back(std::move(image));
  }
  std::set<long> ids;
  const json& annotation_list = Section(root, "annotations", file_label);
  for (size_t k = 0; k < annotation_list.size(); ++k) {
    const Record r(annotation_list[k], file_label, At("annotations", k));
    CocoAnnotation a;
    a.id = r.Integer("id");
    if (a.id <= 0) r.Fail("id must be positive, got " + std::to_string(a.id));
    if (!ids.insert(a.id).second) r.Fail("duplicate annotation id " + std::to_string(a.id));
    a.image_id = r.Integer("image_id");
    if (!images.count(a.image_id)) r.Fail("image_id " + std::to_string(a.image_id) + " is not in 'images'");
    a.category_id = static_cast<int>(r.Integer("category_id"));
    if (!categories.count(a.category_id)) r.Fail("category_id " + std::to_string(a.category_id) + " is not in 'categories'");
    const std::array<double, 4> box = r.Box("bbox");
    a.x = box[0];
    a.y = box[1];
    a.width = box[2];
    a.height = box[3];
    a.area = r.Has("area") ? r.Number("area") : a.width * a.height;
    if (r.Has("iscrowd")) a.iscrowd = r.Integer("iscrowd") != 0;
    if (r.Has("track_id")) a.track_id = static_cast<int>(r.Integer("track_id"));
    if (r.Has("visibility")) {
      a.visibility = r.Number("visibility");
      if (a.visibility < 0.0 || a.visibility > 1.0) r.Fail("visibility must lie in [0, 1], got " + ShortestText(a.visibility));
    }
    if (r.Has("truncation")) {
      a.truncation = r.Number("truncation");
      if (a.truncation < 0.0 || a.truncation > 1.0) r.Fail("truncation must lie in [0, 1], got " + ShortestText(a.truncation));
    }
    dataset.annotations.push_back(a);
  }
  return dataset;
}

CocoDataset ReadCocoDataset(const std::filesystem::path& path) { return ParseCocoDataset(ReadTextFile(path), path.string()); }

std::vector<CocoResult> ParseCocoResults(std::string_view text, std::string_view file_label, const CocoDataset& dataset) {
  const json root = ParseJson(text, file_label);
  if (!root.is_array()) throw InputError(std::string(file_label) + ": not a COCO results file (the top level is not a list)");
  std::set<long> images;
  for (const CocoImage& image : dataset.images) images.insert(image.id);
  std::set<int> categories;
  for (const CocoCategory& c : dataset.categories) categories.insert(c.id);
  std::vector<CocoResult> results;
  for (size_t k = 0; k < root.size(); ++k) {
    const Record r(root[k], file_label, "[" + std::to_string(k) + "]");
    CocoResult d;
    d.image_id = r.Integer("image_id");
    if (!images.count(d.image_id)) r.Fail("image_id " + std::to_string(d.image_id) + " is not an image of the ground truth");
    d.category_id = static_cast<int>(r.Integer("category_id"));
    if (!categories.count(d.category_id))
      r.Fail("category_id " + std::to_string(d.category_id) + " is not a category of the ground truth");
    const std::array<double, 4> box = r.Box("bbox");
    d.x = box[0];
    d.y = box[1];
    d.width = box[2];
    d.height = box[3];
    d.score = r.Number("score");
    results.push_back(d);
  }
  return results;
}

std::vector<CocoResult> ReadCocoResults(const std::filesystem::path& path, const CocoDataset& dataset) {
  return ParseCocoResults(ReadTextFile(path), path.string(), dataset);
}

std::string FormatCocoResults(const std::vector<CocoResult>& results) {
  std::string text = "[";
  for (size_t k = 0; k < results.size(); ++k) {
    const CocoResult& d = results[k];
    const json line = {
        {"image_id", d.image_id}, {"category_id", d.category_id}, {"bbox", {d.x, d.y, d.width, d.height}}, {"score", d.score}};
    text += (k == 0 ? "\n" : ",\n") + line.dump();
  }
  return text + "\n]\n";
}

}  // namespace tgrsim::dataset
