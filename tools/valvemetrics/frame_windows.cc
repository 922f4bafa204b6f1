#include "tools/valvemetrics/frame_windows.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "tools/valvemetrics/flow_volumes.h"

namespace hv::metrics {
namespace {
std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
std::string span(const std::vector<double>& t) {
  return t.empty() ? std::string("no frames")
                   : "frames cover t = " + num(t.front()) + " .. " + num(t.back()) + " s";
}
}  // namespace

size_t nearest_frame(const std::vector<double>& t, double target, const std::string& source,
                     const std::string& what) {
  if (t.empty()) throw InputError(source + ": no frames for the " + what);
  double spacing = t.size() > 1 ? t[t.size() - 1] - t[t.size() - 2] : 0.0;
  if (target > t.back() + spacing || (t.size() > 1 && target < t.front() - (t[1] - t[0])))
    throw InputError(source + ": run too short for the " + what + " frame at t = " + num(target) +
                     " s (" + span(t) + ")");
  size_t best = 0;
  for (size_t i = 1; i < t.size(); ++i)
    if (std::abs(t[i] - target) < std::abs(t[best] - target)) best = i;
  return best;
}

FrameRange frame_window(const std::vector<double>& t, double start, double end,
                        const std::string& source, const std::string& what) {
  if (!(end > start)) throw InputError(source + ": empty " + what + " window");
  size_t a = size_t(std::upper_bound(t.begin(), t.end(), start) - t.begin());
  size_t b = size_t(std::upper_bound(t.begin(), t.end(), end) - t.begin());
  if (a >= t.size() || !covers(t, end))
    throw InputError(source + ": run too short for the " + what + " window (" + num(start) + ", " +
                     num(end) + "] s (" + span(t) + ")");
  if (b >= t.size()) b = t.size() - 1;
  return {a, b};
}

}  // namespace hv::metrics
