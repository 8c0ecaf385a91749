#include "sfb/validation/technique_errors.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>

#include "sfb/core/error.hpp"
#include "sfb/imaging/camera_truth.hpp"
#include "sfb/imaging/comparison.hpp"
#include "sfb/imaging/detection_output.hpp"
#include "sfb/imaging/piv_output.hpp"
#include "sfb/pept/compare.hpp"
#include "sfb/pept/pept_output.hpp"
#include "sfb/pept/tracer_path.hpp"
#include "sfb/schema/timeseries.hpp"

namespace sfb::validation {
namespace {

using Frames = std::vector<std::vector<double>>;

schema::File open_file(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw InputError(path, "", "expected the measurement chain's file (measure_case.sh)");
  return schema::File::open_read(path);
}

// [from, to) frame ranges of the kSegments consecutive parts of n frames.
std::vector<std::pair<std::size_t, std::size_t>> frame_segments(std::size_t n) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (int k = 0; k < kSegments; ++k) out.emplace_back(k * n / kSegments, (k + 1) * n / kSegments);
  return out;
}

// The value over the whole record and the standard error of its segments' values.
ValueAndError over_frames(std::size_t frames,
                          const std::function<double(std::size_t, std::size_t)>& of) {
  if (frames < static_cast<std::size_t>(2 * kSegments))
    throw InputError("expected at least " + std::to_string(2 * kSegments) + " frames, found " +
                     std::to_string(frames));
  std::vector<double> v;
  for (const auto& [a, b] : frame_segments(frames)) v.push_back(of(a, b));
  return {of(0, frames), standard_error(v)};
}

template <class T>
void keep_frames(std::vector<T>& v, std::size_t a, std::size_t b) {
  v = std::vector<T>(v.begin() + a, v.begin() + b);
}

// ---- The run's fields, pooled per x-z cell -------------------------------------------------

struct CellGrid {
  int nx = 0, ny = 0, nz = 0;
  double dx = 0, dz = 0, x0 = 0, z0 = 0;
  std::size_t cells() const { return static_cast<std::size_t>(nx) * nz; }
  // The x-z cell holding (x, z); -1 outside.
  long cell_of(double x, double z) const {
    const long i = static_cast<long>(std::floor((x - x0) / dx));
    const long k = static_cast<long>(std::floor((z - z0) / dz));
    if (i < 0 || i >= nx || k < 0 || k >= nz) return -1;
    return k * nx + i;
  }
};

CellGrid read_grid(const schema::Group& field) {
  const std::vector<std::int64_t> n = field.group("grid").dataset("shape").read<std::int64_t>();
  const std::vector<double> h = field.group("grid").dataset("spacing").read<double>();
  const std::vector<double> o = field.group("grid").dataset("origin").read<double>();
  CellGrid g;
  g.nx = static_cast<int>(n.at(0));
  g.ny = static_cast<int>(n.at(1));
  g.nz = static_cast<int>(n.at(2));
  g.dx = h.at(0);
  g.dz = h.at(2);
  g.x0 = o.at(0);
  g.z0 = o.at(2);
  return g;
}

// A field of the run: its frames' times and values [T][nz*ny*nx*components].
struct RunField {
  CellGrid grid;
  int components = 1;
  std::vector<double> time;
  Frames value;
};

RunField read_field(const schema::Group& root, const std::string& run, const std::string& name,
                    int components) {
  const std::string path = "fields/" + name;
  if (!root.has_group(path))
    throw InputError(run, "/" + path, "expected the run's field frames ([output] fields)");
  const schema::Group g = root.group(path);
  RunField f;
  f.grid = read_grid(g);
  f.components = components;
  const schema::SeriesView s = schema::open_series(g);
  f.time = s.time;
  for (std::size_t i = 0; i < s.frames(); ++i) f.value.push_back(s.read_frame<double>(i));
  return f;
}

// Component c of a field (solids fraction: 1 - porosity) averaged over the frames in
// [from, to] and over the depth: [nz*nx].
std::vector<double> field_mean(const RunField& f, int c, double from, double to, bool solids) {
  const CellGrid& g = f.grid;
  std::vector<double> sum(g.cells(), 0.0);
  std::size_t frames = 0;
  const double slack = 1e-9;
  for (std::size_t t = 0; t < f.time.size(); ++t) {
    if (f.time[t] < from - slack || f.time[t] > to + slack) continue;
    ++frames;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const std::size_t cell = (static_cast<std::size_t>(k) * g.ny + j) * g.nx + i;
          const double v = f.value[t][cell * f.components + c];
          sum[static_cast<std::size_t>(k) * g.nx + i] += solids ? 1 - v : v;
        }
  }
  if (frames == 0)
    throw InputError("expected field frames between t = " + number_text(from) + " and " +
                     number_text(to) + " s");
  for (double& s : sum) s /= static_cast<double>(frames) * g.ny;
  return sum;
}

