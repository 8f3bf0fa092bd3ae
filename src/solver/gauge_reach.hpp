// The particles an in-run gauge reads (post/run_gauges.cpp): the fluid
// within the kernel's support 2h of its point (velocity) or of its line
// (swl: kernel sums along it), or within dist_limit across and between its
// z and z + height (maxz). A parallel run sends rank 0 only these for its
// gauges, in id order; every gauge's sum visits its neighbours in the
// sample's order (post/fluid_probe.hpp), so the gauges read the same bits
// as from the whole run (test_gauge_reach.cpp).
#pragma once

#include <algorithm>

#include "solver/settings.hpp"

namespace damsph {

/// An axis-aligned box, in 3D coordinates (a 2D case's y is ignored).
struct GaugeBox {
  Point3 lo{}, hi{};
};

/// The box holding every particle the gauge can read, with a margin of
/// h / 100 for the rounding of distances.
inline GaugeBox gauge_reach(const GaugeSpec& g, double h) {
  const double margin = 0.01 * h;
  GaugeBox box;
  for (int a = 0; a < 3; ++a) {
    switch (g.type) {
      case GaugeSpec::Type::Velocity:
        box.lo[a] = g.point[a] - 2 * h - margin, box.hi[a] = g.point[a] + 2 * h + margin;
        break;
      case GaugeSpec::Type::Swl:
        box.lo[a] = std::min(g.point[a], g.point2[a]) - 2 * h - margin;
        box.hi[a] = std::max(g.point[a], g.point2[a]) + 2 * h + margin;
        break;
      case GaugeSpec::Type::MaxZ:
        if (a < 2) {
          box.lo[a] = g.point[a] - g.dist_limit - margin, box.hi[a] = g.point[a] + g.dist_limit + margin;
        } else {
          box.lo[a] = g.point[a] - margin, box.hi[a] = g.point[a] + g.height + margin;
        }
        break;
    }
  }
  return box;
}

/// Whether a particle at x is in the box (its x and z only in a 2D case);
/// with the symmetry plane y = 0, or its mirror image (x, -y, z) is, which
/// the gauges read too.
inline bool in_gauge_reach(const GaugeBox& box, const Point3& x, bool two_d, bool mirror_y0) {
  const auto inside = [&](double y) {
    return x[0] >= box.lo[0] && x[0] <= box.hi[0] && x[2] >= box.lo[2] && x[2] <= box.hi[2] &&
           (two_d || (y >= box.lo[1] && y <= box.hi[1]));
  };
  return inside(x[1]) || (mirror_y0 && inside(-x[1]));
}

}  // namespace damsph
