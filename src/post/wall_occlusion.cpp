#include "post/wall_occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace damsph {

namespace {

constexpr double kBlockRadius = 0.75;  // dp: see the header
constexpr double kSlabHalf = 0.5;      // dp

// Squared distance from b to the segment a -> c.
double distance2_to_segment(const Vec<2>& a, const Vec<2>& c, const Vec<2>& b) {
  const double ex = c[0] - a[0], ey = c[1] - a[1];
  const double bx = b[0] - a[0], by = b[1] - a[1];
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? (bx * ex + by * ey) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = bx - t * ex, dy = by - t * ey;
  return dx * dx + dy * dy;
}

}  // namespace

WallOcclusion::WallOcclusion(const std::vector<Point3>& boundary, double dp, double reach)
    : dp_(dp), reach_(reach), block_radius_(kBlockRadius * dp) {
  if (boundary.empty() || !(dp > 0) || !(reach > 0)) return;
  // By z first, so that the stable cell sort leaves each cell ordered by z.
  std::vector<std::uint32_t> by_z(boundary.size());
  std::iota(by_z.begin(), by_z.end(), 0u);
  std::stable_sort(by_z.begin(), by_z.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return boundary[a][2] < boundary[b][2]; });
  std::vector<Vec<2>> xy(boundary.size());
  Vec<2> lo{{boundary[by_z[0]][0], boundary[by_z[0]][1]}}, hi = lo;
  for (std::size_t k = 0; k < by_z.size(); ++k) {
    const Point3& p = boundary[by_z[k]];
    xy[k] = Vec<2>{{p[0], p[1]}};
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  shape_ = make_grid_shape<2>(lo, hi, reach + block_radius_);
  std::vector<std::uint32_t> order, scratch;
  sort_into_cells(xy.data(), xy.size(), shape_, cells_, order, scratch);
  xy_.resize(xy.size());
  z_.resize(xy.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    xy_[k] = xy[order[k]];
    z_[k] = boundary[by_z[order[k]]][2];
  }
}

void WallOcclusion::blockers(const Point3& p, std::vector<Vec<2>>& out) const {
  if (xy_.empty()) return;
  const Vec<2> at{{p[0], p[1]}};
  const double zlo = p[2] - kSlabHalf * dp_, zhi = p[2] + kSlabHalf * dp_;
  const double far = reach_ + block_radius_, far2 = far * far;
  const double near2 = block_radius_ * block_radius_;
  for_each_candidate_cell_row<2>(shape_, at, [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t c = first; c < last; ++c) {
      const auto b = z_.begin() + cells_.begin[c], e = z_.begin() + cells_.begin[c + 1];
      for (auto it = std::lower_bound(b, e, zlo); it != e && *it <= zhi; ++it) {
        const std::size_t j = static_cast<std::size_t>(it - z_.begin());
        const double dx = xy_[j][0] - at[0], dy = xy_[j][1] - at[1];
        const double r2 = dx * dx + dy * dy;
        if (r2 < far2 && r2 >= near2) out.push_back(xy_[j]);
      }
    }
  });
}

bool WallOcclusion::blocked(const Vec<2>& from, const Vec<2>& to, const Vec<2>* blockers,
                            std::size_t n) const {
  const double r2 = block_radius_ * block_radius_;
  for (std::size_t k = 0; k < n; ++k)
    if (distance2_to_segment(from, to, blockers[k]) < r2) return true;
  return false;
}

double WallOcclusion::first_hit(const Vec<2>& from, double cx, double cy, const Vec<2>* blockers,
                                std::size_t n) const {
  // Along the ray from + t (cx, cy), the segment [0, t] comes within the
  // block radius of b once t >= s - sqrt(r^2 - d^2), with s the projection
  // of b - from on the ray and d its distance from the ray. Blockers behind
  // (s <= 0) never block: they are farther than the radius from `from`.
  const double r2 = block_radius_ * block_radius_;
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const double bx = blockers[k][0] - from[0], by = blockers[k][1] - from[1];
    const double along = bx * cx + by * cy;
    if (along <= 0) continue;
    const double across = bx * cy - by * cx;
    const double left = r2 - across * across;
    if (left <= 0) continue;
    t = std::min(t, std::max(0.0, along - std::sqrt(left)));
  }
  return t;
}

namespace {

// The Wendland C2 kernel's weight in 2D within radius q h of its centre, up
// to the factor 2 pi alpha h^2: the integral of (1 - q/2)^4 (2q + 1) q dq,
// which is 2/7 at q = 2.
double wendland2_within(double q) {
  if (q >= 2) return 2.0 / 7.0;
  const double q2 = q * q, q4 = q2 * q2;
  return q2 / 2 - 0.625 * q4 + 0.5 * q4 * q - 0.15625 * q4 * q2 + q4 * q2 * q / 56;
}

}  // namespace

double WallOcclusion::visible_fraction(const Vec<2>& from, const WendlandC2<2>& kernel, double support,
                                       const Vec<2>* blockers, std::size_t n) const {
  if (n == 0) return 1;
  // On each ray the points reached are those before its first hit: the
  // radial integral is exact, and only the angle is sampled.
  constexpr int kAngles = 360;
  constexpr double kTwoPi = 6.283185307179586;
  double seen = 0;
  for (int a = 0; a < kAngles; ++a) {
    const double t = (a + 0.5) * kTwoPi / kAngles;
    const double hit = std::min(support, first_hit(from, std::cos(t), std::sin(t), blockers, n));
    seen += wendland2_within(hit * kernel.inv_h);
  }
  return seen / (kAngles * (2.0 / 7.0));
}

double WallOcclusion::grid_visible_fraction(const Vec<2>& from, const WendlandC2<2>& kernel,
                                            double support, const Vec<2>* blockers, std::size_t n,
                                            const GridSpec& grid) const {
  if (n == 0) return 1;
  // Every cell centre of the grid's lattice within the support, inside the
  // grid or not (a disc may stick out of the map).
  const double c = grid.cell;
  const long i0 = static_cast<long>(std::floor((from[0] - support - grid.x0) / c - 0.5));
  const long i1 = static_cast<long>(std::ceil((from[0] + support - grid.x0) / c - 0.5));
  const long j0 = static_cast<long>(std::floor((from[1] - support - grid.y0) / c - 0.5));
  const long j1 = static_cast<long>(std::ceil((from[1] + support - grid.y0) / c - 0.5));
  const double s2 = support * support;
  double all = 0, seen = 0;
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      const Vec<2> to{{grid.x0 + (static_cast<double>(i) + 0.5) * c, grid.y0 + (static_cast<double>(j) + 0.5) * c}};
      const double dx = to[0] - from[0], dy = to[1] - from[1];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= s2) continue;
      const double w = kernel.value(std::sqrt(r2));
      all += w;
      if (!blocked(from, to, blockers, n)) seen += w;
    }
  // A grid coarser than the disc: no point in it, the polar rule instead.
  return all > 0 ? seen / all : visible_fraction(from, kernel, support, blockers, n);
}

}  // namespace damsph
