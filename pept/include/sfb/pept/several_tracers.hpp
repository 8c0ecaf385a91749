#pragma once
// Several tracers in view, each located and tracked. Per sample of lines: the cutpoints (the
// midpoint of the closest approach of two lines that pass within `cut_distance` of each other,
// inside the box of the sample's screen hits) gather around each tracer, as in PEPT-ML
// (Nicusan & Windows-Yule 2020); the N densest clusters are found by mode seeking (mean shift
// in a sphere of `cluster_radius`, each centre's cutpoints within 2 x the radius then removed);
// every line goes to the nearest centre, and each tracer's lines are located by the Birmingham
// method (birmingham.hpp, with its rule and f_opt). Locations are joined into N tracks by the
// assignment of least summed distance to each track's last position. Tracers closer than about
// 2 x cluster_radius are seen as one, and two tracks may swap where their tracers meet.
#include <cstddef>
#include <vector>

#include "sfb/pept/birmingham.hpp"

namespace sfb::pept {

struct SeveralTracerOptions {
  std::size_t tracers = 2;         // N, 2..6
  double cut_distance = 0.005;     // m
  double cluster_radius = 0.01;    // m
  std::size_t min_cutpoints = 10;  // a cluster with fewer is no tracer
};

// One LocateResult per tracer (samples: all samples; failed: samples where that tracer was not
// found). OpenMP over samples; the result does not depend on the thread count.
std::vector<LocateResult> locate_several(const LorSet& lors, const LocateOptions& options,
                                         const SeveralTracerOptions& several);

// InputError naming the option unless 2 <= tracers <= 6, the distances are positive and
// min_cutpoints >= 1.
void check_several_options(const SeveralTracerOptions& o);

}  // namespace sfb::pept
