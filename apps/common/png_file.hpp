#pragma once
// A PNG written through a temporary name and renamed into place (no half-written picture).
#include <opencv2/core.hpp>
#include <string>

namespace sfb::apps {

// The PNG file's bytes of an 8-bit grey or BGR image.
std::string encode_png(const cv::Mat& img);

void write_png_atomically(const cv::Mat& img, const std::string& path);

}  // namespace sfb::apps
