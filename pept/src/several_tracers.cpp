#include "sfb/pept/several_tracers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>

#include "sfb/core/error.hpp"

namespace sfb::pept {
namespace {

constexpr std::size_t kMaxTracers = 6;

struct Box {
  Vec3 lo{}, hi{};
  bool contains(const Vec3& p) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] < lo[a] || p[a] > hi[a]) return false;
    return true;
  }
};

// The midpoints of closest approach of the pairs of lines within `cut` of each other, inside
// `box` (a pair crossing outside the screens' box is a coincidence of two tracers' lines).
void cutpoints(std::span<const PreparedLine> lines, double cut, const Box& box,
               std::vector<Vec3>& out) {
  out.clear();
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const PreparedLine& a = lines[i];
      const PreparedLine& b = lines[j];
      const double uu = dot(a.u, b.u), denom = 1 - uu * uu;
      if (denom < 1e-12) continue;  // parallel: no single closest pair of points
      const Vec3 w = a.c - b.c;
      const double d = dot(a.u, w), e = dot(b.u, w);
      const Vec3 pa = a.c + ((uu * e - d) / denom) * a.u;
      const Vec3 pb = b.c + ((e - uu * d) / denom) * b.u;
      if (norm(pa - pb) > cut) continue;
      const Vec3 mid = 0.5 * (pa + pb);
      if (box.contains(mid)) out.push_back(mid);
    }
}

// The densest place of `points`: the mean of the fullest cell of a grid of `radius` cells
// (ties: the lowest cell key), moved by mean shift to the mean of the points within `radius`
// until it stays. Returns the number of points within `radius` of it.
std::size_t densest(const std::vector<Vec3>& points, double radius, Vec3& centre) {
  if (points.empty()) return 0;
  Vec3 lo = points.front();
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]);
  // Cells counted by sorting their keys (21 bits per axis: 2e6 cells of `radius` per side).
  const auto key = [&](const Vec3& p) {
    std::uint64_t k = 0;
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::uint64_t>((p[a] - lo[a]) / radius);
      k |= std::min<std::uint64_t>(i, (1u << 21) - 1) << (21 * a);
    }
    return k;
  };
  std::vector<std::uint64_t> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keys[i] = key(points[i]);
  std::sort(keys.begin(), keys.end());
  std::uint64_t best_key = keys.front();
  std::size_t best_count = 0;
  for (std::size_t k = 0; k < keys.size();) {
    std::size_t m = k;
    while (m < keys.size() && keys[m] == keys[k]) ++m;
    if (m - k > best_count) {
      best_count = m - k;
      best_key = keys[k];
    }
    k = m;
  }
  centre = {0, 0, 0};
  for (const Vec3& p : points)
    if (key(p) == best_key) centre = centre + p;
  centre = (1.0 / static_cast<double>(best_count)) * centre;
  std::size_t inside = 0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    Vec3 sum{0, 0, 0};
    inside = 0;
    for (const Vec3& p : points)
      if (norm(p - centre) <= radius) {
        sum = sum + p;
        ++inside;
      }
    if (inside == 0) break;
    const Vec3 next = (1.0 / static_cast<double>(inside)) * sum;
    const double moved = norm(next - centre);
    centre = next;
    if (moved < 1e-4 * radius) break;
  }
  return inside;
}

// Distance from p to a prepared line: |(I - u u^T) p - c|.
double distance(const PreparedLine& l, const Vec3& p) {
  return norm(p - dot(l.u, p) * l.u - l.c);
}

struct SampleResult {
  std::vector<Location> found;  // 0..N locations, in the order their clusters were found
};

