<?xml version="1.0" encoding="UTF-8" ?>
<!--
  turin-breach: the thesis' laboratory breach at its physical width (a slot
  0.03 m wide through the reservoir's downstream wall, closed by a gate that
  lifts 0.42 m in 0.095 s; 0.40 m of water), drawn for mDBC walls, for the
  convergence in dp of the volume the breach passes by t = 0.5 s
  (scripts/turin-breach-convergence.sh; docs/validation.md section 9).
  The symmetric half y >= 0 (Symmetry 1) of cases/turin-flat-reduced.xml,
  redrawn:
  - Every wall three layers thick (2h = 3.46 dp), with its true surface
    recorded for the normals (<normals>, docs/case-format.md), the surface
    dp/2 beyond the outermost wall particles. The lattice puts the nodes at
    half-integer multiples of dp, so that the surfaces are at whole dp and
    every length below is rounded to whole dp (round(L / dp) dp).
  - The breach: a slot of half-width B = round(0.015 / dp) dp through a
    plate 4 dp thick (x = 0 .. 4 dp; four layers, so that no particle is
    equally far from its two faces). The laboratory's slot is cut in a
    stainless-steel panel a few mm thick, a sharp-edged slot; a 4-dp plate
    with a straight slot would be a short channel 2, 1 and 0.7 slot widths
    long at these dp (6, 3, 2 cm), the range in which a jet goes from
    springing clear of the walls (a thin-plate orifice, Cd about 0.6) to
    reattaching (a short tube, about 0.8): a different discharge
    coefficient at each dp. So the slot has the edge of a standard
    thin-plate orifice: straight for dp/2 behind the upstream face, then
    widening at 45 degrees downstream (the bevel follows the lattice's
    diagonal, dp/(2 sqrt 2) from the particles on either side). The jet
    leaves the sharp upstream edge as from a thin plate at every dp.
    dp = 0.015, 0.0075 and 0.005 m divide 0.015 exactly: 2, 4 and 6
    particles across the 3 cm with the mirror image.
  - The gate (mk 1): a plate 3 dp thick on the downstream face of the
    breach plate (x = 4 dp .. 7 dp), over the bevel's mouth, lifting at
    4.421 m/s for 0.095 s (0.42 m) as in the thesis' cases. The water in
    the bevelled slot behind it is part of the initial water.
  - The reservoir, 1.5 x 0.75 m (half), water depth round(0.40 / dp) dp
    (0.405, 0.3975, 0.400 m at the three dp: the discharge goes as
    H^1.5, so +1.9 %, -0.9 %, 0 at equal Cd); walls 0.45 m. The reduced
    reservoir of turin-flat-reduced (a pit before the breach, a false floor
    behind it under a thin layer of water that keeps the free surface's
    area) with a single slope over the whole width: the pit is 0.40 m long
    (x = -0.40 .. 0) across the whole half-width 0.75 m (turin-flat-reduced:
    0.35 m, with a second slope towards the side wall), the slope runs
    0.35 m up to the platform under a layer max(0.10 m, 4 dp) thick. By
    t = 0.5 s 3-5 L (half) have left, the level falls 3-4 mm (1 %), and
    a long wave from the breach has run about 1 m (sqrt(g H) = 2 m/s): the
    water behind the slope only keeps the level. The false floor (mk 3) is
    a shell 5 dp thick vertically (3.8 dp normal to the slope), hollow
    below.
  - The plain: 1.5 x 1.0 m (half) beyond the gate, a floor without walls;
    by 0.5 s the flood covers less than 1 m (water leaving its edges falls
    out of the domain and is excluded: the volume the breach passed is the
    reservoir's loss, the fluid at x < 0, not the plain's water).
  Walls: mDBC (Boundary 2) with the flood walls of docs/user-guide.md
  ("Choosing the walls"): SlipMode 1, ViscoBoundFactor 0 and the bed
  friction of the PVC plain (BedFrictionManning 0.0093). The thesis' method
  otherwise: symplectic, Wendland, h = sqrt(3) dp, artificial viscosity 0.1,
  coefsound 20, CFL 0.2; with Fourtakas density diffusion 0.1 (the
  validation cases' mDBC runs; the thesis used none with DBC).
  Particles (damsph build): dp 0.015 m 153,940 (73,770 fluid); 0.0075 m
  882,192 (566,742); 0.005 m 2,643,390 (1,936,440).
-->
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
      <rhop0 value="1000" units_comment="kg/m^3" />
      <hswl value="0" auto="true" units_comment="m" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="0" auto="true" />
      <coefh value="1.0" comment="h = coefh sqrt(3) dp" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="10" />
    <geometry>
      <predefinition>
        <newvar D="0.0075" comment="dp (m): 0.015, 0.0075, 0.005 divide the half-breach 0.015 m" />
      </predefinition>
      <definition dp="#D" units_comment="metres (m)">
        <pointmin x="#-(round(1.5 / Dp) + 3.5) * Dp" y="#Dp / 2" z="#-3.5 * Dp" />
        <pointmax x="#(round(1.5 / Dp) + 12) * Dp" y="#(round(1.0 / Dp) + 4) * Dp"
                  z="#(round(0.45 / Dp) + 4) * Dp" />
      </definition>
      <commands>
        <!-- The walls' true surfaces for the mDBC normals (shapes only). -->
        <list name="GeometryForNormals">
          <setactive drawpoints="0" drawshapes="1" />
          <setshapemode>actual | bound</setshapemode>
          <!-- the reservoir's back and side walls, water inside -->
          <setnormalinvert invert="true" />
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>left | back</boxfill>
            <point x="#-LR" y="0" z="0" />
            <size x="#LR" y="#WR" z="#HT" />
          </drawbox>
          <setnormalinvert invert="false" />
          <!-- the floor under the reservoir, the breach and the plain -->
          <drawbox>
            <boxfill>top</boxfill>
            <point x="#-LR - 3 * Dp" y="0" z="#-3 * Dp" />
            <size x="#LR + 3 * Dp + T + 3 * Dp + XP" y="#YP" z="#3 * Dp" />
          </drawbox>
          <!-- the breach plate: the lip, the bevel, the downstream face and the
               upstream face beside the reservoir (faces 3, 4, 5, 8) -->
          <drawprism mask="1 | 2 | 6 | 7">
            <point x="0" y="#B" z="0" />
            <point x="#Dp / 2" y="#B" z="0" />
            <point x="#T" y="#B + T - Dp / 2" z="0" />
            <point x="#T" y="#WR + 3 * Dp" z="0" />
            <point x="0" y="#WR + 3 * Dp" z="0" />
            <point x="0" y="#WR" z="0" />
            <point x="0" y="#B" z="#HT" />
            <point x="#Dp / 2" y="#B" z="#HT" />
            <point x="#T" y="#B + T - Dp / 2" z="#HT" />
            <point x="#T" y="#WR + 3 * Dp" z="#HT" />
            <point x="0" y="#WR + 3 * Dp" z="#HT" />
            <point x="0" y="#WR" z="#HT" />
          </drawprism>
          <!-- the false floor's slope and platform (faces 3, 4) -->
          <setmkbound mk="3" />
          <drawprism mask="1 | 2 | 5 | 6">
            <point x="#-PitX" y="0" z="0" />
            <point x="#-PitX - Run" y="0" z="#Zf" />
            <point x="#-LR" y="0" z="#Zf" />
            <point x="#-LR" y="0" z="0" />
            <point x="#-PitX" y="#WR" z="0" />
            <point x="#-PitX - Run" y="#WR" z="#Zf" />
            <point x="#-LR" y="#WR" z="#Zf" />
            <point x="#-LR" y="#WR" z="0" />
          </drawprism>
          <!-- the gate's upstream face -->
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>left</boxfill>
            <point x="#T" y="0" z="0" />
            <size x="#3 * Dp" y="#B + T + 2 * Dp" z="#HT" />
          </drawbox>
          <shapeout file="hdp" />
          <resetdraw />
        </list>
        <mainlist>
          <newvar LR="round(1.5 / Dp) * Dp" WR="round(0.75 / Dp) * Dp" comment="reservoir (half), m" />
          <newvar HW="round(0.40 / Dp) * Dp" HT="round(0.45 / Dp) * Dp" comment="water depth, walls' height (m)" />
          <newvar B="max(1, round(0.015 / Dp)) * Dp" T="4 * Dp" comment="half-breach, breach plate thickness (m)" />
          <newvar XP="round(1.5 / Dp) * Dp" YP="round(1.0 / Dp) * Dp" comment="plain beyond the gate (half), m" />
          <newvar PitX="round(0.40 / Dp) * Dp" Run="round(0.35 / Dp) * Dp" comment="pit, slope's run (m)" />
          <newvar Zf="#HW - round(max(0.10, 4 * Dp) / Dp) * Dp" Shell="#5 * Dp" comment="platform (m), shell" />
          <newvar RunIn="#Run * Shell / Zf" comment="where the shell's underside meets z = 0" />
          <runlist name="GeometryForNormals" />
          <setdrawmode mode="full" />
          <!-- the water: the reservoir and the bevelled slot behind the gate -->
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#-LR + Dp / 2" y="#Dp / 2" z="#Dp / 2" />
            <endpoint x="#-Dp / 2" y="#WR - Dp / 2" z="#HW - Dp / 2" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#Dp / 2" y="#Dp / 2" z="#Dp / 2" />
            <endpoint x="#T - Dp / 2" y="#B + T - Dp" z="#HW - Dp / 2" />
          </drawbox>
          <!-- the false floor (mk 3) over the water, then hollowed Shell lower;
               prisms in solid mode: the nodes inside them, none beside a
               slanted face (full mode would add each face's nearest nodes) -->
          <setdrawmode mode="solid" />
          <setmkbound mk="3" />
          <drawprism>
            <point x="#-PitX" y="0" z="0" />
            <point x="#-PitX - Run" y="0" z="#Zf" />
            <point x="#-LR" y="0" z="#Zf" />
            <point x="#-LR" y="0" z="0" />
            <point x="#-PitX" y="#WR" z="0" />
            <point x="#-PitX - Run" y="#WR" z="#Zf" />
            <point x="#-LR" y="#WR" z="#Zf" />
            <point x="#-LR" y="#WR" z="0" />
          </drawprism>
          <setmkvoid />
          <drawprism>
            <point x="#-PitX - RunIn" y="0" z="0" />
            <point x="#-PitX - Run" y="0" z="#Zf - Shell" />
            <point x="#-LR" y="0" z="#Zf - Shell" />
            <point x="#-LR" y="0" z="0" />
            <point x="#-PitX - RunIn" y="#WR" z="0" />
            <point x="#-PitX - Run" y="#WR" z="#Zf - Shell" />
            <point x="#-LR" y="#WR" z="#Zf - Shell" />
            <point x="#-LR" y="#WR" z="0" />
          </drawprism>
          <!-- the fixed walls (mk 0): floor, back wall, side wall, breach plate -->
          <setdrawmode mode="full" />
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#-LR - 2.5 * Dp" y="#Dp / 2" z="#-2.5 * Dp" />
            <endpoint x="#T + 3 * Dp + XP - Dp / 2" y="#YP - Dp / 2" z="#-Dp / 2" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#-LR - 2.5 * Dp" y="#Dp / 2" z="#Dp / 2" />
            <endpoint x="#-LR - Dp / 2" y="#WR + 2.5 * Dp" z="#HT - Dp / 2" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#-LR + Dp / 2" y="#WR + Dp / 2" z="#Dp / 2" />
            <endpoint x="#-Dp / 2" y="#WR + 2.5 * Dp" z="#HT - Dp / 2" />
          </drawbox>
          <setdrawmode mode="solid" />
          <drawprism>
            <point x="0" y="#B" z="0" />
            <point x="#Dp / 2" y="#B" z="0" />
            <point x="#T" y="#B + T - Dp / 2" z="0" />
            <point x="#T" y="#WR + 3 * Dp" z="0" />
            <point x="0" y="#WR + 3 * Dp" z="0" />
            <point x="0" y="#B" z="#HT" />
            <point x="#Dp / 2" y="#B" z="#HT" />
            <point x="#T" y="#B + T - Dp / 2" z="#HT" />
            <point x="#T" y="#WR + 3 * Dp" z="#HT" />
            <point x="0" y="#WR + 3 * Dp" z="#HT" />
          </drawprism>
          <setdrawmode mode="full" />
          <!-- the gate (mk 1) over the bevel's mouth -->
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#T + Dp / 2" y="#Dp / 2" z="#Dp / 2" />
            <endpoint x="#T + 2.5 * Dp" y="#B + T + 1.5 * Dp" z="#HT - Dp / 2" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
    <motion>
      <objreal ref="1">
        <begin mov="1" start="0" />
        <mvrect id="1" duration="0.095">
          <vel x="0" y="0" z="4.421" units_comment="m/s: 0.42 m in 0.095 s" />
        </mvrect>
      </objreal>
    </motion>
    <normals active="true">
      <norgeometry>
        <geometryfile file="[CaseName]_hdp_Actual.vtk" />
        <distanceh v="2" />
        <maxsizeh v="0" />
      </norgeometry>
    </normals>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" comment="symplectic (the thesis)" />
      <parameter key="Kernel" value="2" comment="Wendland (the thesis)" />
      <parameter key="ViscoTreatment" value="1" comment="artificial" />
      <parameter key="Visco" value="0.1" comment="alpha (the thesis)" />
      <parameter key="ViscoBoundFactor" value="0" comment="the flood walls: no wall shear from the viscosity" />
      <parameter key="Boundary" value="2" comment="mDBC" />
      <parameter key="SlipMode" value="1" />
      <parameter key="BedFrictionManning" value="0.0093" comment="the PVC plain (thesis)" />
      <parameter key="DensityDT" value="2" comment="Fourtakas" />
      <parameter key="DensityDTValue" value="0.1" />
      <parameter key="CFLnumber" value="0.2" />
      <parameter key="TimeMax" value="0.5" units_comment="s" />
      <parameter key="TimeOut" value="0.025" units_comment="s" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <parameter key="Symmetry" value="1" comment="plane y = 0, the breach axis" />
    </parameters>
    <simulationdomain>
      <posmin x="default" y="default" z="default" />
      <posmax x="default" y="default" z="default + 50%" />
    </simulationdomain>
  </execution>
</case>
