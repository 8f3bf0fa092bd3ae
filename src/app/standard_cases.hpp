// Cases built into the program (DualSPHysics-dialect XML text): the
// benchmark dam break of `damsph bench`. (The demo's default case is the file
// cases/turin-flat-coarse.xml.)
#pragma once

#include <string>

namespace damsph {

/// The 3D dam break with a building of DualSPHysics' example
/// (CaseDambreak): open-top tank 1.6 x 0.67 x 0.4 m, water column
/// 0.4 x 0.67 x 0.3 m at x = 0, building 0.12 x 0.12 x 0.45 m at
/// (0.9, 0.24), lattice anchored at (-0.05, -0.05, -0.05).
/// scheme: "verlet-cubic" (Verlet, cubic spline, Fourtakas 0.1) or
/// "symplectic-wendland".
/// copies_x x copies_y: that many tanks side by side in x and y, 0.2 m or
/// 8 dp apart, whichever is more (pitches rounded up to whole multiples of
/// dp when dp > 0, so that
/// every copy holds the same particles): the same work per particle at any
/// size, for weak scaling (`damsph bench --copies`).
std::string benchmark_case_xml(const std::string& scheme, int copies_x = 1, int copies_y = 1,
                               double dp = 0);

}  // namespace damsph
