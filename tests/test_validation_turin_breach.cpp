// The Turin breach drawn for mDBC (validation/cases/turin-breach.xml, the
// convergence study of scripts/turin-breach-convergence.sh): at the study's
// coarsest dp, without running it, the particles give the physical 3 cm
// slot with its 45-degree bevel, every wall particle the water can reach has
// a ghost node on the water's side, and the case asks for the flood walls.
// And the study's analysis (scripts/breach_volumes.py) on runs of known
// volumes: the orifice estimate against a quadrature of its discharge, the
// observed order and extrapolation of three dp, the two finest dp's check.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "validation_support.hpp"

namespace damsph {
namespace {

using testing_support::fresh_directory;
using testing_support::load_case;
using testing_support::run_command;
using testing_support::source_path;
using testing_support::write_text;

constexpr double kDp = 0.015;  // the study's coarsest: the half-breach is one dp

TEST(ValidationTurinBreach, SlotBevelWaterAndFloodWalls) {
  const auto c = load_case(source_path("validation/cases/turin-breach.xml"), kDp);
  const InitialParticles& p = c.initial;
  const double dp = c.settings.dp, h = c.settings.h;
  ASSERT_NEAR(dp, kDp, 1e-15);
  const double b = 0.015, t = 4 * dp;  // half-breach, breach plate (x = 0 .. t)
  const double tol = 1e-9;  // lattice nodes are sums of dp multiples: exact to rounding, far below dp

  // Per column of the plate (x = (i + 1/2) dp), the slot's widest water and
  // the plate's lowest particle in y, at one height.
  std::map<int, double> water_top, plate_bottom;
  double water_z_max = -1;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point3& x = p.position[k];
    if (p.kind[k] == ParticleKind::Fluid) water_z_max = std::max(water_z_max, x[2]);
    if (std::fabs(x[2] - 10.5 * dp) > tol || x[0] < 0 || x[0] > t) continue;
    const int column = static_cast<int>(std::floor(x[0] / dp));
    if (p.kind[k] == ParticleKind::Fluid) {
      water_top[column] = std::max(water_top.count(column) ? water_top[column] : -1.0, x[1]);
    } else if (p.mk[k] == 11) {
      plate_bottom[column] = std::min(plate_bottom.count(column) ? plate_bottom[column] : 1e9, x[1]);
    }
  }
  // The upstream column: the opening is the physical half-width b (the
  // surface dp/2 beyond the water's and the plate's particles), 3 cm with
  // the mirror image; downstream it widens by dp per dp (45 degrees).
  ASSERT_EQ(plate_bottom.size(), 4u);
  EXPECT_NEAR(water_top[0] + dp / 2, b, tol);
  EXPECT_NEAR(plate_bottom[0] - dp / 2, b, tol);
  for (int i = 1; i < 4; ++i) {
    const double x = (i + 0.5) * dp;
    EXPECT_NEAR(plate_bottom[i], b + x, tol) << "column " << i;  // y - x = b: dp/(2 sqrt 2) from the bevel
    EXPECT_NEAR(water_top[i], b + x - dp, tol) << "column " << i;
  }
  // The water's depth: round(0.40 / dp) dp = 0.405 m at this dp.
  EXPECT_NEAR(water_z_max + dp / 2, std::round(0.40 / dp) * dp, tol);