// Per-position values (positions x[NX], z[NZ], values [NZ*NX*components], component c) averaged
// into the grid's x-z cells; NaN where no position falls.
std::vector<double> pooled(const CellGrid& g, const std::vector<double>& x,
                           const std::vector<double>& z, const std::vector<double>& mean,
                           int components, int c) {
  std::vector<double> sum(g.cells(), 0.0), count(g.cells(), 0.0);
  for (std::size_t k = 0; k < z.size(); ++k)
    for (std::size_t i = 0; i < x.size(); ++i) {
      const long cell = g.cell_of(x[i], z[k]);
      if (cell < 0) continue;
      sum[cell] += mean[(k * x.size() + i) * components + c];
      count[cell] += 1;
    }
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = count[k] > 0 ? sum[k] / count[k] : NAN;
  return sum;
}

// Bias or RMS of measured - field over the cells of `mask` that the measurement covers.
double cell_error(const std::vector<double>& measured, const std::vector<double>& field,
                  const std::vector<bool>& mask, bool rms) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < measured.size(); ++k) {
    if (!mask[k] || std::isnan(measured[k])) continue;
    const double d = measured[k] - field[k];
    s += rms ? d * d : d;
    ++n;
  }
  if (n == 0) throw InputError("no cell of the bed is covered by the measurement");
  return rms ? std::sqrt(s / n) : s / n;
}

std::vector<double> frame_mean(const Frames& frames, std::size_t a, std::size_t b) {
  std::vector<double> m(frames.at(a).size(), 0.0);
  for (std::size_t t = a; t < b; ++t)
    for (std::size_t k = 0; k < m.size(); ++k) m[k] += frames[t][k];
  for (double& v : m) v /= static_cast<double>(b - a);
  return m;
}

// The cells compared with the fields: the run's time-mean solids fraction over the record.
std::vector<bool> bed_cells(const RunField& porosity, double from, double to) {
  const std::vector<double> s = field_mean(porosity, 0, from, to, true);
  std::vector<bool> mask(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) mask[k] = s[k] >= kFieldMinimumSolids;
  return mask;
}

// ---- The measurements ----------------------------------------------------------------------

imaging::TruthData read_camera(const std::string& path) {
  const schema::File f = open_file(path);
  return imaging::read_truth(f.root().group("images/front"));
}
imaging::DetectionData read_detection(const std::string& path) {
  const schema::File f = open_file(path);
  return imaging::read_detection(f.root().group("measurements/detection"));
}
imaging::PivData read_piv(const std::string& path) {
  const schema::File f = open_file(path);
  return imaging::read_piv(f.root().group("measurements/piv"));
}

ValueAndError detection_error(Measure m, const TechniqueFiles& files) {
  const imaging::TruthData truth = read_camera(files.camera);
  const imaging::DetectionData all = read_detection(files.detection);
  return over_frames(all.time.size(), [&](std::size_t a, std::size_t b) {
    imaging::DetectionData d = all;
    keep_frames(d.time, a, b), keep_frames(d.eps_2d, a, b), keep_frames(d.eps_3d, a, b);
    const imaging::DetectionComparison c = imaging::compare_detection(truth, d);
    if (m == Measure::kDetectionEps2d) return c.eps_2d.rms;
    return m == Measure::kDetectionEps3dBias ? c.eps_3d.bias : c.eps_3d.rms;
  });
}

