#pragma once

#include <filesystem>
#include <string_view>

#include <opencv2/dnn.hpp>

namespace tgrsim::tracker {

// Reads an ONNX model into OpenCV DNN (its own CPU backend). Throws InputError naming the file when
// it is missing (with `key`, the config key that named it, when not empty) or OpenCV cannot load it.
cv::dnn::Net ReadOnnxModel(const std::filesystem::path& model, std::string_view key = {});

}  // namespace tgrsim::tracker
