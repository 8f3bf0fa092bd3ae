// Helpers for tests that run whole cases through the library.
#pragma once

#include <cstdlib>
#include <string>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "solver/simulation.hpp"

namespace damsph::testing_support {

/// A file of the source tree: the tree the tests were built from, or the
/// one DAMSPH_TEST_SOURCE_DIR names (the tests run on another machine from
/// a copy of the tree: scripts/gpu-bundle.sh).
inline std::string source_path(const std::string& relative) {
  const char* moved = std::getenv("DAMSPH_TEST_SOURCE_DIR");
  return std::string(moved && *moved ? moved : DAMSPH_SOURCE_DIR) + "/" + relative;
}

struct LoadedCase {
  CaseSpec spec;
  InitialParticles initial;
  SolverSettings settings;
};

inline LoadedCase load_case(const std::string& path, double dp = 0) {
  LoadedCase c;
  c.spec = read_case(path, dp);
  c.initial = build_particles(c.spec);
  c.settings = resolve_settings(c.spec, c.initial);
  return c;
}

inline LoadedCase load_case_text(const std::string& xml, double dp = 0) {
  LoadedCase c;
  c.spec = read_case_text(xml, "test-case.xml", dp);
  c.initial = build_particles(c.spec);
  c.settings = resolve_settings(c.spec, c.initial);
  return c;
}

/// Steps a simulation to time t (no outputs).
template <int D>
void advance_to(Simulation<D>& sim, double t) {
  while (sim.counters().time < t) sim.step();
}

}  // namespace damsph::testing_support
