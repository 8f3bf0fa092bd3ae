// The AVX-512 intrinsics of src/backends/cpu/rates_avx512.inl in portable
// code, for tests/avx512_emulated.cpp only: SIMDe (Debian libsimde-dev) with
// its native aliases (_mm512_add_pd and the rest name SIMDe's versions), and
// the few that SIMDe 0.7.4 lacks written here lane by lane from their
// definitions in the Intel Intrinsics Guide: masked loads that read only
// the lanes of the mask (the filters rely on that at the arrays' ends),
// conversions that round to nearest even (the default MXCSR mode, as
// vcvtpd2ps does), and a compare under a mask.
//
// Include it before any header that declares the native intrinsics, in a
// file compiled for baseline x86-64 (the aliases would clash with the
// native AVX and AVX-512 declarations).
#pragma once

#if defined(__AVX__) || defined(__AVX512F__)
#error "tests/avx512_emulated.cpp must be compiled for baseline x86-64 (no -mavx): see tests/CMakeLists.txt"
#endif

#define SIMDE_ENABLE_NATIVE_ALIASES
#include <simde/x86/avx512.h>

#include <cstring>

typedef simde__mmask8 __mmask8;

namespace damsph_simde_extra {

// The 8 lanes of type T from p where k has a bit, 0 elsewhere (the others
// are not read), as a vector of type V.
template <class V, class T>
inline V masked_lanes(simde__mmask8 k, const void* p) {
  T lanes[8];
  for (int i = 0; i < 8; ++i) {
    lanes[i] = T(0);
    if ((k >> i) & 1) std::memcpy(&lanes[i], static_cast<const char*>(p) + sizeof(T) * i, sizeof(T));
  }
  V v;
  static_assert(sizeof v == sizeof lanes, "8 lanes of T");
  std::memcpy(&v, lanes, sizeof v);
  return v;
}
inline simde__m512d mm512_maskz_loadu_pd(simde__mmask8 k, const void* p) {
  return masked_lanes<simde__m512d, double>(k, p);
}
inline simde__m256 mm256_maskz_loadu_ps(simde__mmask8 k, const void* p) {
  return masked_lanes<simde__m256, float>(k, p);
}
inline simde__m256 mm512_maskz_cvtpd_ps(simde__mmask8 k, simde__m512d v) {
  const simde__m512d_private a = simde__m512d_to_private(v);
  simde__m256_private r;
  for (int i = 0; i < 8; ++i) r.f32[i] = (k >> i) & 1 ? static_cast<float>(a.f64[i]) : 0.0f;
  return simde__m256_from_private(r);
}
inline simde__m512d mm512_maskz_cvtps_pd(simde__mmask8 k, simde__m256 v) {
  const simde__m256_private a = simde__m256_to_private(v);
  simde__m512d_private r;
  for (int i = 0; i < 8; ++i) r.f64[i] = (k >> i) & 1 ? static_cast<double>(a.f32[i]) : 0.0;
  return simde__m512d_from_private(r);
}

}  // namespace damsph_simde_extra

#define _mm512_maskz_loadu_pd damsph_simde_extra::mm512_maskz_loadu_pd
#define _mm256_maskz_loadu_ps damsph_simde_extra::mm256_maskz_loadu_ps
#define _mm512_maskz_cvtpd_ps damsph_simde_extra::mm512_maskz_cvtpd_ps
#define _mm512_maskz_cvtps_pd damsph_simde_extra::mm512_maskz_cvtps_pd
#define _mm512_mask_cmp_pd_mask(k, a, b, predicate) \
  static_cast<simde__mmask8>((k) & simde_mm512_cmp_pd_mask((a), (b), (predicate)))
