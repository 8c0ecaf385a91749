#include "common/png_file.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <zlib.h>

#include "sfb/core/error.hpp"

namespace sfb::apps {
namespace {

// PNG (ISO/IEC 15948) written with zlib alone: OpenCV's image codecs load ~100 shared
// libraries at start-up (0.1 s per invocation of every tool that links them), and a plot
// needs none of their formats.
void put_u32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xff));
}

// One chunk: length, type, data, CRC-32 of type and data.
void put_chunk(std::string& png, const char (&type)[5], const std::string& data) {
  put_u32(png, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = png.size();
  png.append(type, 4);
  png += data;
  const auto* bytes = reinterpret_cast<const Bytef*>(png.data() + type_at);
  put_u32(png, static_cast<std::uint32_t>(crc32(0, bytes, static_cast<uInt>(4 + data.size()))));
}

}  // namespace

std::string encode_png(const cv::Mat& img) {
  if (img.type() != CV_8UC3 && img.type() != CV_8UC1)
    throw RuntimeError("encode_png: expected an 8-bit image of 1 or 3 channels");
  const int channels = img.channels();
  const std::size_t row_bytes = static_cast<std::size_t>(img.cols) * channels;
  // Filter type 0 (none) before every row; OpenCV's BGR order becomes PNG's RGB.
  std::vector<Bytef> raw;
  raw.reserve((row_bytes + 1) * img.rows);
  for (int r = 0; r < img.rows; ++r) {
    raw.push_back(0);
    const auto* row = img.ptr<std::uint8_t>(r);
    for (int c = 0; c < img.cols; ++c)
      if (channels == 3) {
        raw.push_back(row[3 * c + 2]);
        raw.push_back(row[3 * c + 1]);
        raw.push_back(row[3 * c]);
      } else {
        raw.push_back(row[c]);
      }
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<Bytef> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw RuntimeError("encode_png: zlib could not compress the image");

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  put_u32(header, static_cast<std::uint32_t>(img.cols));
  put_u32(header, static_cast<std::uint32_t>(img.rows));
  header.push_back(8);                      // bits per sample
  header.push_back(channels == 3 ? 2 : 0);  // colour type: RGB or grey
  header.append(std::string("\0\0\0", 3));  // deflate, adaptive filters, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", std::string(reinterpret_cast<const char*>(packed.data()), packed_size));
  put_chunk(png, "IEND", "");
  return png;
}

void write_png_atomically(const cv::Mat& img, const std::string& path) {
  const std::string png = encode_png(img);
  const std::string partial = path + ".partial.png";
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (!f) throw RuntimeError(path + ": cannot write the PNG");
  const bool written = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  if (std::fclose(f) != 0 || !written) {
    std::filesystem::remove(partial);
    throw RuntimeError(path + ": cannot write the PNG");
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw RuntimeError(path + ": cannot rename the PNG into place: " + ec.message());
}

}  // namespace sfb::apps
