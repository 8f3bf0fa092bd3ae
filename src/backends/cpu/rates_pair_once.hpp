// The pair-once CPU force loop (the default): each pair of particles is
// evaluated once, by the first of the two in sorted order, and its terms go
// to both.
// Newton's third law holds pair by pair in the pair functions: seen from b
// (reversed_pair_input, src/physics/interaction.hpp) the pressure and
// viscous term is exactly -a's and the continuity term exactly a's (equal
// fluid masses); only b's density diffusion term is evaluated apart (m_a /
// rho_a and the hydrostatic difference of r_ba). So half the candidates
// are tested and half the pair terms computed, for the price of writing
// b's terms to memory ("scatter").
//
// An evaluation runs in three phases in one parallel region:
//  A. every boundary particle gathers its fluid neighbours (its density
//     rate is the gather loops' to the last bit where it has not left its
//     sorted cell), marks them as having a boundary neighbour (1 byte per
//     particle: their density diffusion is dropped, fluid_density_rate), and
//     adds to the accumulators of those after it in sorted order their terms
//     from it;
//  B. every fluid particle a evaluates its pairs with the particles after it
//     in sorted order (the candidate rows around its cell from its own
//     row on, cut to j > a: half of them), adding its own terms to its
//     sums and a fluid b's to b's accumulators (a boundary b's own rate is
//     A's), and gathers its mirror images in y = 0 without scattering
//     (b's mirror pass gathers the same pair). So each pair is evaluated
//     once: a fluid pair and a (boundary, later fluid) pair here or in A, a
//     (fluid, later boundary) pair by the fluid particle.
//  Both scatter, and A marks, race-free without atomics: tiles of 2 reach
//  cells per axis, processed in 2^D colours, one colour at a time; a
//  particle writes only to particles within reach cells of its own, so two
//  tiles of one colour never write to the same particle. The candidate
//  rows are those of the particle's sorted cell (not of its current
//  position, which may have moved since the sort), so the pair relation is
//  symmetric and the writes stay within reach;
//  C. each fluid particle's sums become its rates (gravity added), and the
//     time step's reductions.
// Every particle's accumulators receive their terms in a fixed order (per
// colour, from the one tile that may write them, in that tile's order), so
// the rates do not depend on the number of threads. They differ from the
// gather loops' in the order of the sums, and the scattered terms are summed
// in the derived fields' scalar (float in mixed precision: DualSPHysics sums
// in float throughout) rather than in double: tests/test_cpu_pair_once.cpp
// and FastLoop.PairOnceMixedRun* bound the difference. The time step is the gather loops' to the last
// bit: min_a h / (c_a + max_b |mu_ab|) = h / max over pairs of (c + |mu|),
// by the monotonicity of rounding, with |mu_ab| = |mu_ba| exactly.
// Memory: 1 byte per particle (the marks: bytes, not bits, so that two
// tiles never write to one word); the accumulators are the derived fields'
// rates (ParticleRate: acceleration and density rate side by side, so that
// a scattered pair is one vector read-modify-write in 3D).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends/cpu/rates_fast.hpp"

