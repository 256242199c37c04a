#include "tracker/onnx_model.h"

#include <string>

#include "common/input_error.h"

namespace tgrsim::tracker {

cv::dnn::Net ReadOnnxModel(const std::filesystem::path& model, std::string_view key) {
  const std::string path = model.string();
  if (!std::filesystem::is_regular_file(model)) {
    throw InputError(path + ": no such model file" + (key.empty() ? std::string() : " (" + std::string(key) + ")"));
  }
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception& error) {
    throw InputError(path + ": OpenCV cannot load this ONNX model (" + std::string(TrimSpaces(error.err)) + ")");
  }
  if (net.empty()) throw InputError(path + ": OpenCV cannot load this ONNX model");
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  return net;
}

}  // namespace tgrsim::tracker
