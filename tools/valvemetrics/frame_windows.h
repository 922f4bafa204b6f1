// Choosing output frames by time (fsi-spec.md §5 and §5.2, with the review's index rules).
//   nearest_frame: the dump whose time is nearest the target (reproduces the reference's
//                  frames 893 / 775 at dt 6e-6).
//   frame_window:  from the first frame with t > start to the first frame with t > end, both
//                  included (the reference's "(1.42, 1.52]" holds one frame past 1.52 s); when
//                  no frame lies past `end`, the window ends at the last frame provided the run
//                  reaches `end` within one frame spacing.
// A run that does not cover the target / window is an input error (exit 2).
#pragma once

#include <string>
#include <vector>

namespace hv::metrics {

struct FrameRange {
  size_t first = 0, last = 0;  // inclusive
};

size_t nearest_frame(const std::vector<double>& times_s, double target_s, const std::string& source,
                     const std::string& what);

FrameRange frame_window(const std::vector<double>& times_s, double start_s, double end_s,
                        const std::string& source, const std::string& what);

}  // namespace hv::metrics
