<?xml version="1.0" encoding="UTF-8" ?>
<!--
  spheric-test2: SPHERIC benchmark Test 2, the 3D dam break with a box
  obstacle of Kleefsman et al. (2005, J. Comput. Phys. 206:363-393; MARIN
  experiment), with 3-layer walls and mDBC normals for `damsph validate`
  (validation/suite.xml, metric water-height). The geometry of
  cases/spheric-dambreak-3d.xml (which stays the one-layer DBC benchmark case):
  tank 3.22 x 1 x 1 m, water column x >= 1.992 m, 1.228 x 1 x 0.55 m, box
  obstacle 0.161 x 0.403 x 0.161 m at x = 0.6635, y = 0.2955 on the floor.
  Reference data: validation/data/kleefsman-2005_marin_water-heights.csv
  (measured water heights at four vertical gauge lines on y = 0.5 m, at
  x = 0.496 (H1), 0.992 (H2), 1.488 (H3) and 2.638 m (H4, in the reservoir)).

  Lattice and walls (user variables below): dp = W / N, W = 1 m (the tank's
  width), N = 25 (dp 0.04 m; N = 33 gives 0.0303 m). The nodes sit at
  half-integer multiples of dp (pointmin = -2.5 dp on each axis), so the
  walls' surfaces, dp/2 beyond their innermost particles, are at x = 0,
  y = 0, y = LY, z = 0 exactly and every length is a whole number of dp:
  LX, LY, LZ, the column, the depth and the box are the nominal sizes
  rounded to whole dp (round(size / dp) dp). At dp 0.04: depth 0.56 m
  (14 dp), column x 2.00 .. 3.24 m (31 dp; the tank is 3.24 m long), box
  x 0.68 .. 0.84, y 0.28 .. 0.68, z 0 .. 0.16 m, water volume 0.694 m3
  (nominal 0.675, +2.8 %); at dp 0.0303 (N = 33): depth 0.545 m (18 dp), column
  1.98 .. 3.21 m. The walls (tank floor, roof and sides, mk 0) are three
  layers thick (2h = 3.46 dp: every fluid particle near a wall has a full
  kernel support of wall or water, as mDBC needs); the box (mk 1) is solid
  (every node inside its surface). Solid boxes are drawn with
  <setdrawmode mode="full"/>: in GenCase's default mode a 3D solid box
  drops its outer node layer (docs/case-format.md, "How GenCase places the
  nodes"), which would leave the walls two layers thick and the water
  column one dp short on each side.
  Gauges: swl (water-surface elevation, docs/case-format.md "In-run
  gauges") up the four vertical lines from the floor surface z = 0, every
  0.01 s as the data: the water height is swl_z (a dry line reads 0).
  `damsph validate` evaluates the same gauges on its own runs.
  Method (as the 2D validation cases): symplectic, Wendland, h = sqrt(3) dp,
  artificial viscosity 0.02 (walls too), Fourtakas density diffusion 0.1,
  coefsound 20, CFL 0.2. DBC walls (Boundary 1) here; `damsph validate` runs
  the same particles with mDBC (no-slip, SlipMode 2) as well.
  TimeMax 2 s: the window the suite compares (validation/suite.xml); the
  data run to 7.39 s (a longer `damsph run`: its tmax option).
-->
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
      <coefh value="1.0" comment="h = coefh sqrt(3) dp in 3D" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="10" />
    <geometry>
      <predefinition>
        <newvar W="1.0" N="25" comment="tank width (m), particles over it" />
      </predefinition>
      <definition dp="#W / N" units_comment="metres (m)">
        <pointmin x="#-2.5 * Dp" y="#-2.5 * Dp" z="#-2.5 * Dp" />
        <pointmax x="#3.22 + 4 * Dp" y="#1.0 + 4 * Dp" z="#1.0 + 4 * Dp" />
      </definition>
      <commands>
        <!-- The walls' surfaces for the mDBC normals (docs/case-format.md
             "Normals"): dp/2 beyond the wall particles. The tank with the
             water inside it (inverted); the box with the water outside, its
             bottom face left out (it stands on the floor). -->
        <list name="GeometryForNormals">
          <setactive drawpoints="0" drawshapes="1" />
          <setshapemode>actual | bound</setshapemode>
          <setnormalinvert invert="true" />
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>all</boxfill>
            <point x="0" y="0" z="0" />
            <size x="#LX" y="#LY" z="#LZ" />
          </drawbox>
          <setnormalinvert invert="false" />
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>top | left | right | front | back</boxfill>
            <point x="#BX0" y="#BY0" z="0" />
            <size x="#BX1 - BX0" y="#BY1 - BY0" z="#BZ" />
          </drawbox>
          <shapeout file="hdp" />
          <resetdraw />
        </list>
        <mainlist>
          <newvar X0="round(1.992 / Dp) * Dp" comment="the column's front surface (m)" />
          <newvar LX="#X0 + round(1.228 / Dp) * Dp" LY="round(1.0 / Dp) * Dp" LZ="round(1.0 / Dp) * Dp"
                  D="round(0.55 / Dp) * Dp" comment="tank (m) and water depth (m)" />
          <newvar BX0="round(0.6635 / Dp) * Dp" BY0="round(0.2955 / Dp) * Dp" comment="box (m)" />
          <newvar BX1="#BX0 + round(0.161 / Dp) * Dp" BY1="#BY0 + round(0.403 / Dp) * Dp"
                  BZ="round(0.161 / Dp) * Dp" />
          <runlist name="GeometryForNormals" />
          <setdrawmode mode="full" />
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#-2.5 * Dp" y="#-2.5 * Dp" z="#-2.5 * Dp" />
            <endpoint x="#LX + 2.5 * Dp" y="#LY + 2.5 * Dp" z="#LZ + 2.5 * Dp" />
          </drawbox>
          <setmkvoid />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#0.5 * Dp" y="#0.5 * Dp" z="#0.5 * Dp" />
            <endpoint x="#LX - 0.5 * Dp" y="#LY - 0.5 * Dp" z="#LZ - 0.5 * Dp" />
          </drawbox>
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#X0 + 0.5 * Dp" y="#0.5 * Dp" z="#0.5 * Dp" />
            <endpoint x="#LX - 0.5 * Dp" y="#LY - 0.5 * Dp" z="#D - 0.5 * Dp" />
          </drawbox>
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#BX0 + 0.5 * Dp" y="#BY0 + 0.5 * Dp" z="#0.5 * Dp" />
            <endpoint x="#BX1 - 0.5 * Dp" y="#BY1 - 0.5 * Dp" z="#BZ - 0.5 * Dp" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
    <!-- Ghost nodes for mDBC (Boundary 2): `damsph validate` runs the case
         with DBC and with mDBC; `damsph run` uses the Boundary parameter. -->
    <normals active="true">
      <norgeometry>
        <geometryfile file="[CaseName]_hdp_Actual.vtk" />
        <distanceh v="2" />
        <maxsizeh v="0" />
      </norgeometry>
    </normals>
  </casedef>
  <execution>
    <special>
      <gauges>
        <default>
          <computedt value="0.01" units_comment="s" />
          <outputdt value="0.01" units_comment="s" />
          <output value="true" />
        </default>
        <swl name="H1">
          <point0 x="0.496" y="0.5" z="0" />
          <point2 x="0.496" y="0.5" z="0.9" />
          <pointdp coefdp="0.25" />
        </swl>
        <swl name="H2">
          <point0 x="0.992" y="0.5" z="0" />
          <point2 x="0.992" y="0.5" z="0.9" />
          <pointdp coefdp="0.25" />
        </swl>
        <swl name="H3">
          <point0 x="1.488" y="0.5" z="0" />
          <point2 x="1.488" y="0.5" z="0.9" />
          <pointdp coefdp="0.25" />
        </swl>
        <swl name="H4">
          <point0 x="2.638" y="0.5" z="0" />
          <point2 x="2.638" y="0.5" z="0.9" />
          <pointdp coefdp="0.25" />
        </swl>
      </gauges>
    </special>
    <parameters>
      <parameter key="StepAlgorithm" value="2" comment="symplectic" />
      <parameter key="Kernel" value="2" comment="Wendland" />
      <parameter key="ViscoTreatment" value="1" comment="artificial" />
      <parameter key="Visco" value="0.02" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="2" comment="Fourtakas" />
      <parameter key="DensityDTValue" value="0.1" />
      <parameter key="TimeMax" value="2.0" units_comment="s" />
      <parameter key="TimeOut" value="0.05" units_comment="s" />
    </parameters>
  </execution>
</case>