  // Every wall particle within the kernel support 2h of the water has a
  // normal, and the wall's first layer (a water particle dp away) has its
  // ghost node (particle + normal) in the water: a water particle within dp
  // of it (the ghost lies dp/2 or more beyond the surface). Deeper layers'
  // ghosts may fall in another wall (the floor under the gate, in the gate;
  // the side wall where the false floor meets it), and the false floor's
  // deep shell may have none. A grid of cells of 2h.
  const double cell = 2 * h;
  using Key = std::array<long, 3>;
  const auto key = [&](const Point3& x) {
    return Key{static_cast<long>(std::floor(x[0] / cell)), static_cast<long>(std::floor(x[1] / cell)),
               static_cast<long>(std::floor(x[2] / cell))};
  };
  std::map<Key, std::vector<std::size_t>> fluid;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.kind[k] == ParticleKind::Fluid) fluid[key(p.position[k])].push_back(k);
  const auto nearest = [&](const std::map<Key, std::vector<std::size_t>>& grid, const Point3& x) {
    double best = 1e9;
    const Key k0 = key(x);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(Key{k0[0] + dx, k0[1] + dy, k0[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t j : it->second) {
            const Point3& y = p.position[j];
            best = std::min(best, std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                                            (x[2] - y[2]) * (x[2] - y[2])));
          }
        }
    return best;
  };
  int wetted = 0, wetted_without_normal = 0, first_layer = 0, dry_ghosts = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] == ParticleKind::Fluid) continue;
    const Point3& x = p.position[k];
    const double to_water = nearest(fluid, x);
    if (to_water >= 2 * h) continue;
    ++wetted;
    const Point3& n = p.normal[k];
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) {
      ++wetted_without_normal;
      continue;
    }
    if (to_water > dp * (1 + 1e-6)) continue;
    ++first_layer;
    // (a ghost beyond the symmetry plane y = 0 is in the mirror image's
    // water: its image is looked up)
    const Point3 ghost{x[0] + n[0], std::fabs(x[1] + n[1]), x[2] + n[2]};
    if (nearest(fluid, ghost) > dp * (1 + 1e-6)) ++dry_ghosts;
  }
  EXPECT_GT(first_layer, 5000);
  EXPECT_EQ(wetted_without_normal, 0) << "of " << wetted;
  EXPECT_EQ(dry_ghosts, 0) << "of " << first_layer;

  // The gate (moving, mk 12) lifts 0.42 m in 0.095 s; the flood walls.
  ASSERT_EQ(c.settings.motions.size(), 1u);
  EXPECT_TRUE(c.settings.symmetry);
  EXPECT_EQ(c.settings.boundary, 2);
  EXPECT_EQ(c.settings.slip_mode, 1);
  EXPECT_EQ(c.settings.visco_bound_factor, 0);
  EXPECT_NEAR(c.settings.bed_manning, 0.0093, 1e-15);
}


// A run folder as breach_volumes.py reads it (resolved.txt, the reservoir's
// flow file) whose reservoir loses `lost` particles by t = 0.5 s of a
// symmetric half at dp, water depth H = hswl + dp.
std::string synthetic_breach_run(const std::string& dir, double dp, double depth, long lost, int boundary) {
  namespace fs = std::filesystem;
  fs::create_directories(dir + "/flow");
  write_text(dir + "/resolved.txt", "# synthetic\ndimension = 3\ndp = " + std::to_string(dp) +
                                        "\nhswl = " + std::to_string(depth - dp) +
                                        "\nSymmetry = 1 (plane y = 0)\nBoundary = " + std::to_string(boundary) +
                                        (boundary == 2 ? " (mDBC)\nSlipMode = 1 (wall velocity)\n" : " (DBC)\n"));
  const long n0 = 2000000;
  write_text(dir + "/flow/flow_reservoir.csv", "time [s],particles [-]\n0," + std::to_string(n0) + "\n0.25," +
                                                    std::to_string(n0 - lost / 3) + "\n0.5," +
                                                    std::to_string(n0 - lost) + "\n");
  return dir;
}

// The first number after `label` in the script's output.
double number_after(const std::string& output, const std::string& label) {
  const auto at = output.find(label);
  if (at == std::string::npos) return NAN;
  std::smatch m;
  const std::string rest = output.substr(at + label.size());
  if (!std::regex_search(rest, m, std::regex(R"([-+]?[0-9]+(\.[0-9]+)?)"))) return NAN;
  return std::stod(m.str());
}