void locate_one_sample(std::span<const PreparedLine> lines, std::span<const double> times,
                       const Box& box, const LocateOptions& o, const SeveralTracerOptions& s,
                       std::vector<Vec3>& cuts, SampleResult& out) {
  out.found.clear();
  cutpoints(lines, s.cut_distance, box, cuts);
  std::vector<Vec3> centres;
  for (std::size_t k = 0; k < s.tracers; ++k) {
    Vec3 c;
    if (densest(cuts, s.cluster_radius, c) < s.min_cutpoints) break;
    centres.push_back(c);
    std::erase_if(cuts, [&](const Vec3& p) { return norm(p - c) <= 2 * s.cluster_radius; });
  }
  // Each line to its nearest centre, then each tracer's lines by the Birmingham method.
  std::vector<std::vector<PreparedLine>> own(centres.size());
  std::vector<std::vector<double>> own_times(centres.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < centres.size(); ++k)
      if (const double d = distance(lines[i], centres[k]); d < best_d) {
        best_d = d;
        best = k;
      }
    if (centres.empty()) break;
    own[best].push_back(lines[i]);
    own_times[best].push_back(times[i]);
  }
  for (std::size_t k = 0; k < centres.size(); ++k) {
    if (own[k].size() < 2 || kept_lines(own[k].size(), o.f_opt, o.rule) < 2) continue;
    Location loc;
    bool ok;
    if (o.rule == LocateRule::kPept) {
      ok = locate_sample_pept(own[k], own_times[k], o.f_opt, loc);
    } else {
      ok = locate_sample(own[k], o.f_opt, loc);
      loc.time =
          std::accumulate(times.begin(), times.end(), 0.0) / static_cast<double>(times.size());
    }
    loc.duration = times.back() - times.front();
    if (ok) out.found.push_back(loc);
  }
}

// The assignment of `found` (M <= N) to tracks of least summed distance to their last
// positions (a track without one costs nothing). slot[m] = track of found[m].
std::vector<std::size_t> assign(const std::vector<Location>& found,
                                const std::vector<std::optional<Vec3>>& last) {
  const std::size_t n = last.size();
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<std::size_t> best;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double cost = 0;
    for (std::size_t m = 0; m < found.size(); ++m)
      if (last[perm[m]]) cost += norm(found[m].position - *last[perm[m]]);
    if (cost < best_cost) {
      best_cost = cost;
      best.assign(perm.begin(), perm.begin() + static_cast<std::ptrdiff_t>(found.size()));
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace

void check_several_options(const SeveralTracerOptions& o) {
  if (o.tracers < 2 || o.tracers > kMaxTracers)
    throw InputError("", "--tracers", "expected 2 to 6 tracers (1: the one-tracer method)");
  if (!(o.cut_distance > 0)) throw InputError("", "--cut-distance", "expected a positive distance");
  if (!(o.cluster_radius > 0))
    throw InputError("", "--cluster-radius", "expected a positive distance");
  if (o.min_cutpoints < 1) throw InputError("", "--min-cutpoints", "expected at least 1");
}

std::vector<LocateResult> locate_several(const LorSet& lors, const LocateOptions& o,
                                         const SeveralTracerOptions& s) {
  check_locate_options(o);
  check_several_options(s);
  const std::size_t n = lors.size(), size = o.sample_size, stride = size - o.overlap;
  const std::size_t samples = n >= size ? (n - size) / stride + 1 : 0;
  std::vector<SampleResult> per_sample(samples);
#pragma omp parallel
  {
    std::vector<PreparedLine> lines(size);
    std::vector<Vec3> cuts;
#pragma omp for schedule(dynamic, 4)
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(samples); ++k) {
      const std::size_t first = static_cast<std::size_t>(k) * stride;
      Box box{lors.start[first], lors.start[first]};
      for (std::size_t i = 0; i < size; ++i) {
        lines[i] = prepare_line(lors.start[first + i], lors.end[first + i]);
        for (const Vec3& p : {lors.start[first + i], lors.end[first + i]})
          for (int a = 0; a < 3; ++a) {
            box.lo[a] = std::min(box.lo[a], p[a]);
            box.hi[a] = std::max(box.hi[a], p[a]);
          }
      }
      locate_one_sample(lines, std::span<const double>(lors.time).subspan(first, size), box, o, s,
                        cuts, per_sample[static_cast<std::size_t>(k)]);
    }
  }
  std::vector<LocateResult> out(s.tracers);
  std::vector<std::optional<Vec3>> last(s.tracers);
  for (LocateResult& r : out) {
    r.samples = samples;
    r.lines_unused = samples ? n - ((samples - 1) * stride + size) : n;
  }
  for (const SampleResult& sr : per_sample) {
    const std::vector<std::size_t> slot = assign(sr.found, last);
    std::vector<char> seen(s.tracers, 0);
    for (std::size_t m = 0; m < sr.found.size(); ++m) {
      out[slot[m]].locations.push_back(sr.found[m]);
      last[slot[m]] = sr.found[m].position;
      seen[slot[m]] = 1;
    }
    for (std::size_t k = 0; k < s.tracers; ++k) out[k].failed += !seen[k];
  }
  return out;
}

}  // namespace sfb::pept
