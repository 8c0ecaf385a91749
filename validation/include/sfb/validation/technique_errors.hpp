#pragma once
// The like-for-like loop (docs/validation.md "Measurement techniques on a known flow"): the
// lab's techniques run on a simulated stretch (validation/scripts/measure_case.sh writes the
// files below into the case's folder), and their results against the simulation's own truth:
//   - particle-detect and piv against sfb-camera's truth, area by area and frame by frame;
//   - their time means, pooled into the gas cells, against the run's own fields (solids
//     fraction 1 - porosity and solids flux, averaged over the bed's depth), and the camera
//     truth's (the wall view a perfect technique would report) against the same fields;
//   - pept-process's velocity maps of synthetic tracers against each tracer's true path.
// Every value comes with the standard error of its kSegments consecutive parts of the record
// (for PEPT: over the tracers).
#include <string>
#include <vector>

#include "sfb/schema/h5.hpp"
#include "sfb/validation/cases.hpp"
#include "sfb/validation/measures.hpp"

namespace sfb::validation {

// The chain's files in a case's folder.
struct TechniqueFiles {
  std::string camera, detection, piv;  // camera.h5, detection.h5, piv.h5
  struct Tracer {
    std::string synthetic, track;  // pept_ID_synth.h5, pept_ID_track.h5
  };
  std::vector<Tracer> tracers;
};
TechniqueFiles technique_files(const std::string& dir);

// The cells compared with the run's fields: those whose time-mean solids fraction is at least
// this (the bed and the fountain, not the empty freeboard).
inline constexpr double kFieldMinimumSolids = 0.05;
inline constexpr double kPivMinimumFraction = 0.2;  // near-wall fraction of a compared area
inline constexpr std::int64_t kPeptMinimumCount =
    3;  // samples per map cell compared (a 1 s record)

// One quantity of the loop (`density`: the beads', kg m-3, for the wall view's flux); InputError
// naming the file when one is missing or unreadable.
ValueAndError technique_error(Measure m, const TechniqueFiles& files, const schema::Group& run_root,
                              const std::string& run, double density);

}  // namespace sfb::validation
