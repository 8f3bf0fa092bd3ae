// Water depth from the light a dyed water layer lets through (Lambert-Beer),
// as in the thesis' experimental analysis (reference/thesis-facts.md,
// "Experimental analysis"):
//
//     I / I0 = exp(-c k'(h) h),   k'(h) = a ln(h) + b,
//
// with I the frame's intensity, I0 the background's, h the depth in the unit
// of the calibration and c the campaign factor. The defaults are the
// thesis' calibration a = -0.102, b = 0.3025 and its campaign factor 1.5 (the
// runs without the cone; 2.3 with it). The thesis does not state the unit of
// h in its calibration; we take centimetres (`unit` = 0.01 m): k' stays
// positive up to h = exp(-b/a) = 19 cm and the attenuation
// A(h) = c h (a ln h + b) rises up to h* = exp(-(a + b)/a) = 7.1 cm, which
// covers the lab's depths (up to about 3.5 cm); in millimetres the law
// would fold back at 7 mm, below depths the thesis measured. docs/user-guide.md
// (Laboratory) explains how to change all four.
//
// Root rule: A(h) rises monotonically on (0, h*] (for a < 0; for a = 0 it is
// Beer's law, linear in h), so the depth is the one root on that branch:
//   A <= 0      -> h = 0 (dry: no light absorbed, or more light than the background),
//   A >= A(h*)  -> h = h* and the pixel flagged saturated (no root on the branch),
//   otherwise   -> the root, by safeguarded Newton-bisection to 1e-9 of h*.
#pragma once

#include <vector>

namespace damsph::lab {

enum class DepthStatus { dry, ok, saturated };

struct LambertBeer {
  double a = -0.102;   // thesis' calibration (unit: 1/unit of h)
  double b = 0.3025;   // thesis' calibration
  double factor = 1.5; // thesis' campaign factor without the cone (2.3 with it)
  double unit = 0.01;  // m per unit of h in the law (cm; see above)

  /// Throws std::invalid_argument unless a <= 0, b > 0, factor > 0, unit > 0.
  void check() const;
  /// A = -ln(I/I0) for a depth h (m).
  double attenuation(double depth_m) const;
  /// m: the end of the monotone branch, h* (1 m for Beer's law, a = 0).
  double peak_depth() const;
  /// m: the depth whose attenuation is A (the root rule above).
  double depth(double attenuation, DepthStatus* status = nullptr) const;
};

/// A sample of a calibration from images of known depth: the depth (m) and
/// the measured attenuation -ln(I/I0) (e.g. the median over a patch).
struct DepthSample {
  double depth = 0;
  double attenuation = 0;
};

/// a and b by least squares from samples of known depth, `factor` and `unit`
/// kept from `base`: A / (c h) = a ln h + b is linear in (a, b). Needs two
/// samples of different positive depths; std::invalid_argument otherwise.
LambertBeer fit_lambert_beer(const std::vector<DepthSample>& samples, const LambertBeer& base);

}  // namespace damsph::lab
