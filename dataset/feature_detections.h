#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/mot_file.h"

namespace tgrsim::dataset {

// One detection with its appearance feature, in deep_sort's layout: the 10 MOTChallenge detection
// columns (frame, -1, x, y, w, h, confidence, x, y, z) followed by the feature values.
struct FeatureDetection {
  MotRow row;
  std::vector<float> feature;
};

// Parses detections with features from a deep_sort .npy array (rows = detections).
// Every row must have the same number of columns (at least 11); the first 10 are checked as
// MOTChallenge detection columns (frame in 1..seq_length, finite values, w and h >= 0). Messages
// name the file and the row ("det_wb.npy:12: ..." for row 12, counted from 1).
std::vector<FeatureDetection> ParseFeatureNpy(std::string_view bytes, std::string_view file_label, int seq_length);

// Parses the same layout written as text, one detection per line, comma- or space-separated; every
// line must have as many columns as the first. Messages name the file and the line.
std::vector<FeatureDetection> ParseFeatureText(std::string_view text, std::string_view file_label, int seq_length);

// Reads a detection + feature file: .npy by its extension, text otherwise.
std::vector<FeatureDetection> ReadFeatureDetections(const std::filesystem::path& path, int seq_length);

// Returns the detections as a deep_sort .npy array (float64 as deep_sort writes it, 10 + dimension columns); every feature
// must have the same dimension.
std::string FormatFeatureNpy(const std::vector<FeatureDetection>& detections);

}  // namespace tgrsim::dataset
