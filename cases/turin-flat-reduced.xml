<?xml version="1.0" encoding="UTF-8" ?>
<!--
  turin-flat-reduced: cases/turin-flat-half.xml (the thesis' laboratory dam
  break as its symmetric half y >= 0, Symmetry 1) with a reduced reservoir,
  the thesis' second efficiency step: the water far from the breach, which
  only keeps the level up, is replaced by a false floor.
  - A full-depth pit in front of the breach: x in [-PitX, 0], y in [0, PitY]
    (0.40 x 0.35 m, i.e. 0.40 x 0.70 m with the mirror image), 0.40 m deep.
  - A double slope around it: the floor rises towards the back (x) and
    towards the side wall (y), over a horizontal run Run = 0.35 m each, to a
    platform at z = Zf = 0.40 - Layer; where the two slopes meet the floor is
    the higher of the two planes.
  - A thin layer at the back: Layer = max(0.10 m, 4 dp) of water over the
    platform, so the free surface keeps the whole reservoir's area (2.25 m2
    with the mirror image) and the level falls as in the full reservoir: over
    the first 2 s (about 26 L out) it drops about 1 cm; at 4 s, 2 cm. The
    layer is never thinner than 4 particles.
  - The false floor is a shell of boundary particles (mkbound 3, mk 14), Shell = 3 dp
    thick vertically (2.1 dp normal to a 45 deg slope) with the space under it
    left empty, so the particles saved are not spent on walls.
  The breach, gate, plain, gauges and parameters are those of
  turin-flat-half. About 46 % of its fluid particles (see docs/cases.md); the
  discharge through the breach equals the full reservoir's within 5 % over
  the first 2 s (docs/validation.md, section 8). Edit PitX, PitY,
  Run and Layer in <mainlist> (keep PitX + Run < 1.5 and PitY + Run < 0.75).
  Walls: DBC (Boundary 1, the thesis' DualSPHysics runs and the default). The
  case has no <normals> and its walls are one layer thick, as the thesis drew
  them; mDBC (Boundary 2, docs/theory.md) needs the walls' surfaces recorded
  for normals and walls about 2h thick, so switching it on means redrawing
  the walls: validation/cases/turin-breach.xml is this case so redrawn (3-layer
  walls, the slot's sharp bevelled edge in a 4-dp plate, a wider pit and a
  shorter plain, for the breach's first 0.5 s; docs/validation.md section 9). With DBC the thin sheet on the
  plain floats about 2.7 dp above the bed and a breach a few particles wide
  passes less water than the physical one (docs/validation.md).
  Redrawn for mDBC, run it with SlipMode 1, ViscoBoundFactor 0 and
  BedFrictionManning 0.0093 (the PVC plain): no-slip walls with this case's
  Visco 0.1 would shear the thin sheet on the plain far too much
  (docs/user-guide.md, "Choosing the walls").
-->
<case>
  <casedef>
    <constantsdef>
      <lattice bound="1" fluid="1" />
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
        <!-- Half the breach's width (m): 0.015, the physical 3 cm. DBC walls
             let no water through a slot of one or two lattice nodes (at dp
             0.02 nothing passed the gate in 0.1 s), so on coarse lattices
             widen it to four fluid rows with the mirror image (0.045 at dp
             0.025); the thesis calibrated the gate width per dp likewise. -->
        <newvar BreachHalf="0.015" />
      </predefinition>
      <definition dp="0.005" units_comment="metres (m)">
        <pointmin x="-1.6" y="#Dp / 2" z="-0.1" />
        <pointmax x="3.1" y="2.1" z="1.0" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
          <!-- water in the reservoir -->
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-1.5" y="0" z="0" />
            <size x="1.5" y="0.75" z="0.4" />
          </drawbox>
          <!-- the reduced reservoir's false floor (mk 3), drawn over the water -->
          <newvar PitX="0.40" PitY="0.35" Run="0.35" comment="m" />
          <newvar Layer="#max(0.10, 4 * Dp)" />
          <newvar Zf="#0.40 - Layer" Shell="#3 * Dp" />
          <newvar RunIn="#Run * Shell / Zf" comment="where the shell's underside meets z = 0" />
          <setmkbound mk="3" />
          <setdrawmode mode="solid" />
          <!-- under the slope towards the back and the platform (the whole width) -->
          <drawprism>
            <point x="#-PitX" y="0" z="0" />
            <point x="#-PitX - Run" y="0" z="#Zf" />
            <point x="-1.5" y="0" z="#Zf" />
            <point x="-1.5" y="0" z="0" />
            <point x="#-PitX" y="0.75" z="0" />
            <point x="#-PitX - Run" y="0.75" z="#Zf" />
            <point x="-1.5" y="0.75" z="#Zf" />
            <point x="-1.5" y="0.75" z="0" />
          </drawprism>
          <!-- under the slope towards the side wall (the whole length) -->
          <drawprism>
            <point x="0" y="#PitY" z="0" />
            <point x="0" y="#PitY + Run" z="#Zf" />
            <point x="0" y="0.75" z="#Zf" />
            <point x="0" y="0.75" z="0" />
            <point x="-1.5" y="#PitY" z="0" />
            <point x="-1.5" y="#PitY + Run" z="#Zf" />
            <point x="-1.5" y="0.75" z="#Zf" />
            <point x="-1.5" y="0.75" z="0" />
          </drawprism>
          <!-- hollow it: the same solids Shell lower, emptied -->
          <setmkvoid />
          <drawprism>
            <point x="#-PitX - RunIn" y="0" z="0" />
            <point x="#-PitX - Run" y="0" z="#Zf - Shell" />
            <point x="-1.5" y="0" z="#Zf - Shell" />
            <point x="-1.5" y="0" z="0" />
            <point x="#-PitX - RunIn" y="0.75" z="0" />
            <point x="#-PitX - Run" y="0.75" z="#Zf - Shell" />
            <point x="-1.5" y="0.75" z="#Zf - Shell" />
            <point x="-1.5" y="0.75" z="0" />
          </drawprism>
          <drawprism>
            <point x="0" y="#PitY + RunIn" z="0" />
            <point x="0" y="#PitY + Run" z="#Zf - Shell" />
            <point x="0" y="0.75" z="#Zf - Shell" />
            <point x="0" y="0.75" z="0" />
            <point x="-1.5" y="#PitY + RunIn" z="0" />
            <point x="-1.5" y="#PitY + Run" z="#Zf - Shell" />
            <point x="-1.5" y="0.75" z="#Zf - Shell" />
            <point x="-1.5" y="0.75" z="0" />
          </drawprism>
          <setdrawmode mode="full" />
          <!-- reservoir: floor and three walls 0.42 m high (none on the symmetry plane) -->
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>bottom | left | right | back</boxfill>
            <point x="-1.5" y="0" z="0" />
            <size x="1.5" y="0.75" z="0.42" />
          </drawbox>
          <!-- the breach's half: a slot through the downstream wall from the plane -->
          <setmkvoid />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-0.001" y="0" z="0" />
            <endpoint x="0.001" y="#BreachHalf - Dp / 2" z="0.5" />
          </drawbox>
          <!-- the gate that closes it -->
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-0.001" y="0" z="0" />
            <endpoint x="0.001" y="#BreachHalf - Dp / 2" z="0.42" />
          </drawbox>
          <!-- downstream plain, 3 x 2 m (drawn last: it also closes the floor under the gate) -->
          <setmkbound mk="2" />
          <drawbox>
            <boxfill>bottom</boxfill>
            <point x="0" y="0" z="0" />
            <size x="3" y="2" z="0" />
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
  </casedef>
  <execution>
    <special>
      <gauges>
        <default>
          <savevtkpart value="false" />
          <computedt value="0.0125" units_comment="s: the ultrasonic gauges sampled at 80 Hz" />
          <outputdt value="0.0125" units_comment="s: a row per sample (default: TimeOut)" />
          <output value="true" />
        </default>
        <!-- The 12 reservoir gauges of the thesis' Table 6.1 (origin in the middle of
             the gate, x downstream): water level on a vertical line from the
        <!-- The reservoir gauges of the thesis' Table 6.1 on this half (y >= 0;
             G2, G6, G17 and G20 lie on the symmetry plane). -->
        <swl name="G1">
          <point0 x="-0.282" y="0.55" z="0" />
          <point2 x="-0.282" y="0.55" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="G2">
          <point0 x="-0.282" y="0" z="0" />
          <point2 x="-0.282" y="0" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="G5">
          <point0 x="-0.594" y="0.55" z="0" />
          <point2 x="-0.594" y="0.55" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="G6">
          <point0 x="-0.594" y="0" z="0" />
          <point2 x="-0.594" y="0" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="G16">
          <point0 x="-0.906" y="0.55" z="0" />
          <point2 x="-0.906" y="0.55" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="G17">
          <point0 x="-0.906" y="0" z="0" />
          <point2 x="-0.906" y="0" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="G19">
          <point0 x="-1.218" y="0.55" z="0" />
          <point2 x="-1.218" y="0.55" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="G20">
          <point0 x="-1.218" y="0" z="0" />
          <point2 x="-1.218" y="0" z="0.5" />
          <pointdp coefdp="0.5" />
        </swl>
      </gauges>
    </special>
    <parameters>
      <parameter key="StepAlgorithm" value="2" comment="1 Verlet, 2 symplectic (the thesis)" />
      <parameter key="VerletSteps" value="40" />
      <parameter key="Kernel" value="2" comment="1 cubic spline, 2 Wendland (the thesis)" />
      <parameter key="ViscoTreatment" value="1" comment="1 artificial" />
      <parameter key="Visco" value="0.1" comment="alpha (the thesis)" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="0" comment="no density diffusion (the thesis)" />
      <parameter key="CFLnumber" value="0.2" />
      <parameter key="TimeMax" value="4" units_comment="s (the 10x10 experiments lasted 4 s)" />
      <parameter key="TimeOut" value="0.02416" units_comment="s: one camera frame at 41.388 Hz" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <parameter key="PartsOutMax" value="1" />
      <parameter key="Symmetry" value="1" comment="plane y = 0, the breach axis" />
    </parameters>
    <simulationdomain>
      <posmin x="default" y="default" z="default" />
      <posmax x="default" y="default" z="default + 50%" />
    </simulationdomain>
  </execution>
</case>