TEST(BreachVolumesScript, EstimateOrderAndExtrapolationOfKnownVolumes) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const std::string dir = fresh_directory("breach-volumes");
  // Volumes V(dp) = V0 + C dp^p, p = 1.3, V0 = 6 L, V(0.015) = 9.6 L (the
  // study's size), each rounded to whole particles of 2 dp^3 (both halves).
  const double v0 = 6e-3, order = 1.3, c = 3.6e-3 / std::pow(0.015, order), depth = 0.4;
  std::vector<std::string> runs;
  std::vector<double> volume;
  for (const double dp : {0.015, 0.0075, 0.005}) {
    const long lost = std::lround((v0 + c * std::pow(dp, order)) / (2 * dp * dp * dp));
    volume.push_back(static_cast<double>(lost) * 2 * dp * dp * dp);
    runs.push_back(synthetic_breach_run(dir + "/dp-" + std::to_string(dp), dp, depth, lost, 2));
  }
  std::string args;
  for (const auto& r : runs) args += " " + r;
  const auto r = run_command("/usr/bin/python3 " + source_path("scripts/breach_volumes.py") + args);
  if (r.output.find("No module named") != std::string::npos) GTEST_SKIP() << r.output;
  // The two finest differ by 8 %: over the 5 % bound, so it fails.
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAILS"), std::string::npos) << r.output;
  EXPECT_NEAR(number_after(r.output, "(0.0075, 0.005): "), (volume[2] - volume[1]) / volume[2] * 100, 0.006)
      << r.output;  // printed to 0.01 %

  // The estimate against Simpson's rule on Q(t) = Cd b sqrt(2g) (2/3)
  // (H^1.5 - (H - a)^1.5), a = min(w t, H): 2000 panels, the kink at
  // t = H / w on a panel's edge is not needed (the error, O(panel^1.5) at
  // the kink, is below 1e-6 L); the script prints it to 0.001 L.
  const double cd = 0.61, b = 0.03, g = 9.81, w = 4.421, tmax = 0.5;
  const auto q = [&](double t) {
    const double a = std::min(w * t, depth);
    return cd * b * std::sqrt(2 * g) * 2.0 / 3.0 * (std::pow(depth, 1.5) - std::pow(depth - a, 1.5));
  };
  const int panels = 2000;
  double simpson = q(0) + q(tmax);
  for (int i = 1; i < panels; ++i) simpson += (i % 2 ? 4 : 2) * q(tmax * i / panels);
  simpson *= tmax / panels / 3;
  const std::regex row(R"(mDBC slip 1 +0\.0050 +6\.0 +0\.4000 +([0-9.]+) +([0-9.]+))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, row)) << r.output;
  EXPECT_NEAR(std::stod(m[1].str()), volume[2] * 1e3, 5e-4);
  EXPECT_NEAR(std::stod(m[2].str()), simpson * 1e3, 6e-4);

  // Celik et al. (2008) recover the order and V0. Rounding each volume to a
  // whole particle moves it by up to dp^3 (1.25e-7 m3 at dp 0.005, 1/50,000
  // of it), which changes the differences e21 = V(0.0075) - V(0.005) and
  // e32 = V(0.015) - V(0.0075) by 0.09 % and 0.18 % at most; p = ln(e32 /
  // e21) / ln 1.5 + ..., so p moves by up to 0.0067, and V_ext = V1 + (V1 -
  // V2) / (1.5^p - 1) by up to 6e-6 m3 (0.1 % of V0).
  EXPECT_NE(r.output.find("monotone convergence"), std::string::npos) << r.output;
  EXPECT_NEAR(number_after(r.output, "observed order "), order, 0.007) << r.output;
  EXPECT_NEAR(number_after(r.output, "dp -> 0 "), v0 * 1e3, 6e-3 + 5e-4) << r.output;
  // GCI = 1.25 |V1 - V2| / V1 / (1.5^p - 1), the true volumes': 15.72 %,
  // which the roundings above move by under 0.1 %.
  const double gci = 1.25 * c * (std::pow(0.0075, order) - std::pow(0.005, order)) /
                     (v0 + c * std::pow(0.005, order)) / (std::pow(1.5, order) - 1) * 100;
  EXPECT_NEAR(number_after(r.output, "GCI of dp 0.005 "), gci, 0.1) << r.output;

  // Volumes that converge to within 5 %, and one that oscillates: the
  // check holds, and the convergence is called oscillatory.
  const std::string close = dir + "/close";
  std::string close_args;
  for (const auto& [dp, v] : std::vector<std::pair<double, double>>{{0.015, 7.3e-3}, {0.0075, 7.0e-3}, {0.005, 7.1e-3}})
    close_args += " " + synthetic_breach_run(close + "/dp-" + std::to_string(dp), dp, depth,
                                             std::lround(v / (2 * dp * dp * dp)), 1);
  const auto r2 = run_command("/usr/bin/python3 " + source_path("scripts/breach_volumes.py") + close_args);
  EXPECT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_NE(r2.output.find("DBC: the two finest"), std::string::npos) << r2.output;
  EXPECT_NE(r2.output.find("holds"), std::string::npos) << r2.output;
  EXPECT_NE(r2.output.find("oscillatory convergence"), std::string::npos) << r2.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace damsph
