#include "sfb/pept/lor_input.hpp"

#include <algorithm>
#include <cmath>

#include "sfb/core/error.hpp"
#include "sfb/pept/big_buffer.hpp"
#include "sfb/schema/h5.hpp"

namespace sfb::pept {
namespace {

// Room for n lines, as huge pages where the system offers them.
void allocate(LorSet& l, std::size_t n) {
  reserve_large(l.time, n);
  reserve_large(l.start, n);
  reserve_large(l.end, n);
  l.time.resize(n);
  l.start.resize(n);
  l.end.resize(n);
}

std::string row_place(const PeptText& text, std::size_t i) {
  return "line " + std::to_string(text.table.line_of_row[i]);
}

std::string first_row(const PeptText& text) {
  return row_place(text, 0);
}

LorRecording from_adac(const PeptText& text, const AdacHeader& h, const LorReadOptions& o) {
  if (text.columns() != 5)
    throw InputError(text.file, first_row(text),
                     "expected 5 columns t x1 y1 x2 y2 (ADAC Forte, ms and mm), found " +
                         std::to_string(text.columns()));
  double separation = 0;
  if (o.separation) {
    separation = *o.separation;
  } else if (h.separation_mm) {
    separation = *h.separation_mm * 1e-3;
  } else {
    throw InputError(text.file, "header",
                     "expected a 'Separation= <mm>' line giving the screen separation (or the "
                     "--separation option)");
  }
  if (!(separation > 0))
    throw InputError(text.file, o.separation ? "--separation" : "header Separation",
                     "expected a positive screen separation");
  const CameraFrame frame = o.frame_for(true);
  LorRecording r;
  r.format = "adac";
  r.adac = h;
  const auto& c = text.table.columns;
  const std::size_t n = text.table.rows();
  allocate(r.lors, n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    r.lors.time[i] = 1e-3 * c[0][i];
    r.lors.start[i] = frame.to_lab({1e-3 * c[1][i], 1e-3 * c[2][i], 0.0});
    r.lors.end[i] = frame.to_lab({1e-3 * c[3][i], 1e-3 * c[4][i], separation});
  }
  return r;
}

LorRecording from_csv(const PeptText& text, const LorReadOptions& o) {
  if (text.columns() != 7)
    throw InputError(text.file, first_row(text),
                     "expected 7 columns t x1 y1 z1 x2 y2 z2 (lines of response), found " +
                         std::to_string(text.columns()));
  const double ts = time_unit_factor(o.time_unit, "--time-unit");
  const double ls = length_unit_factor(o.length_unit, "--length-unit");
  const CameraFrame frame = o.frame_for(false);
  LorRecording r;
  r.format = "lors-csv";
  const auto& c = text.table.columns;
  const std::size_t n = text.table.rows();
  allocate(r.lors, n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    r.lors.time[i] = ts * c[0][i];
    r.lors.start[i] = frame.to_lab({ls * c[1][i], ls * c[2][i], ls * c[3][i]});
    r.lors.end[i] = frame.to_lab({ls * c[4][i], ls * c[5][i], ls * c[6][i]});
  }
  return r;
}

}  // namespace

CameraFrame LorReadOptions::frame_for(bool adac) const {
  CameraFrame f = parse_axes(axes == "auto" ? (adac ? "xzy" : "xyz") : axes, "--axes");
  f.offset = offset;
  return f;
}

InputFormat parse_input_format(const std::string& name) {
  if (name == "auto") return InputFormat::kAuto;
  if (name == "adac") return InputFormat::kAdac;
  if (name == "lors") return InputFormat::kLorCsv;
  if (name == "positions") return InputFormat::kPositions;
  throw InputError("", "--format", "expected auto, adac, lors or positions, found '" + name + "'");
}

void check_lors(const LorSet& l, const std::string& file,
                const std::function<std::string(std::size_t)>& place_of) {
  if (l.size() == 0) throw InputError(file, "", "expected lines of response, found none");
  const auto backwards = [&](std::size_t i) { return i > 0 && l.time[i] < l.time[i - 1]; };
  const auto point = [&](std::size_t i) { return norm(l.end[i] - l.start[i]) == 0; };
  std::size_t first_bad = l.size();  // searched on the threads, reported as one pass would
#pragma omp parallel for schedule(static) reduction(min : first_bad)
  for (std::size_t i = 0; i < l.size(); ++i)
    if (backwards(i) || point(i)) first_bad = std::min(first_bad, i);
  if (first_bad == l.size()) return;
  const std::size_t i = first_bad;
  if (backwards(i))
    throw InputError(file, place_of(i),
                     "expected non-decreasing times, found " + std::to_string(l.time[i]) +
                         " s after " + std::to_string(l.time[i - 1]) + " s");
  throw InputError(file, place_of(i), "expected the two ends of a line of response to differ");
}

LorRecording lors_from_text(const PeptText& text, const LorReadOptions& o) {
  const AdacHeader h = parse_adac_header(text.preamble);
  LorRecording r;
  if (o.format == InputFormat::kAdac || (o.format == InputFormat::kAuto && h.present)) {
    r = from_adac(text, h, o);
    r.header = text.preamble;
  } else if (o.format == InputFormat::kLorCsv ||
             (o.format == InputFormat::kAuto && text.columns() == 7)) {
    r = from_csv(text, o);
  } else {
    throw InputError(text.file, first_row(text),
                     "expected lines of response: 7 columns t x1 y1 z1 x2 y2 z2, or the ADAC Forte "
                     "format (a header with 'Separation=', rows t x1 y1 x2 y2); found " +
                         std::to_string(text.columns()) + " columns");
  }
  r.source = text.file;
  check_lors(r.lors, text.file, [&](std::size_t i) { return row_place(text, i); });
  return r;
}

LorRecording lors_from_hdf5(const std::string& file, const std::string& group) {
  const schema::File f = schema::File::open_read(file);
  const schema::Group g = f.root().group(group);
  const schema::Dataset t = g.dataset("time"), a = g.dataset("start"), b = g.dataset("end");
  const std::size_t n = t.size();
  for (const schema::Dataset* d : {&a, &b})
    if (d->shape() != schema::Shape{n, 3})
      throw InputError(file, d->path(), "expected [" + std::to_string(n) + "][3] like time");
  LorRecording r;
  r.source = file + ":" + group;
  r.format = "hdf5";
  r.lors.time = t.read<double>();
  const std::vector<double> sa = a.read<double>(), sb = b.read<double>();
  r.lors.start.resize(n);
  r.lors.end.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    r.lors.start[i] = {sa[3 * i], sa[3 * i + 1], sa[3 * i + 2]};
    r.lors.end[i] = {sb[3 * i], sb[3 * i + 1], sb[3 * i + 2]};
  }
  for (std::size_t i = 0; i < n; ++i)
    for (double v : {r.lors.time[i], sa[3 * i], sa[3 * i + 1], sa[3 * i + 2], sb[3 * i],
                     sb[3 * i + 1], sb[3 * i + 2]})
      if (!std::isfinite(v))
        throw InputError(file, group + " row " + std::to_string(i), "expected finite numbers");
  check_lors(r.lors, file,
             [&](std::size_t i) { return group + "/time[" + std::to_string(i) + "]"; });
  return r;
}

}  // namespace sfb::pept
