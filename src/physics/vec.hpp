// Small fixed-size vector used by the physics layer. D is the spatial
// dimension (2 or 3). In 2D the components are (x, z): the plane of a
// DualSPHysics 2D case, whose y is fixed.
#pragma once

#include <cmath>

#include "physics/host_device.hpp"

namespace damsph {

/// Floating-point type of every particle field (the pair terms run in Real or
/// in float: PairPrecision, physics/parameters.hpp).
/// Positions are doubles too (DESIGN.md §2): at dp = 1 mm in a 5 m domain a
/// float position would keep only ~2 significant digits of a dp-sized step.
using Real = double;

/// A D-vector of T (Real unless a pair loop asks for float).
template <int D, class T = Real>
struct Vec {
  static_assert(D == 2 || D == 3, "damsph is 2D or 3D");
  T c[D];

  DAMSPH_HD T& operator[](int i) { return c[i]; }
  DAMSPH_HD const T& operator[](int i) const { return c[i]; }

  DAMSPH_HD static Vec zero() {
    Vec v;  // every component set below (no memset: loops over pairs stay vectorisable)
    for (int i = 0; i < D; ++i) v.c[i] = 0;
    return v;
  }
};

/// v with every component rounded to T.
template <class T, int D, class U>
DAMSPH_HD inline Vec<D, T> vec_cast(const Vec<D, U>& v) {
  Vec<D, T> out;
  for (int i = 0; i < D; ++i) out.c[i] = static_cast<T>(v.c[i]);
  return out;
}

/// T, in a position where it must not be deduced (a scalar factor takes the
/// vector's type: 2 * v is fine for a float v).
template <class T>
struct NonDeduced {
  using type = T;
};

template <int D, class T>
DAMSPH_HD inline Vec<D, T> operator+(Vec<D, T> a, const Vec<D, T>& b) {
  for (int i = 0; i < D; ++i) a.c[i] += b.c[i];
  return a;
}
template <int D, class T>
DAMSPH_HD inline Vec<D, T> operator-(Vec<D, T> a, const Vec<D, T>& b) {
  for (int i = 0; i < D; ++i) a.c[i] -= b.c[i];
  return a;
}
template <int D, class T>
DAMSPH_HD inline Vec<D, T> operator-(Vec<D, T> a) {
  for (int i = 0; i < D; ++i) a.c[i] = -a.c[i];
  return a;
}
template <int D, class T>
DAMSPH_HD inline Vec<D, T> operator*(typename NonDeduced<T>::type s, Vec<D, T> a) {
  for (int i = 0; i < D; ++i) a.c[i] *= s;
  return a;
}
template <int D, class T>
DAMSPH_HD inline Vec<D, T> operator*(Vec<D, T> a, typename NonDeduced<T>::type s) {
  return s * a;
}
template <int D, class T>
DAMSPH_HD inline Vec<D, T>& operator+=(Vec<D, T>& a, const Vec<D, T>& b) {
  for (int i = 0; i < D; ++i) a.c[i] += b.c[i];
  return a;
}
template <int D, class T>
DAMSPH_HD inline Vec<D, T>& operator-=(Vec<D, T>& a, const Vec<D, T>& b) {
  for (int i = 0; i < D; ++i) a.c[i] -= b.c[i];
  return a;
}
template <int D, class T>
DAMSPH_HD inline T dot(const Vec<D, T>& a, const Vec<D, T>& b) {
  T s = 0;
  for (int i = 0; i < D; ++i) s += a.c[i] * b.c[i];
  return s;
}
template <int D, class T>
DAMSPH_HD inline T norm2(const Vec<D, T>& a) {
  return dot(a, a);
}
template <int D, class T>
DAMSPH_HD inline T norm(const Vec<D, T>& a) {
  return std::sqrt(dot(a, a));
}

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

}  // namespace damsph
