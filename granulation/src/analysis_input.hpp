#pragma once
// Reading a dpm-run result for the growth analytics: the particle frames and the droplet
// observables, each checked with errors naming the file and HDF5 path.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sfb/schema/h5.hpp"
#include "sfb/schema/timeseries.hpp"

namespace sfb::granulation::detail {

class RunFrames {
 public:
  explicit RunFrames(const std::string& file);
  std::size_t frames() const { return time_.size(); }
  std::size_t particles() const { return n_; }
  const std::vector<double>& time() const { return time_; }
  double interval() const { return interval_; }
  const std::array<double, 3>& box_offset() const { return offset_; }
  const std::array<double, 3>& box_edges() const { return edges_; }
  std::vector<double> radius(std::size_t frame) const;    // [N]
  std::vector<double> position(std::size_t frame) const;  // [N][3]
  std::vector<std::int64_t> ids() const;                  // [N] of frame 0 (0..N-1 if absent)
  const schema::Group& droplets() const { return droplets_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  schema::File h5_;
  schema::Group root_, droplets_, all_;
  schema::SeriesView position_, radius_;
  std::vector<double> time_;
  double interval_ = 0;
  std::size_t n_ = 0;
  std::array<double, 3> offset_{}, edges_{};
};

// The last frame of the time series `name` under the droplets group, converted to T, with its
// frame shape checked against `shape`.
template <class T>
std::vector<T> last_frame(const schema::Group& droplets, const std::string& name,
                          const schema::Shape& shape);

}  // namespace sfb::granulation::detail
