// Running the geometry script of a case on its dp lattice: the job of
// DualSPHysics' GenCase.
#pragma once

#include <vector>

#include "case/case_spec.hpp"
#include "case/memory_check.hpp"

namespace damsph {

/// Run the geometry script of <commands><mainlist> on the dp lattice.
/// Boundary particles come first (fixed, then moving), then fluid; within each
/// group by mk, then by lattice node (x fastest, then y, then z).
/// Particles of boundary mks that have a motion are ParticleKind::MovingBound.
/// When the case asks for normals (<normals>, <initialize> boundnormal_*),
/// InitialParticles::normal holds each boundary particle's vector to its
/// ghost node (mDBC; impl/boundary_normals.hpp, docs/case-format.md); it is
/// empty otherwise.
/// Throws CaseError (e.g. a draw before any setmkfluid/setmkbound, a fillbox
/// seed on a particle, a motion for an mk without particles, a geometryfile
/// that no shapeout writes). If warnings is given, remarks (shapes cut by the
/// definition, shapes that drew nothing) are appended to it.
/// The memory check (memory_check.hpp) comes first: a case whose particles
/// would not fit in the memory available is a CaseError at its <definition>,
/// before anything is allocated, or while drawing, or once drawn, with the
/// figures. It counts what the build itself needs per particle and, when
/// given, `need`: what the command that asked for the particles (damsph
/// build, damsph run) needs per particle at its peak, when that is more.
InitialParticles build_particles(const CaseSpec& spec, std::vector<CaseWarning>* warnings = nullptr,
                                 const MemoryNeed* need = nullptr);

/// What build_particles holds per lattice node at its peak (bytes), counted
/// from its containers (glibc's malloc assumed): the lattice's hash nodes
/// while drawing, with a command's temporaries (a flood fill's region and
/// visited set, or the node set of points, lines and faces), then the sorted
/// entries and the particles (with normals, their search's vectors).
MemoryNeed builder_memory(const CaseSpec& spec);

}  // namespace damsph
