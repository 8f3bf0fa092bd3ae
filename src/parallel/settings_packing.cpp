#include "parallel/settings_packing.hpp"

namespace damsph {

// Every field, once, for both directions. A field added to one of these
// structs must be added here too: the sizes below stop the build until it
// is (x86-64, GCC and Clang; elsewhere the test ParallelSettings.RoundTrip
// still compares the resolved settings of the shipped cases).
#if defined(__x86_64__) && defined(__LP64__)
static_assert(sizeof(SolverSettings) == 368, "a SolverSettings field is missing from settings_packing.cpp");
static_assert(sizeof(MotionSpec) == 56, "a MotionSpec field is missing from settings_packing.cpp");
static_assert(sizeof(MotionSegment) == 376, "a MotionSegment field is missing from settings_packing.cpp");
static_assert(sizeof(GaugeSpec) == 160, "a GaugeSpec field is missing from settings_packing.cpp");
#endif

namespace {

template <class A, class S>
void settings_fields(A& a, S& s) {
  a(s.dimension), a(s.plane_y), a(s.dp), a(s.h), a(s.gravity), a(s.rho0), a(s.gamma);
  a(s.speed_of_sound), a(s.hswl), a(s.kernel), a(s.cell_reach), a(s.pair_precision);
  a(s.viscosity), a(s.visco), a(s.visco_bound_factor), a(s.density_diffusion);
  a(s.density_diffusion_value), a(s.cfl), a(s.step_algorithm), a(s.verlet_steps);
  a(s.time_max), a(s.time_out), a(s.dt_ini), a(s.dt_min), a(s.coef_dt_min);
  a(s.rho_out_min), a(s.rho_out_max), a(s.parts_out_max), a(s.domain_min), a(s.domain_max);
  a(s.symmetry), a(s.boundary), a(s.slip_mode), a(s.mdbc_threshold), a(s.shifting);
  a(s.shift_coef), a(s.shift_tfs), a(s.bed_manning), a(s.motions), a(s.gauges);
}

template <class A, class M>
void motion_fields(A& a, M& m) {
  a(m.mkbound), a(m.mk), a(m.start), a(m.finish), a(m.first_segment), a(m.segments);
}

template <class A, class M>
void segment_fields(A& a, M& m) {
  a(m.type), a(m.id), a(m.next), a(m.duration), a(m.velocity), a(m.acceleration);
  a(m.angular_velocity), a(m.angular_acceleration), a(m.velocity_from_previous);
  a(m.axis_p1), a(m.axis_p2), a(m.reference), a(m.frequency), a(m.amplitude), a(m.phase);
  a(m.phase_from_previous), a(m.table_file), a(m.table_time), a(m.table_values);
}

template <class A, class G>
void gauge_fields(A& a, G& g) {
  a(g.type), a(g.name), a(g.compute_dt), a(g.output_dt), a(g.start), a(g.end), a(g.point);
  a(g.point2), a(g.point_dp), a(g.mass_limit), a(g.height), a(g.dist_limit), a(g.dist_limit_h);
}

}  // namespace

void visit_fields(ByteWriter& out, const SolverSettings& s) { settings_fields(out, s); }
void visit_fields(ByteReader& in, SolverSettings& s) { settings_fields(in, s); }
void visit_fields(ByteWriter& out, const MotionSpec& m) { motion_fields(out, m); }
void visit_fields(ByteReader& in, MotionSpec& m) { motion_fields(in, m); }
void visit_fields(ByteWriter& out, const MotionSegment& m) { segment_fields(out, m); }
void visit_fields(ByteReader& in, MotionSegment& m) { segment_fields(in, m); }
void visit_fields(ByteWriter& out, const GaugeSpec& g) { gauge_fields(out, g); }
void visit_fields(ByteReader& in, GaugeSpec& g) { gauge_fields(in, g); }

SolverSettings broadcast_settings(const MpiContext& mpi, const SolverSettings& settings) {
  if (!mpi.active()) return settings;
  ByteWriter out;
  if (mpi.rank() == 0) out(settings);
  mpi.broadcast(out.bytes());
  SolverSettings received;
  ByteReader in(out.bytes());
  in(received);
  return received;
}

}  // namespace damsph
