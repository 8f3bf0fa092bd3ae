#include "post/fluid_probe.hpp"

#include "post/mirror_images.hpp"

namespace damsph {

FluidProbe::FluidProbe(const FluidSample& given)
    : mirrored_(given.mirror_y0 && given.dimension == 3 ? with_mirror_images(given) : FluidSample{}),
      sample_(given.mirror_y0 && given.dimension == 3 ? mirrored_ : given),
      support_(2 * given.h),
      wendland2_(WendlandC2<2>::make(given.h)),
      wendland3_(WendlandC2<3>::make(given.h)),
      cubic2_(CubicSpline<2>::make(given.h)),
      cubic3_(CubicSpline<3>::make(given.h)) {
  const FluidSample& sample = sample_;
  const std::size_t n = sample.size();
  if (n == 0) return;
  plane_y_ = sample.position[0][1];
  sorted_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point3& q = sample.position[i];
    sorted_[i] = Vec3{{q[0], sample.dimension == 2 ? plane_y_ : q[1], q[2]}};
  }
  lo_ = hi_ = sorted_[0];
  for (const Vec3& q : sorted_)
    for (int a = 0; a < 3; ++a) {
      lo_[a] = std::min(lo_[a], q[a]);
      hi_[a] = std::max(hi_[a], q[a]);
    }
  for (int a = 0; a < 3; ++a) {
    lo_[a] -= support_;
    hi_[a] += support_;
  }
  std::vector<std::uint32_t> cells;
  sort_into_cells<3>(sorted_.data(), n, make_grid_shape<3>(lo_, hi_, support_), grid_, order_, cells);
  std::vector<Vec3> by_cell(n);
  for (std::size_t k = 0; k < n; ++k) by_cell[k] = sorted_[order_[k]];
  sorted_.swap(by_cell);
}

Point3 FluidProbe::in_plane(const Point3& x) const {
  return sample_.dimension == 2 ? Point3{x[0], plane_y_, x[2]} : x;
}

double FluidProbe::kernel(double r) const {
  const bool wendland = sample_.kernel == KernelType::WendlandC2;
  if (sample_.dimension == 2) return wendland ? wendland2_.value(r) : cubic2_.value(r);
  return wendland ? wendland3_.value(r) : cubic3_.value(r);
}

}  // namespace damsph
