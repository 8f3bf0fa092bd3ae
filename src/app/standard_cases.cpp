#include "app/standard_cases.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace damsph {

namespace {

/// The pitch of the copies along one axis: the tank's length and a gap of
/// 0.2 m or 8 dp, whichever is more (beyond the support 2h = 3.5 dp, so no
/// pair joins two copies), rounded up to whole multiples of dp so that
/// every copy lies on the lattice as the first does.
double copy_pitch(double length, double dp) {
  const double pitch = length + std::max(0.2, 8 * dp);
  return dp > 0 ? std::ceil(pitch / dp - 1e-9) * dp : pitch;
}

/// The four boxes of one tank (water, walls, the building's hole and
/// walls) moved by (ox, oy).
std::string tank_commands(double ox, double oy) {
  const auto p = [&](double x, double y, double z) {
    return fmt::format(R"(<point x="{:.9g}" y="{:.9g}" z="{:.9g}" />)", x + ox, y + oy, z);
  };
  return fmt::format(R"(          <setmkfluid mk="0" />
          <drawbox><boxfill>solid</boxfill>{}<size x="0.4" y="0.67" z="0.3" /></drawbox>
          <setmkbound mk="0" />
          <drawbox><boxfill>bottom | left | right | front | back</boxfill>{}<size x="1.6" y="0.67" z="0.4" /></drawbox>
          <setmkvoid />
          <drawbox><boxfill>solid</boxfill>{}<size x="0.12" y="0.12" z="0.45" /></drawbox>
          <setmkbound mk="1" />
          <drawbox><boxfill>top | left | right | front | back</boxfill>{}<size x="0.12" y="0.12" z="0.45" /></drawbox>
)",
                     p(0, 0, 0), p(0, 0, 0), p(0.9, 0.24, 0), p(0.9, 0.24, 0));
}

}  // namespace

std::string benchmark_case_xml(const std::string& scheme, int copies_x, int copies_y, double dp) {
  if (copies_x < 1 || copies_y < 1) throw std::invalid_argument("benchmark_case_xml: copies must be at least 1 x 1");
  const bool verlet = scheme == "verlet-cubic";
  const double px = copy_pitch(1.6, dp), py = copy_pitch(0.67, dp);
  std::string tanks;
  for (int j = 0; j < copies_y; ++j)
    for (int i = 0; i < copies_x; ++i) tanks += tank_commands(i * px, j * py);
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8" ?>
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81" />
      <rhop0 value="1000" />
      <hswl value="0" auto="true" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="0" auto="true" />
      <coefh value="1.0" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="10" />
    <geometry>
      <definition dp="0.0085">
        <pointmin x="-0.05" y="-0.05" z="-0.05" />
        <pointmax x="{:.9g}" y="{:.9g}" z="1" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
{}        </mainlist>
      </commands>
    </geometry>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="{}" />
      <parameter key="VerletSteps" value="40" />
      <parameter key="Kernel" value="{}" />
      <parameter key="ViscoTreatment" value="1" />
      <parameter key="Visco" value="0.1" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="2" />
      <parameter key="DensityDTValue" value="0.1" />
      <parameter key="CoefDtMin" value="0.05" />
      <parameter key="TimeMax" value="0.02" />
      <parameter key="TimeOut" value="0.01" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <parameter key="PartsOutMax" value="1" />
    </parameters>
    <simulationdomain>
      <posmin x="default" y="default" z="default" />
      <posmax x="default" y="default" z="default + 100%" />
    </simulationdomain>
  </execution>
</case>
)",
                     2 + (copies_x - 1) * px, 1 + (copies_y - 1) * py, tanks, verlet ? 1 : 2, verlet ? 1 : 2);
}

}  // namespace damsph
