// The plots' PNG writer: what it writes decodes (by OpenCV's codec, an independent reader)
// to the same pixels, for colour and grey images of odd sizes.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/png_file.hpp"

namespace {

cv::Mat pattern(int rows, int cols, int type) {
  cv::Mat img(rows, cols, type);
  cv::RNG rng(7);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  return img;
}

void expect_round_trip(const cv::Mat& img) {
  const std::string png = sfb::apps::encode_png(img);
  const std::vector<uchar> bytes(png.begin(), png.end());
  const cv::Mat back = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  ASSERT_EQ(back.type(), img.type());
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0);
}

TEST(PngFile, ColourImageDecodesToTheSamePixels) {
  expect_round_trip(pattern(37, 53, CV_8UC3));
}

TEST(PngFile, GreyImageDecodesToTheSamePixels) {
  expect_round_trip(pattern(5, 301, CV_8UC1));
}

TEST(PngFile, OtherDepthsAreRefused) {
  EXPECT_THROW(sfb::apps::encode_png(cv::Mat(4, 4, CV_32FC1)), std::exception);
}

TEST(PngFile, WritesThroughATemporaryNameAndLeavesNothingElse) {
  const auto dir = std::filesystem::temp_directory_path() / "sfb_test_png_file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.png").string();
  const cv::Mat img = pattern(8, 9, CV_8UC3);
  sfb::apps::write_png_atomically(img, path);
  EXPECT_EQ(cv::norm(cv::imread(path, cv::IMREAD_UNCHANGED), img, cv::NORM_INF), 0);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
