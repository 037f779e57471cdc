// Predefined names map to cv::aruco::getPredefinedDictionary. Custom
// dictionaries are parsed here rather than by Dictionary::readDictionary,
// which writes past its buffer when a bit string is longer than
// markersize^2.
#include "core/markers/aruco_dictionary.h"

#include <array>
#include <cmath>
#include <utility>

#include <opencv2/core.hpp>

namespace graspd::markers_internal {
namespace {

constexpr int kMaxCustomMarkers = 100000;
constexpr int kMaxMarkerSize = 16;

struct NamedDictionary {
  const char* name;
  cv::aruco::PREDEFINED_DICTIONARY_NAME id;
};

constexpr std::array<NamedDictionary, 21> kPredefined = {{
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
}};

Result<int> ReadInt(const cv::FileNode& root, const char* key, int lo, int hi, bool required,
                    int fallback) {
  const cv::FileNode node = root[key];
  if (node.empty() || node.isNone()) {
    if (!required) return fallback;
    return InvalidArgument("dictionary", std::string("custom dictionary lacks ") + key);
  }
  const double v = node.isInt() || node.isReal() ? node.real() : std::nan("");
  if (!(v >= lo && v <= hi) || v != std::floor(v)) {
    return InvalidArgument("dictionary", std::string("custom dictionary: ") + key +
                                             " must be a whole number in [" + std::to_string(lo) +
                                             ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

Result<cv::Ptr<cv::aruco::Dictionary>> ParseCustom(const std::string& text) {
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    return InvalidArgument("dictionary", std::string("neither a known name nor a custom "
                                                     "dictionary that parses: ") +
                                             e.what());
  }
  if (!fs.isOpened() || !fs.root().isMap()) {
    return InvalidArgument("dictionary", "neither a known name nor a custom dictionary");
  }
  const cv::FileNode root = fs.root();
  auto count = ReadInt(root, "nmarkers", 1, kMaxCustomMarkers, true, 0);
  if (!count.ok()) return count.error();
  auto size = ReadInt(root, "markersize", 2, kMaxMarkerSize, true, 0);
  if (!size.ok()) return size.error();
  auto max_correction = ReadInt(root, "maxCorrectionBits", 0, *size * *size, false, 0);
  if (!max_correction.ok()) return max_correction.error();

  const std::size_t bits = std::size_t(*size) * std::size_t(*size);
  cv::Mat bytes_list;
  for (int i = 0; i < *count; ++i) {
    const std::string key = "marker_" + std::to_string(i);
    const cv::FileNode node = root[key];
    if (!node.isString()) {
      return InvalidArgument("dictionary", "custom dictionary lacks the string " + key);
    }
    const std::string code = node.string();
    if (code.size() != bits || code.find_first_not_of("01") != std::string::npos) {
      return InvalidArgument("dictionary", "custom dictionary: " + key + " must be " +
                                               std::to_string(bits) + " characters of 0 and 1");
    }
    cv::Mat marker(*size, *size, CV_8UC1);
    for (std::size_t j = 0; j < bits; ++j) marker.data[j] = code[j] == '1' ? 1 : 0;
    bytes_list.push_back(cv::aruco::Dictionary::getByteListFromBits(marker));
  }
  return cv::makePtr<cv::aruco::Dictionary>(bytes_list, *size, *max_correction);
}

}  // namespace

Result<cv::Ptr<cv::aruco::Dictionary>> ResolveDictionary(const std::string& dictionary) {
  for (const NamedDictionary& d : kPredefined) {
    if (dictionary == d.name) return cv::aruco::getPredefinedDictionary(d.id);
  }
  if (dictionary.find('\n') == std::string::npos && dictionary.find(':') == std::string::npos) {
    return InvalidArgument("dictionary", "unknown dictionary name \"" + dictionary.substr(0, 64) +
                                             "\" (expected e.g. DICT_6X6_250 or a custom "
                                             "dictionary's YAML)");
  }
  return ParseCustom(dictionary);
}

}  // namespace graspd::markers_internal
