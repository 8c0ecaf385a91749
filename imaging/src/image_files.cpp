#include "sfb/imaging/image_files.hpp"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "sfb/core/error.hpp"
#include "sfb/core/input_files.hpp"

namespace sfb::imaging {
namespace {

// OpenCV logs its own warnings for unreadable files; sfb reports them itself.
void quiet_opencv() {
  static const bool once = [] {
    // Our messages say what is wrong with a file; OpenCV's own log lines (a truncated image:
    // "imread_(...): can't read data") would only come before them.
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)once;
}

// The last run of digits in the file's name (without folder and extension).
std::optional<long long> frame_number(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  const auto end = stem.find_last_of("0123456789");
  if (end == std::string::npos) return std::nullopt;
  auto begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  if (end + 1 - begin > 18) return std::nullopt;
  return std::stoll(stem.substr(begin, end + 1 - begin));
}

}  // namespace

std::vector<std::string> expand_image_glob(const std::string& pattern) {
  glob_t g{};
  const int status = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> files;
  if (status == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
  globfree(&g);
  if (files.empty()) {
    if (std::filesystem::exists(pattern)) return {pattern};
    throw InputError(pattern, "", "no image file matches (expected a file or a glob of frames)");
  }
  std::vector<std::pair<long long, std::string>> numbered;
  for (const std::string& f : files) {
    const auto n = frame_number(f);
    if (!n) return files;  // glob() already sorted them by name
    numbered.emplace_back(*n, f);
  }
  std::sort(numbered.begin(), numbered.end());
  for (std::size_t i = 1; i < numbered.size(); ++i) {
    if (numbered[i].first == numbered[i - 1].first)
      throw InputError(pattern, "",
                       "two frames carry the number " + std::to_string(numbered[i].first) + ": " +
                           numbered[i - 1].second + " and " + numbered[i].second);
    if (numbered[i].first != numbered[i - 1].first + 1)
      throw InputError(pattern, "",
                       "frame " + std::to_string(numbered[i - 1].first + 1) +
                           " is missing (the numbered files jump from " + numbered[i - 1].second +
                           " to " + numbered[i].second + ")");
  }
  files.clear();
  for (auto& [n, f] : numbered) files.push_back(std::move(f));
  return files;
}

LoadedImage read_image_file(const std::string& path) {
  quiet_opencv();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "", "cannot open the file (expected an image file)");
  record_input_file(path);
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception&) {
    m = cv::Mat();
  }
  if (m.empty())
    throw InputError(path, "", "expected an image OpenCV can read (PNG, TIFF, BMP, PGM)");
  if (m.depth() != CV_8U && m.depth() != CV_16U)
    throw InputError(path, "", "expected an 8 or 16 bit image");
  if (m.channels() == 3) cv::cvtColor(m, m, cv::COLOR_BGR2GRAY);
  if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2GRAY);
  if (m.channels() != 1) throw InputError(path, "", "expected a grey or colour image");
  LoadedImage out;
  out.bit_depth = m.depth() == CV_16U ? 16 : 8;
  out.image = Image(m.cols, m.rows);
  cv::Mat dst(m.rows, m.cols, CV_32F, out.image.pixels.data());
  m.convertTo(dst, CV_32F);
  return out;
}

void write_image_file(const std::string& path, const Image& image, int bit_depth) {
  quiet_opencv();
  const float top = full_scale(bit_depth);
  cv::Mat m(image.height, image.width, bit_depth == 16 ? CV_16U : CV_8U);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float v = std::clamp(std::round(image.at(x, y)), 0.0f, top);
      if (bit_depth == 16)
        m.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(v);
      else
        m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(v);
    }
  bool ok = false;
  try {
    ok = cv::imwrite(path, m);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw RuntimeError(path + ": cannot write the image");
}

}  // namespace sfb::imaging
