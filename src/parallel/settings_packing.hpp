// The solver settings as bytes, for a parallel run: rank 0 reads and
// resolves the case, the other ranks get its SolverSettings (docs/parallel.md,
// "The case is read once"). Used as ByteWriter w; w(settings) and
// ByteReader r(bytes); r(settings).
#pragma once

#include "parallel/byte_stream.hpp"
#include "parallel/mpi_context.hpp"
#include "solver/settings.hpp"

namespace damsph {

void visit_fields(ByteWriter& out, const SolverSettings& s);
void visit_fields(ByteReader& in, SolverSettings& s);
void visit_fields(ByteWriter& out, const MotionSpec& m);
void visit_fields(ByteReader& in, MotionSpec& m);
void visit_fields(ByteWriter& out, const MotionSegment& m);
void visit_fields(ByteReader& in, MotionSegment& m);
void visit_fields(ByteWriter& out, const GaugeSpec& g);
void visit_fields(ByteReader& in, GaugeSpec& g);

/// Rank 0's settings on every rank (collective; `settings` itself without MPI).
SolverSettings broadcast_settings(const MpiContext& mpi, const SolverSettings& settings);

}  // namespace damsph
