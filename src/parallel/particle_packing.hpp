// The carried state of chosen particles as bytes, and back: what travels
// between ranks for halos and migration (ParticleArrays::for_each_carried_field:
// position, velocity, density, the previous step's velocity and density, id,
// mk, kind). Derived fields are recomputed where the particles land; the
// moving references and mDBC normals are per id and every rank holds them
// all. Pure: the transport is MpiContext::exchange.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "backends/particle_arrays.hpp"

namespace damsph {

/// Bytes per particle of pack_particles.
template <int D>
std::size_t packed_particle_bytes() {
  ParticleArrays<D> probe;
  std::size_t bytes = 0;
  ParticleArrays<D>::for_each_carried_field(probe, probe, [&](auto& field, auto&) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    static_assert(std::is_trivially_copyable_v<T>);
    bytes += sizeof(T);
  });
  return bytes;
}

/// The particles at `index` (any order; packed in that order), field after field.
template <int D>
std::vector<std::byte> pack_particles(ParticleArrays<D>& p, const std::vector<std::uint32_t>& index) {
  std::vector<std::byte> out(index.size() * packed_particle_bytes<D>());
  std::size_t at = 0;
  ParticleArrays<D>::for_each_carried_field(p, p, [&](auto& field, auto&) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    for (std::uint32_t i : index) {
      std::memcpy(out.data() + at, &field[i], sizeof(T));
      at += sizeof(T);
    }
  });
  return out;
}

/// Appends the particles packed in `bytes` to p's carried fields (the
/// derived fields are resized). std::invalid_argument if the size is not a
/// whole number of particles.
template <int D>
void unpack_particles(ParticleArrays<D>& p, const std::vector<std::byte>& bytes) {
  const std::size_t per = packed_particle_bytes<D>();
  if (bytes.size() % per != 0)
    throw std::invalid_argument("unpack_particles: not a whole number of packed particles");
  const std::size_t n = bytes.size() / per, first = p.size();
  std::size_t at = 0;
  ParticleArrays<D>::for_each_carried_field(p, p, [&](auto& field, auto&) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    field.resize(first + n);
    for (std::size_t k = 0; k < n; ++k) {
      std::memcpy(&field[first + k], bytes.data() + at, sizeof(T));
      at += sizeof(T);
    }
  });
  p.resize(first + n);
}

/// The particles of several packings, each in increasing id (ids distinct
/// over all of them), merged into one set in increasing id: a merge of the
/// runs (a heap of their heads) and one copy of each field from the packed
/// bytes, with no unpacking first and no sort. What a parallel run's gather
/// does on rank 0.
template <int D>
ParticleArrays<D> unpack_particles_merged_by_id(const std::vector<std::vector<std::byte>>& packings,
                                                bool derived_in_float) {
  const std::size_t per = packed_particle_bytes<D>();
  std::vector<std::size_t> count(packings.size());
  std::size_t total = 0;
  for (std::size_t b = 0; b < packings.size(); ++b) {
    if (packings[b].size() % per != 0)
      throw std::invalid_argument("unpack_particles_merged_by_id: not a whole number of packed particles");
    count[b] = packings[b].size() / per;
    total += count[b];
  }
  // Where each field starts in a packing of n particles: n times the bytes
  // per particle of the fields before it.
  std::vector<std::size_t> field_prefix;
  std::size_t id_prefix = 0;
  {
    ParticleArrays<D> probe;
    std::size_t prefix = 0;
    ParticleArrays<D>::for_each_carried_field(probe, probe, [&](auto& field, auto&) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      if (static_cast<const void*>(&field) == static_cast<const void*>(&probe.id)) id_prefix = prefix;
      field_prefix.push_back(prefix);
      prefix += sizeof(T);
    });
  }
  const auto id_at = [&](std::size_t b, std::size_t i) {
    std::uint32_t id;
    std::memcpy(&id, packings[b].data() + count[b] * id_prefix + i * sizeof(std::uint32_t), sizeof id);
    return id;
  };
  // The merge: (packing, index) of each output particle, in increasing id.
  using Head = std::pair<std::uint32_t, std::uint32_t>;  // (id, packing)
  std::vector<Head> heap;
  std::vector<std::size_t> next(packings.size(), 0);
  for (std::size_t b = 0; b < packings.size(); ++b)
    if (count[b] > 0) heap.emplace_back(id_at(b, 0), static_cast<std::uint32_t>(b));
  const auto later = [](const Head& a, const Head& c) { return a.first > c.first; };
  std::make_heap(heap.begin(), heap.end(), later);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> source(total);  // (packing, index)
  for (std::size_t k = 0; k < total; ++k) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const std::uint32_t b = heap.back().second;
    source[k] = {b, static_cast<std::uint32_t>(next[b]++)};
    if (next[b] < count[b]) {
      heap.back().first = id_at(b, next[b]);
      std::push_heap(heap.begin(), heap.end(), later);
    } else {
      heap.pop_back();
    }
  }
  ParticleArrays<D> out;
  out.derived_in_float = derived_in_float;
  std::size_t f = 0;
  ParticleArrays<D>::for_each_carried_field(out, out, [&](auto& field, auto&) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    field.resize(total);
    const std::size_t prefix = field_prefix[f++];
    for (std::size_t k = 0; k < total; ++k) {
      const auto [b, i] = source[k];
      std::memcpy(&field[k], packings[b].data() + count[b] * prefix + i * sizeof(T), sizeof(T));
    }
  });
  out.resize(total);
  return out;
}

}  // namespace damsph
