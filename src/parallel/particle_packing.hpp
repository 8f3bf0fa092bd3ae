// The carried state of chosen particles as bytes, and back: what travels
// between ranks for halos and migration (ParticleArrays::for_each_carried_field:
// position, velocity, density, the previous step's velocity and density, id,
// mk, kind). Derived fields are recomputed where the particles land; the
// moving references and mDBC normals are per id and every rank holds them
// all. Pure: the transport is MpiContext::exchange.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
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

}  // namespace damsph
