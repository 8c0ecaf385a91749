#pragma once
// The vertical time-mean solids flux across the bed's width at one height (thesis 5.6, Fig.
// 5.20, measured at 0.13 m): for case A a "relatively narrow peak" with Koch & Hill and the
// minimum closure, "a broader peak" with the conventional one. The figure is missing, so its
// values are not known; the peak and the breadth of the upward part are what the text compares.
#include <span>
#include <string>
#include <vector>

#include "sfb/schema/h5.hpp"
#include "sfb/validation/measures.hpp"

namespace sfb::validation {

inline constexpr double kFluxProfileHeight = 0.13;  // m, Fig. 5.20

// The width of the stretch around the profile's largest value where the flux is upward (> 0).
// Values sit at the cell centres x_i = (i + 1/2) h; an end lies where the flux changes sign,
// interpolated linearly between two centres, or at the outer centre if the flux stays upward
// to the wall. 0 when no value is upward.
double upward_width(std::span<const double> flux, double h);

// The vertical component of the run's /fields/solids_flux at `height` (linear between the two
// nearest cell centres), averaged over the depth (y), per x cell: the time mean over the frames
// in [from, to). InputError naming the run and the field when it is absent or has no frame there.
std::vector<double> vertical_flux_profile(const schema::Group& root, const std::string& run,
                                          double height, double from, double to);

struct FluxProfileMeasures {
  ValueAndError peak;          // kg m-2 s-1, the profile's largest value
  ValueAndError upward_width;  // m
};
// Both over the record after `skip` up to `end`, with the standard error of the kSegments
// consecutive segments' values.
FluxProfileMeasures flux_profile_measures(const schema::Group& root, const std::string& run,
                                          double height, double skip, double end);

}  // namespace sfb::validation
