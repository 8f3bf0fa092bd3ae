// The AVX-512 row filter and filter-and-fill (src/backends/cpu/
// rates_avx512.inl) compiled with the intrinsics emulated by SIMDe, so that
// test_cpu_fast_loop.cpp checks them against the scalar filter and
// fill_block on any CPU: the development and CI machines have AVX2 only, the
// users' may have AVX-512, and this is the code that runs there. (The
// compiler's own AVX-512 code, the x86-64-v4 clones of the pair loops, is not
// covered: it runs only on such a CPU.) Compiled for baseline x86-64 only
// (CMakeLists.txt), where SIMDe's names do not clash with native ones.
#include "simde_avx512.hpp"  // first: before anything declares native intrinsics

#include "backends/cpu/rates_fast.hpp"
#include "fast_loop_support.hpp"

namespace damsph {
namespace fast_rates_detail {
namespace {
#define DAMSPH_AVX512
#include "backends/cpu/rates_avx512.inl"
#undef DAMSPH_AVX512
}  // namespace
}  // namespace fast_rates_detail

namespace testing_support {

template <int D>
fast_rates_detail::RowFilter<D> emulated_avx512_row_filter() {
  return &fast_rates_detail::filter_row_avx512<D>;
}
template <int D>
fast_rates_detail::RowsToBlock<D> emulated_avx512_rows_to_block(bool indexed) {
  return indexed ? &fast_rates_detail::rows_to_block_avx512<D, true>
                 : &fast_rates_detail::rows_to_block_avx512<D, false>;
}

template fast_rates_detail::RowFilter<2> emulated_avx512_row_filter<2>();
template fast_rates_detail::RowFilter<3> emulated_avx512_row_filter<3>();
template fast_rates_detail::RowsToBlock<2> emulated_avx512_rows_to_block<2>(bool);
template fast_rates_detail::RowsToBlock<3> emulated_avx512_rows_to_block<3>(bool);

}  // namespace testing_support
}  // namespace damsph