ValueAndError piv_error(Measure m, const TechniqueFiles& files) {
  const imaging::TruthData truth = read_camera(files.camera);
  const imaging::PivData all = read_piv(files.piv);
  return over_frames(all.time.size(), [&](std::size_t a, std::size_t b) {
    imaging::PivData p = all;
    keep_frames(p.time, a, b), keep_frames(p.velocity, a, b), keep_frames(p.flags, a, b);
    const imaging::PivComparison c = imaging::compare_piv(truth, p, kPivMinimumFraction);
    if (m == Measure::kPivVxRms) return c.vx.rms;
    return m == Measure::kPivVzBias ? c.vz.bias : c.vz.rms;
  });
}

// Detection's time-mean eps_s,3D per cell against the run's solids fraction.
ValueAndError solids_vs_field(bool rms, const TechniqueFiles& files, const schema::Group& root,
                              const std::string& run) {
  const imaging::DetectionData d = read_detection(files.detection);
  const RunField porosity = read_field(root, run, "porosity", 1);
  const std::vector<bool> mask = bed_cells(porosity, d.time.front(), d.time.back());
  return over_frames(d.time.size(), [&](std::size_t a, std::size_t b) {
    const std::vector<double> measured =
        pooled(porosity.grid, d.x, d.z, frame_mean(d.eps_3d, a, b), 1, 0);
    const std::vector<double> field = field_mean(porosity, 0, d.time[a], d.time[b - 1], true);
    return cell_error(measured, field, mask, rms);
  });
}

// PIV's time-mean vertical particle flux per cell against the run's solids flux.
ValueAndError flux_vs_field(bool rms, const TechniqueFiles& files, const schema::Group& root,
                            const std::string& run) {
  const imaging::PivData p = read_piv(files.piv);
  Frames flux;
  {
    const schema::File f = open_file(files.piv);
    if (!f.root().has_group("measurements/piv/flux"))
      throw InputError(files.piv, "/measurements/piv/flux", "expected piv --flux's output");
    const schema::SeriesView s = schema::open_series(f.root().group("measurements/piv/flux"));
    for (std::size_t i = 0; i < s.frames(); ++i) flux.push_back(s.read_frame<double>(i));
    if (flux.size() != p.time.size())
      throw InputError(files.piv, "/measurements/piv/flux",
                       "expected one flux frame per image pair (" + std::to_string(p.time.size()) +
                           "), found " + std::to_string(flux.size()));
  }
  const RunField porosity = read_field(root, run, "porosity", 1);
  const RunField solids = read_field(root, run, "solids_flux", 3);
  const std::vector<bool> mask = bed_cells(porosity, p.time.front(), p.time.back() + p.dt);
  return over_frames(flux.size(), [&](std::size_t a, std::size_t b) {
    const std::vector<double> measured =
        pooled(solids.grid, p.x, p.z, frame_mean(flux, a, b), 2, 1);
    const std::vector<double> field = field_mean(solids, 2, p.time[a], p.time[b - 1] + p.dt, false);
    return cell_error(measured, field, mask, rms);
  });
}

// The wall view alone: the camera truth's volume fraction, and its flux eps_s,3D rho_s v_z of the
// near-wall beads, against the run's fields (what a perfect camera and PIV would report).
ValueAndError wall_view_vs_field(bool flux, const TechniqueFiles& files, const schema::Group& root,
                                 const std::string& run, double density) {
  const imaging::TruthData t = read_camera(files.camera);
  const RunField porosity = read_field(root, run, "porosity", 1);
  const std::vector<bool> mask = bed_cells(porosity, t.time.front(), t.time.back());
  std::optional<RunField> solids;
  if (flux) solids = read_field(root, run, "solids_flux", 3);
  Frames value = t.eps_3d;
  if (flux)
    for (std::size_t f = 0; f < value.size(); ++f)
      for (std::size_t a = 0; a < value[f].size(); ++a)
        value[f][a] *= density * t.velocity[f][2 * a + 1];
  return over_frames(t.time.size(), [&](std::size_t a, std::size_t b) {
    const std::vector<double> seen = pooled(porosity.grid, t.x, t.z, frame_mean(value, a, b), 1, 0);
    const std::vector<double> field = flux
                                          ? field_mean(*solids, 2, t.time[a], t.time[b - 1], false)
                                          : field_mean(porosity, 0, t.time[a], t.time[b - 1], true);
    return cell_error(seen, field, mask, true);
  });
}

