#include "fsirun/fluid/boundary_conditions.h"

#include <stdexcept>

#include "common/geometry.h"

namespace hv::fsi {

BoxBoundary::BoxBoundary(const MacGrid& g, std::array<FaceCondition, 6> faces)
    : faces_(std::move(faces)) {
  for (int axis = 0; axis < 3; ++axis) {
    const bool p0 = faces_[face_id(axis, 0)].kind == FaceKind::kPeriodic;
    const bool p1 = faces_[face_id(axis, 1)].kind == FaceKind::kPeriodic;
    if (p0 != p1) throw std::invalid_argument("periodic must be set on both faces of an axis");
    if (p0 != g.periodic[axis])
      throw std::invalid_argument("grid periodicity disagrees with the face kinds");
  }
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    const auto ta = tangential_axes(axis);
    const int na = g.n[ta[0]], nb = g.n[ta[1]];
    stride_[f] = na;
    const FaceCondition& fc = faces_[f];
    if (fc.kind == FaceKind::kPeriodic) continue;
    cell_class_[f].assign(size_t(na) * nb, -1);
    if (fc.kind == FaceKind::kTraction) {
      std::fill(cell_class_[f].begin(), cell_class_[f].end(), 0);
    } else if (fc.kind == FaceKind::kMixed) {
      if (fc.openings.empty())
        throw std::invalid_argument("a mixed face needs at least one opening");
      for (int b = 0; b < nb; ++b)
        for (int a = 0; a < na; ++a) {
          const double xa = g.lo[ta[0]] + (a + 0.5) * g.h, xb = g.lo[ta[1]] + (b + 0.5) * g.h;
          for (size_t o = 0; o < fc.openings.size(); ++o)
            if (hv::point_in_polygon_2d(xa, xb, fc.openings[o].polygon)) {
              cell_class_[f][a + na * b] = int(o);  // the first opening that holds the centre wins
              break;
            }
        }
      for (size_t o = 0; o < fc.openings.size(); ++o)
        if (opening_cells(f, int(o)) == 0)
          throw std::invalid_argument("opening '" + fc.openings[o].name +
                                      "' holds no boundary cell centre");
    }
  }
}

int BoxBoundary::opening_cells(int f, int o) const {
  int c = 0;
  for (int v : cell_class_[f]) c += (v == o);
  return c;
}

bool BoxBoundary::any_dirichlet() const {
  for (int f = 0; f < 6; ++f)
    if (faces_[f].kind == FaceKind::kTraction || faces_[f].kind == FaceKind::kMixed) return true;
  return false;
}

}  // namespace hv::fsi