namespace damsph {
namespace fast_rates_detail {

/// Where the pair-once loop adds b's terms (fluid b only), and what it reads
/// of b for them.
template <int D, class T>
struct PairOnceTargets {
  ParticleRate<D, T>* rate;             // b's sums (zeroed before the loop)
  const std::uint8_t* near_boundary;    // 1: b has a boundary neighbour
  bool drop_near_boundary;              // then b's diffusion is dropped
};

/// Particle a's own sums over its pairs.
template <int D>
struct PairOnceSums {
  Vec<D> acceleration;
  Real density_rate;
};

/// Adds (a_0, ..., a_{D-1}, drho) to r: in 3D as one vector of 4 T (one
/// load, one addition, one store: the same sums component by component).
template <int D, class T>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void add_to_rate(ParticleRate<D, T>& r, const T (&t)[D + 1]) {
#if defined(__GNUC__)
  if constexpr (D == 3) {
    typedef T Four __attribute__((vector_size(4 * sizeof(T))));
    static_assert(sizeof(Four) == sizeof(ParticleRate<D, T>), "a rate is one vector");
    Four v, add = {t[0], t[1], t[2], t[3]};
    std::memcpy(&v, &r, sizeof v);
    v += add;
    std::memcpy(&r, &v, sizeof v);
    return;
  }
#endif
  for (int d = 0; d < D; ++d) r.acceleration[d] += t[d];
  r.density_rate += t[D];
}

/// The m pairs of blk: the terms vectorised (fluid_pair_block, with b's
/// diffusion when scattering), a's summed in double into own (its diffusion
/// left out when drop_a), b's added to b's accumulators in T when `to` is
/// not null and b is fluid; max_sound_mu takes c + |mu| of a and of each
/// such b.
template <int D, class T, class Kernel>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void fluid_pairs_once(const PairConstants<D, T>& c, const Kernel& kernel,
                             NeighbourBlock<D, T>& blk, std::uint32_t m, bool drop_a,
                             const PairOnceTargets<D, T>* to, PairOnceSums<D>& own,
                             Real& max_sound_mu) {
  constexpr ViscosityModel kArtificial = ViscosityModel::Artificial;
  using None = FixedModels<kArtificial, DensityDiffusion::None>;
  using Molteni = FixedModels<kArtificial, DensityDiffusion::MolteniColagrossi>;
  using Fourtakas = FixedModels<kArtificial, DensityDiffusion::Fourtakas>;
  const std::uint32_t mp = NeighbourBlock<D, T>::padded(m);
  const bool both = to != nullptr;
  switch (c.diffusion) {
    case DensityDiffusion::None:
      both ? fluid_pair_block<D, T, None, Kernel, PairSides::Both>(c, kernel, blk, mp)
           : fluid_pair_block<D, T, None, Kernel>(c, kernel, blk, mp);
      break;
    case DensityDiffusion::MolteniColagrossi:
      both ? fluid_pair_block<D, T, Molteni, Kernel, PairSides::Both>(c, kernel, blk, mp)
           : fluid_pair_block<D, T, Molteni, Kernel>(c, kernel, blk, mp);
      break;
    default:  // the two Fourtakas variants differ only in the drop
      both ? fluid_pair_block<D, T, Fourtakas, Kernel, PairSides::Both>(c, kernel, blk, mp)
           : fluid_pair_block<D, T, Fourtakas, Kernel>(c, kernel, blk, mp);
      break;
  }
  // a's sums in kSums partial sums of double (pair k into sum k mod kSums),
  // which vectorise, combined in a fixed order: the same result from every
  // instruction-set clone. The padding pairs' terms are zeroed first (kLanes
  // entries from m on, a fixed count, whole vectors: the arrays have room).
  for (int r = 0; r < D + 3; ++r)
    for (std::uint32_t l = 0; l < NeighbourBlock<D, T>::kLanes; ++l) blk.term[r][m + l] = T(0);
  constexpr int kSums = 8;
  static_assert(NeighbourBlock<D, T>::kLanes % kSums == 0, "blocks hold whole groups of sums");
  // The time step's c + |mu| of the pair: of a, and of b when b is fluid
  // and its terms are scattered: max(c_a, c_b) + |mu| = max(c_a + |mu|,
  // c_b + |mu|) (rounding is monotone), c_b counted as 0 otherwise (the
  // padding pairs' |mu| is 0: they add c_a or a c_b already counted).
  const Real keep_a = drop_a ? Real(0) : Real(1);
  const T keep_b = to != nullptr ? T(1) : T(0);
  Real sum[D + 1][kSums];  // set by either version below
  Real max_c_mu[kSums];
#if defined(__GNUC__) && !defined(__clang__)
  // The same operations lane by lane as the loop below, written as vectors
  // of 4 (GCC's vector extensions, the conditional on vectors included;
  // each clone compiles them for its own instruction set): the partial sums
  // stay in registers and the terms are read by whole loads (the plain loop
  // was compiled into loads of single lanes and partial sums kept on the
  // stack, about 150 instructions per 8 pairs). The partial sums, hence the
  // rates, are the same to the bit.
  {
    typedef Real Sums4 __attribute__((vector_size(4 * sizeof(Real))));
    typedef T Terms4 __attribute__((vector_size(4 * sizeof(T))));
    constexpr int kHalves = kSums / 4;
    // (Helpers with reference arguments: a 32-byte vector returned by value
    // would change the ABI of the baseline clone, -Wpsabi.)
    const auto load = [](Terms4& v, const T* p) { std::memcpy(&v, p, sizeof v); };
    const auto widened = [](Sums4& w, const T* p) {
      for (int l = 0; l < 4; ++l) w[l] = Real(p[l]);
    };
    Sums4 s[D + 1][kHalves] = {};
    Sums4 top[kHalves] = {};
    const Terms4 sound_a = Terms4{} + blk.sound_a;
    for (std::uint32_t k = 0; k < mp; k += kSums)
      for (int half = 0; half < kHalves; ++half) {
        const std::uint32_t q = k + 4 * static_cast<std::uint32_t>(half);
        Sums4 w, x;
        for (int d = 0; d < D; ++d) {
          widened(w, blk.term[d] + q);
          s[d][half] += w;
        }
        widened(w, blk.term[D] + q);
        widened(x, blk.term[D + 1] + q);
        s[D][half] += w + keep_a * x;
        Terms4 fluid, sound_b;
        load(fluid, blk.fluid + q);
        load(sound_b, blk.sound_b + q);
        const Terms4 c_b = keep_b * fluid * sound_b;
        const Terms4 c_pair = sound_a < c_b ? c_b : sound_a;  // std::max(c_a, c_b)
        widened(w, blk.term[D + 2] + q);
        Sums4 c_mu;
        for (int l = 0; l < 4; ++l) c_mu[l] = Real(c_pair[l]);
        c_mu += w;
        top[half] = top[half] < c_mu ? c_mu : top[half];  // std::max(top, c_mu)
      }
    for (int half = 0; half < kHalves; ++half)
      for (int l = 0; l < 4; ++l) {
        for (int d = 0; d <= D; ++d) sum[d][4 * half + l] = s[d][half][l];
        max_c_mu[4 * half + l] = top[half][l];
      }
  }
#else
  for (int l = 0; l < kSums; ++l) {
    for (int d = 0; d <= D; ++d) sum[d][l] = 0;
    max_c_mu[l] = 0;
  }
  const T sound_a_t = blk.sound_a;
  for (std::uint32_t k = 0; k < mp; k += kSums)
    for (int l = 0; l < kSums; ++l) {
      for (int d = 0; d < D; ++d) sum[d][l] += Real(blk.term[d][k + l]);
      sum[D][l] += Real(blk.term[D][k + l]) + keep_a * Real(blk.term[D + 1][k + l]);
      const T c_pair = std::max(sound_a_t, keep_b * blk.fluid[k + l] * blk.sound_b[k + l]);
      max_c_mu[l] = std::max(max_c_mu[l], Real(c_pair) + Real(blk.term[D + 2][k + l]));
    }
#endif
  for (int d = 0; d <= D; ++d) {
    const Real total = ((sum[d][0] + sum[d][1]) + (sum[d][2] + sum[d][3])) +
                       ((sum[d][4] + sum[d][5]) + (sum[d][6] + sum[d][7]));
    if (d < D)
      own.acceleration[d] += total;
    else
      own.density_rate += total;
  }
  for (int l = 0; l < kSums; ++l) max_sound_mu = std::max(max_sound_mu, max_c_mu[l]);
  if (to != nullptr) {
    ParticleRate<D, T>* const rate = to->rate;
    const std::uint8_t* const near_boundary = to->near_boundary;
    const bool drop = to->drop_near_boundary;
    for (std::uint32_t k = 0; k < m; ++k) {
      if (blk.fluid[k] == 0) continue;
      const std::uint32_t j = blk.index[k];
      const T diffusion = drop && near_boundary[j] != 0 ? T(0) : blk.term[D + 3][k];
      T t[D + 1];
      for (int d = 0; d < D; ++d) t[d] = -blk.term[d][k];  // b's acceleration: exactly -a's
      t[D] = blk.term[D][k] + diffusion;
      add_to_rate(rate[j], t);
    }
  }
}

/// The m pairs of blk of boundary particle a with its fluid neighbours b,
/// in sorted order, those from `later` on after a: the terms vectorised
/// (fluid_pair_block, BOnly; no density diffusion from a boundary
/// neighbour, so the model does not matter); a's continuity terms added to
/// density_rate in list order, in double, as sum_boundary_pairs adds them
/// (the gather loops' sum to the bit); the later b's terms added to their
/// accumulators (an earlier b evaluates the pair itself); max_sound_mu takes
/// c_b + |mu| of every pair (an earlier b's is one its own evaluation
/// counts too: the maximum does not change).
template <int D, class T, class Kernel>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void boundary_pairs_once(const PairConstants<D, T>& c, const Kernel& kernel,
                                NeighbourBlock<D, T>& blk, std::uint32_t m, std::uint32_t later,
                                const PairOnceTargets<D, T>& to, Real& density_rate,
                                Real& max_sound_mu) {
  using Models = FixedModels<ViscosityModel::Artificial, DensityDiffusion::None>;
  fluid_pair_block<D, T, Models, Kernel, PairSides::BOnly>(c, kernel, blk, NeighbourBlock<D, T>::padded(m));
  for (std::uint32_t k = 0; k < m; ++k) density_rate += Real(blk.term[D + 3][k]);
  ParticleRate<D, T>* const rate = to.rate;
  for (std::uint32_t k = later; k < m; ++k) {
    T t[D + 1];
    for (int d = 0; d <= D; ++d) t[d] = blk.term[d][k];
    add_to_rate(rate[blk.index[k]], t);
  }
  // c_b + |mu| in partial maxima that vectorise (the padding pairs repeat
  // the last one).
  constexpr int kMax = 8;
  Real max_c_mu[kMax] = {};
  for (std::uint32_t k = 0; k < NeighbourBlock<D, T>::padded(m); k += kMax)
    for (int l = 0; l < kMax; ++l)
      max_c_mu[l] = std::max(max_c_mu[l], Real(blk.sound_b[k + l]) + Real(blk.term[D + 2][k + l]));
  for (int l = 0; l < kMax; ++l) max_sound_mu = std::max(max_sound_mu, max_c_mu[l]);
}

}  // namespace fast_rates_detail

/// fluid_pairs_once compiled for each instruction set (rates_simd.cpp).
#define DAMSPH_DECLARE_FLUID_PAIRS_ONCE(D, KERNEL, T)                                          \
  void fluid_pairs_once_dispatch(const PairConstants<D, T>& c, const KERNEL<D, T>& kernel,    \
                                 fast_rates_detail::NeighbourBlock<D, T>& blk, std::uint32_t m, \
                                 bool drop_a,                                                  \
                                 const fast_rates_detail::PairOnceTargets<D, T>* to,           \
                                 fast_rates_detail::PairOnceSums<D>& own, Real& max_sound_mu);
DAMSPH_FOR_EACH_FLUID_PAIRS(DAMSPH_DECLARE_FLUID_PAIRS_ONCE)
#undef DAMSPH_DECLARE_FLUID_PAIRS_ONCE
#define DAMSPH_DECLARE_BOUNDARY_PAIRS_ONCE(D, KERNEL, T)                                          \
  void boundary_pairs_once_dispatch(const PairConstants<D, T>& c, const KERNEL<D, T>& kernel,    \
                                    fast_rates_detail::NeighbourBlock<D, T>& blk, std::uint32_t m, \
                                    std::uint32_t later,                                          \
                                    const fast_rates_detail::PairOnceTargets<D, T>& to,           \
                                    Real& density_rate, Real& max_sound_mu);
DAMSPH_FOR_EACH_FLUID_PAIRS(DAMSPH_DECLARE_BOUNDARY_PAIRS_ONCE)
#undef DAMSPH_DECLARE_BOUNDARY_PAIRS_ONCE

/// The tiles of 2 reach cells per axis of the grid, by colour (the parity
/// of each tile coordinate: 2^D colours), each tile as its first cell's
/// coordinates.
template <int D>
std::vector<std::vector<std::array<int, D>>> pair_once_tiles(const CellGridShape<D>& shape) {
  const int side = 2 * shape.reach;
  int tiles[D];
  for (int a = 0; a < D; ++a) tiles[a] = (shape.dims[a] + side - 1) / side;
  std::vector<std::vector<std::array<int, D>>> by_colour(std::size_t(1) << D);
  std::array<int, D> t{};
  while (true) {
    int colour = 0;
    std::array<int, D> first{};
    for (int a = 0; a < D; ++a) {
      colour |= (t[a] & 1) << a;
      first[a] = t[a] * side;
    }
    by_colour[static_cast<std::size_t>(colour)].push_back(first);
    int a = 0;
    while (a < D && ++t[a] == tiles[a]) t[a++] = 0;
    if (a == D) break;
  }
  return by_colour;
}

/// The pair-once loop (see the top of this file); requires
/// pair_block_applies(params) (compute_rates_fast otherwise).
template <int D, class Kernel>
RateSummary compute_rates_pair_once(ParticleArrays<D>& p, const CellGrid<D>& grid,
                                    const PhysicsParams<D>& params, const Kernel& kernel,
                                    FastRatesScratch<D>& scratch) {
  using namespace fast_rates_detail;
  using T = typename Kernel::Scalar;
  const PairConstants<D, T> c = pair_constants<T>(params);
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const RowSimd simd = row_simd();
  const RowFilter<D> vector_filter = row_filter<D>(simd);
  // The fused filter-and-fills of the fluid and the boundary pass (null:
  // the list and fill_block run).
  const bool fused = std::is_same_v<T, float> && fused_rows_enabled();
  const RowsToBlock<D> fill_any = fused ? rows_to_block<D>(simd, true) : nullptr;
  const RowsToBlock<D> fill_fluid = fused ? fluid_rows_to_block<D>(simd) : nullptr;
  DerivedFields<D, T>& d = p.template derived<T>();
  prepare_fast_rates(p, grid, params.eos, scratch, d);
  scratch.near_boundary.assign(static_cast<std::size_t>(n), 0);

  const CellGridShape<D>& shape = grid.shape;
  const ParticleKind* kind = p.kind.data();
  const std::uint32_t* begin = grid.begin.data();
  const Real support2 = 4 * params.h * params.h;
  const Vec<D>* position = p.position.data();
  const Vec<D>* velocity = p.velocity.data();
  const Real* density = p.density.data();
  const T* sound = d.sound_speed.data();
  const T* pressure_term = d.pressure_term.data();
  const std::uint64_t* fluid_cells = scratch.fluid_cells.data();
  std::uint8_t* near_boundary = scratch.near_boundary.data();
  const std::uint32_t size = static_cast<std::uint32_t>(p.size());
  const Real* coordinate[D];
  for (int a = 0; a < D; ++a) coordinate[a] = scratch.coordinate[a].data();
  const RowSources<D> sources = row_sources(p, d, scratch);
  const PairOnceTargets<D, T> targets{d.rate.data(), near_boundary,
                                      params.diffusion != DensityDiffusion::FourtakasFull};
  // A cell's rows are kept whole (CandidateRows): (2 reach + 1)^(D - 1) of them.
  {
    std::uint32_t rows_per_cell = 1;
    for (int a = 1; a < D; ++a) rows_per_cell *= static_cast<std::uint32_t>(2 * shape.reach + 1);
    if (rows_per_cell > CandidateRows::kMax)
      throw std::invalid_argument("compute_rates_pair_once: cells of 2h / " + std::to_string(shape.reach) +
                                  " have " + std::to_string(rows_per_cell) + " candidate rows, more than the " +
                                  std::to_string(CandidateRows::kMax) + " it keeps (the solver's cells are of 2h or h)");
  }
  const auto tiles = pair_once_tiles<D>(shape);
  const int side = 2 * shape.reach;

  Real min_force_dt = 1e30, max_acc = 0, max_sound_mu = 0;
  std::int64_t non_finite = -1;
#pragma omp parallel if (n >= kMinParallelSize / 4)
  {
    static thread_local std::vector<std::uint32_t> list;
    static thread_local NeighbourBlock<D, T> block;
    static thread_local std::vector<Real> distance2;
    // The candidate rows of the last cell visited, which its particles
    // share: A's (those with fluid), B's (from the cell's own row on).
    CandidateRows a_rows, b_rows;
    std::int64_t a_rows_cell = -1, b_rows_cell = -1;

    // The accumulators start at zero.
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      d.rate[i] = ParticleRate<D, T>{Vec<D, T>::zero(), T(0)};
    }

    constexpr std::uint32_t kChunk = NeighbourBlock<D, T>::kChunk;
    // Appends the pairs of the particle at ri (fields a) with the candidates
    // of `rows` of the kinds selected to the block, from m on: by the fused
    // filter-and-fill `fill` where there is one, else by list and fill_block
    // (the same block); flush() sums and empties the block whenever the next
    // piece may not fit. Then empties rows.
    const auto append_rows = [&](const Vec<D>& ri, const PairSide<D>& a, RowsToBlock<D> fill, KindSelect kinds,
                                 bool mirrored, CandidateRows& rows, std::uint32_t& m, const auto& flush) {
      RowsCursor at = RowsCursor::start(rows);
      while (true) {
        bool filled = false;
        if constexpr (std::is_same_v<T, float>) {
          if (fill != nullptr) {
            m = fill(ri, a, sources, mirrored, support2, rows, at, block, m);
            filled = true;
          }
        }
        if (!filled)
          m = append_rows_in_pieces<kChunk>(rows, at, m, [&](std::uint32_t pb, std::uint32_t pe, std::uint32_t at_m) {
            const std::uint32_t k = append_row_neighbours<D>(ri, coordinate, kind, size, kinds, mirrored, support2,
                                                             vector_filter, pb, pe, list, distance2, 0);
            fill_block<D, T>(ri, a, list.data(), k, mirrored, position, velocity, density, pressure_term, sound,
                             kind, block, at_m);
            return at_m + k;
          });
        if (at.done(rows)) break;
        flush();
      }
      rows.count = 0;
    };
    // Calls visit(i, cell) for each particle of each tile of one colour,
    // the tiles shared among the threads, a tile's cells in sorted order.
    const auto for_each_in_colour = [&](const std::vector<std::array<int, D>>& colour,
                                        const auto& visit) {
#pragma omp for schedule(dynamic, 1) reduction(max : max_sound_mu, non_finite)
      for (std::size_t t = 0; t < colour.size(); ++t) {
        int lo[D], hi[D], cell[D];
        for (int a = 0; a < D; ++a) {
          lo[a] = colour[t][a];
          hi[a] = std::min(lo[a] + side, shape.dims[a]);
        }
        const auto cells_of_row = [&] {
          for (cell[0] = lo[0]; cell[0] < hi[0]; ++cell[0]) {
            const std::int64_t ci = shape.linear(cell);
            for (std::uint32_t i = begin[ci]; i < begin[ci + 1]; ++i) visit(i, cell, max_sound_mu, non_finite);
          }
        };
        if constexpr (D == 2) {
          for (cell[1] = lo[1]; cell[1] < hi[1]; ++cell[1]) cells_of_row();
        } else {
          for (cell[2] = lo[2]; cell[2] < hi[2]; ++cell[2])
            for (cell[1] = lo[1]; cell[1] < hi[1]; ++cell[1]) cells_of_row();
        }
      }
    };

    // A: boundary particles: their own continuity over every fluid
    // neighbour (gathered), the marks of those neighbours, and the terms of
    // the fluid neighbours after them in sorted order (scattered; those
    // before them gather the pair in B).
    for (const auto& colour : tiles)
      for_each_in_colour(colour, [&](std::uint32_t i, const int* cc, Real& max_mu_local,
                                     std::int64_t& non_finite_local) {
        if (is_fluid(kind, i)) return;
        const Vec<D> ri = position[i];
        Rates<D> rates = zero_rates<D>();
        const auto mark = [&](std::uint32_t j) { near_boundary[j] = 1; };
        const PairSide<D> a{velocity[i], density[i], sound[i], pressure_term[i]};
        // The m fluid neighbours in the block (in sorted order): their
        // marks, i's own density rate from them and the terms of those
        // after i.
        std::uint32_t m = 0;
        const auto sum_block = [&] {
          if (m == 0) return;
          pad_block(block, m);
          for (std::uint32_t k = 0; k < m; ++k) mark(block.index[k]);
          const auto later = static_cast<std::uint32_t>(std::upper_bound(block.index, block.index + m, i) -
                                                        block.index);
          boundary_pairs_once_dispatch(c, kernel, block, m, later, targets, rates.density_rate, max_mu_local);
          m = 0;
        };
        // Its rows' fluid candidates (rows without fluid left out),
        // filtered and filled in one pass where the fused filter runs, else
        // by list and fill_block (the same block); summed whenever the
        // block may not hold the next piece, and at the end.
        CandidateRows rows;
        const std::int64_t ci = shape.linear(cc);
        if (ci != a_rows_cell) {
          a_rows.count = 0;
          for_each_candidate_cell_row_of_cell<D>(shape, cc, [&](std::int64_t first, std::int64_t last) {
            if (any_fluid_cell(fluid_cells, first, last)) a_rows.add(begin[first], begin[last]);
          });
          a_rows_cell = ci;
        }
        rows = a_rows;
        append_rows(ri, a, fill_fluid, KindSelect::Fluid, false, rows, m, sum_block);
        sum_block();
        if (D == 3 && params.mirror_y0 && ri[1] < 2 * params.h) {
          Vec<D> mirror_point = ri;
          mirror_point[1] = -ri[1];
          m = gather_neighbours<D>(shape, begin, ri, mirror_point, coordinate, kind, size,
                                   fluid_cells, true, true, support2, vector_filter, list, distance2);
          sum_boundary_pairs(c, kernel, ri, velocity[i], list.data(), m, true, position, velocity,
                             rates, mark);
        }
        d.rate[i].density_rate = static_cast<T>(rates.density_rate);
        if (!std::isfinite(rates.density_rate)) non_finite_local = std::max<std::int64_t>(non_finite_local, i);
      });

    // B: fluid particles: their pairs with the particles after them in
    // sorted order (b's terms scattered to fluid b) and their mirror images
    // in y = 0 (gathered: b's mirror pass gathers the same pair).
    for (const auto& colour : tiles)
      for_each_in_colour(colour, [&](std::uint32_t i, const int* cc, Real& max_mu_local, std::int64_t&) {
        if (!is_fluid(kind, i)) return;
        const Vec<D> ri = position[i];
        const PairSide<D> a{velocity[i], density[i], sound[i], pressure_term[i]};
        const bool drop_a = targets.drop_near_boundary && near_boundary[i] != 0;
        PairOnceSums<D> own{Vec<D>::zero(), 0};
        std::uint32_t m = 0;
        const auto sum_block = [&](bool scatter) {
          pad_block(block, m);
          fluid_pairs_once_dispatch(c, kernel, block, m, drop_a,
                                    scatter ? &targets : nullptr, own, max_mu_local);
          m = 0;
        };
        CandidateRows rows;
        const auto append = [&](bool mirrored, bool scatter) {
          append_rows(ri, a, fill_any, KindSelect::Any, mirrored, rows, m, [&] { sum_block(scatter); });
        };
        // The rows from i's own on (those before it hold no later
        // particle), the same for every particle of the cell but the first,
        // i's own, which starts after i (an empty row appends nothing).
        const std::int64_t ci = shape.linear(cc);
        if (ci != b_rows_cell) {
          b_rows.count = 0;
          for_each_candidate_cell_row_of_cell<D>(
              shape, cc, [&](std::int64_t first, std::int64_t last) { b_rows.add(begin[first], begin[last]); },
              true);
          b_rows_cell = ci;
        }
        rows = b_rows;
        rows.b[0] = i + 1;  // the first row is i's own: it holds i, so it was not left out
        append(false, true);
        sum_block(true);
        if (D == 3 && params.mirror_y0 && ri[1] < 2 * params.h) {
          Vec<D> mirror_point = ri;
          mirror_point[1] = -ri[1];
          for_each_candidate_row<D>(shape, begin, mirror_point, [&](std::uint32_t b, std::uint32_t e) {
            rows.add(b, e);
            if (rows.full()) append(true, false);
          });
          append(true, false);
          sum_block(false);
        }
        ParticleRate<D, T>& r = d.rate[i];
        for (int k = 0; k < D; ++k)
          r.acceleration[k] = static_cast<T>(Real(r.acceleration[k]) + own.acceleration[k]);
        r.density_rate = static_cast<T>(Real(r.density_rate) + own.density_rate);
      });

    // C: the fluid particles' rates and the time step's reductions.
#pragma omp for schedule(static) reduction(min : min_force_dt) \
    reduction(max : max_acc, non_finite, max_sound_mu)
    for (std::int64_t i = 0; i < n; ++i) {
      if (!is_fluid(kind, static_cast<std::uint32_t>(i))) continue;
      // A parallel run's halo copy: its sums lack the pairs beyond the halo
      // (its owner has them), so it stays out of the reductions; its sound
      // speed is its owner's, and the largest c + mu over the ranks is the
      // largest over all pairs (CpuBackend::set_parallel_cells).
      if (scratch.skip && scratch.skip[i]) {
        if (Real(sound[i]) > max_sound_mu) max_sound_mu = Real(sound[i]);
        continue;
      }
      const Vec<D> acc = vec_cast<Real>(d.rate[i].acceleration) + params.gravity;
      d.rate[i].acceleration = vec_cast<T>(acc);
      const Real acc_mag = norm(acc);
      const Real density_rate = Real(d.rate[i].density_rate);
      if (!(std::isfinite(acc_mag) && std::isfinite(density_rate))) non_finite = i;
      if (acc_mag > max_acc) max_acc = acc_mag;
      const Real dtf = force_time_step(params.h, acc_mag);
      if (dtf < min_force_dt) min_force_dt = dtf;
      // A particle without neighbours: c + 0.
      if (Real(sound[i]) > max_sound_mu) max_sound_mu = Real(sound[i]);
    }
  }
  RateSummary s;
  s.min_force_dt = min_force_dt;
  s.min_courant_dt = max_sound_mu > 0 ? courant_viscous_time_step(params.h, max_sound_mu, 0) : 1e30;
  s.max_acceleration = max_acc;
  s.non_finite = non_finite;
  return s;
}

}  // namespace damsph