// The tracers' v_z map errors pooled over their cells (RMS), with the standard error over the
// tracers.
ValueAndError pept_error(Measure m, const TechniqueFiles& files) {
  if (files.tracers.empty())
    throw InputError("expected synthetic PEPT tracers (pept_ID_synth.h5, pept_ID_track.h5)");
  double sum = 0, cells = 0;
  std::vector<double> each;
  for (const TechniqueFiles::Tracer& t : files.tracers) {
    pept::ProcessedResult processed;
    {
      const schema::File f = open_file(t.track);
      processed = pept::read_processed(f.root().group("measurements/pept"));
    }
    const pept::TracerPath truth =
        pept::read_tracer_path(t.synthetic, "/measurements/pept/truth", std::nullopt, std::nullopt);
    const pept::Comparison c = pept::compare_with_truth(processed, truth, kPeptMinimumCount);
    const pept::MapErrors& e = m == Measure::kPeptMap ? c.measured_vs_truth : c.window_vs_truth;
    if (e.cells == 0) continue;
    sum += e.cells * e.mean_rms[2] * e.mean_rms[2];
    cells += static_cast<double>(e.cells);
    each.push_back(e.mean_rms[2]);
  }
  if (cells == 0)
    throw InputError("no map cell holds " + std::to_string(kPeptMinimumCount) +
                     " samples of a tracer");
  return {std::sqrt(sum / cells), standard_error(each)};
}

}  // namespace

TechniqueFiles technique_files(const std::string& dir) {
  namespace fs = std::filesystem;
  TechniqueFiles f;
  f.camera = (fs::path(dir) / "camera.h5").string();
  f.detection = (fs::path(dir) / "detection.h5").string();
  f.piv = (fs::path(dir) / "piv.h5").string();
  std::vector<std::string> tracks;
  if (fs::is_directory(dir))
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      const std::string tail = "_track.h5";
      if (name.rfind("pept_", 0) == 0 && name.size() > tail.size() &&
          name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
        tracks.push_back(name);
    }
  std::sort(tracks.begin(), tracks.end());  // the directory's order is no order
  for (const std::string& t : tracks) {
    const std::string stem = t.substr(0, t.size() - std::string("_track.h5").size());
    f.tracers.push_back(
        {(fs::path(dir) / (stem + "_synth.h5")).string(), (fs::path(dir) / t).string()});
  }
  return f;
}

ValueAndError technique_error(Measure m, const TechniqueFiles& files, const schema::Group& root,
                              const std::string& run, double density) {
  switch (m) {
    case Measure::kDetectionEps2d:
    case Measure::kDetectionEps3dBias:
    case Measure::kDetectionEps3d:
      return detection_error(m, files);
    case Measure::kPivVxRms:
    case Measure::kPivVzBias:
    case Measure::kPivVzRms:
      return piv_error(m, files);
    case Measure::kSolidsVsFieldBias:
    case Measure::kSolidsVsFieldRms:
      return solids_vs_field(m == Measure::kSolidsVsFieldRms, files, root, run);
    case Measure::kFluxVsFieldBias:
    case Measure::kFluxVsFieldRms:
      return flux_vs_field(m == Measure::kFluxVsFieldRms, files, root, run);
    case Measure::kWallSolidsVsField:
    case Measure::kWallFluxVsField:
      return wall_view_vs_field(m == Measure::kWallFluxVsField, files, root, run, density);
    case Measure::kPeptMap:
    case Measure::kPeptAveraging:
      return pept_error(m, files);
    default:
      throw InputError("not a measurement-technique quantity");
  }
}

}  // namespace sfb::validation
