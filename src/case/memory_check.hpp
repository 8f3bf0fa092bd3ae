// The memory check of the particle build: a case whose particles would not
// fit in this machine's memory is refused with a CaseError at its
// <definition>, saying how many particles, how much memory and what to
// change, instead of ending in std::bad_alloc or the kernel's OOM killer.
// build_particles (particle_builder.hpp) makes it in three steps:
//  1. before anything is drawn, an estimate from the drawing commands' node
//     ranges (estimate_particles) against the memory available;
//  2. while drawing, a limit on the lattice's nodes (the shapes that the
//     estimate bounds only loosely: cylinders, spheres, rotated boxes, fills,
//     the insides of prisms and STL solids);
//  3. once drawn, the exact particle count against what the command that
//     asked for the particles (damsph build, damsph run) needs per particle.
#pragma once

#include <cstddef>
#include <string>

#include "case/case_spec.hpp"

namespace damsph {

/// The particles of a case estimated from its commands, without drawing them.
/// Each drawing command (with a setmkfluid or setmkbound pen, its points
/// active) counts the lattice nodes of its node range, one node wider on
/// every side and clipped to pointmin..pointmax; overlapping commands count
/// twice, and setmkvoid subtracts nothing: an upper bound, not a count.
struct ParticleEstimate {
  double lattice_nodes = 0;  // the nodes of the definition
  /// Commands whose range is close to what they draw: boxes aligned with the
  /// axes (solid: its volume; faces: one plane of nodes per face), fillbox,
  /// points, lines (their samples), faces of surfaces, prisms and STL files
  /// (the lattice lines that cross each face along its main axis).
  double tight = 0;
  /// The others, bounded by their whole bounding node range: cylinders,
  /// spheres, rotated boxes, fillpoint (the whole definition), the insides
  /// of prisms and STL solids (autofill).
  double loose = 0;
  bool erases = false;  // some drawing command has a setmkvoid pen
  double tight_total() const { return tight < lattice_nodes ? tight : lattice_nodes; }
  double total() const { return tight + loose < lattice_nodes ? tight + loose : lattice_nodes; }
};

/// The estimate of a read case. Constructs the case's lattice, so a
/// definition with too many nodes to index is a CaseError here.
ParticleEstimate estimate_particles(const CaseSpec& spec);

/// What a command needs per particle at its peak, and its name in messages.
struct MemoryNeed {
  double bytes_per_particle = 0;
  std::string what;  // e.g. "damsph run (3D, mixed precision)"
};

/// The bytes of memory this process can still take: /proc/meminfo's
/// MemAvailable (else sysconf(_SC_AVPHYS_PAGES) pages), or less when a
/// cgroup v2 limit (memory.max - memory.current) leaves less.
/// TEST ONLY: the environment variable DAMSPH_TEST_AVAILABLE_MEMORY_BYTES,
/// when set to a number, replaces the figure (so that tests can check the
/// refusals without a machine that lacks the memory); never set it otherwise.
double available_memory_bytes();

/// The most particles damsph can number (its particle ids are 32-bit).
constexpr double max_particles = 4294967295.0;

/// Step 1: a CaseError at <definition> when the estimate's tight part (the
/// part that is not far above what the commands draw) exceeds max_particles,
/// or needs more than available bytes: with `builder` per node, or, when no
/// command erases (so that the particles are not fewer than the nodes
/// drawn), with `need` per particle.
void check_estimate(const CaseSpec& spec, const ParticleEstimate& estimate, const MemoryNeed& builder,
                    const MemoryNeed& need, double available);

/// Step 2: the error when the nodes drawn so far, `nodes` after the command
/// at `command` (named `name`), need more than available bytes at
/// `builder` per node.
[[noreturn]] void fail_drawn_nodes(const CaseSpec& spec, std::size_t nodes, const SourceLocation& command,
                                   const std::string& name, const MemoryNeed& builder, double available,
                                   const ParticleEstimate& estimate);

/// Step 3: a CaseError at <definition> when `count` particles (counted, once
/// drawn) exceed max_particles or need more than available bytes at `need`.
void check_count(const CaseSpec& spec, std::size_t count, const MemoryNeed& need, double available);

/// A size as messages give it: "640 GiB", "12.5 MiB", "123 KiB", "900 bytes".
std::string bytes_text(double bytes);

}  // namespace damsph
