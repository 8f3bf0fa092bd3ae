<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mpi-mdbc-paddle-2d: the parallel run test of mDBC walls on a turning body
  (ctest Mpi.Run.MdbcShiftBed2D, tests/mpi/parallel_run_test.sh, which adds
  the parameters Boundary 2, SlipMode 2, Shifting 3, ShiftTFS 1.5 and
  BedFrictionManning). validation/cases/martin-moyce-n2-1.xml at N = 20
  (dp 0.0028575 m: a 2D column of 20 x 20 particles collapsing into a dry
  channel 15 a long, walls 3 layers thick with their surfaces for the
  normals), with a paddle (mk 1, 3 x 8 particles, its surface recorded for
  the normals too) standing 2 dp off the floor and 2 dp beyond the column,
  turning back and forth about a point near its middle (20 degrees at 4 Hz):
  the water is within 2h of it from the start, and under mpirun (3 ranks)
  its particles are halo copies on ranks whose water sees them, which need
  their normals turned as their owners turn them. 1,579 particles; 0.12 s
  is 2,374 steps.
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
      <coefh value="1.0" comment="h = coefh sqrt(2) dp in 2D" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="10" />
    <geometry>
      <predefinition>
        <newvar A="0.05715" N="20" comment="a (m), particles over a" />
        <newvar PX="#1.1 * A" PZ="#A / 10" comment="the paddle's lower left particle" />
      </predefinition>
      <definition dp="#A / N" units_comment="metres (m)">
        <pointmin x="#-4 * Dp" y="0" z="#-4 * Dp" />
        <pointmax x="#15 * A + 4 * Dp" y="0" z="#2 * A + 4 * Dp" />
      </definition>
      <commands>
        <!-- The walls' surfaces for the mDBC normals (GenCase's form,
             docs/case-format.md "Normals"): dp/2 inside the wall particles,
             the water inside the box. -->
        <list name="GeometryForNormals">
          <setactive drawpoints="0" drawshapes="1" />
          <setshapemode>actual | bound</setshapemode>
          <setnormalinvert invert="true" />
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>bottom | left | right</boxfill>
            <point x="#Dp / 2" y="-0.1" z="#Dp / 2" />
            <size x="#15 * A - Dp" y="0.2" z="#2 * A" />
          </drawbox>
          <!-- The paddle's surface, dp/2 outside its particles, the water outside it. -->
          <setnormalinvert invert="false" />
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#PX - Dp / 2" y="-0.1" z="#PZ - Dp / 2" />
            <size x="#3 * Dp" y="0.2" z="#8 * Dp" />
          </drawbox>
          <shapeout file="hdp" />
          <resetdraw />
        </list>
        <mainlist>
          <runlist name="GeometryForNormals" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="#A" y="0" z="#A" />
          </drawbox>
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#PX" y="0" z="#PZ" />
            <size x="#2 * Dp" y="0" z="#7 * Dp" />
          </drawbox>
          <setmkbound mk="0" />
          <!-- Walls three layers thick (2h = 2.83 dp: every fluid particle
               near a wall has a full kernel support of wall or water, as mDBC
               needs; DBC runs on the same walls): floor z = -2 dp .. 0, back
               wall x = -2 dp .. 0, end wall x = 15 * A .. + 2 dp. -->
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#-2 * Dp" y="0" z="#-2 * Dp" />
            <size x="#15 * A + 4 * Dp" y="0" z="#2 * Dp" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#-2 * Dp" y="0" z="0" />
            <size x="#2 * Dp" y="0" z="#2 * A" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="#15 * A" y="0" z="0" />
            <size x="#2 * Dp" y="0" z="#2 * A" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
    <motion>
      <objreal ref="1">
        <begin mov="1" start="0" />
        <mvrotsinu id="1" duration="-1"><freq v="4" /><ampl v="20" /><phase v="0" />
          <axisp1 x="#PX + Dp" y="0" z="#PZ + 3 * Dp" /><axisp2 x="#PX + Dp" y="1" z="#PZ + 3 * Dp" /></mvrotsinu>
      </objreal>
    </motion>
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
          <computedt value="0.001" units_comment="s" />
          <outputdt value="0.001" units_comment="s" />
          <output value="true" />
        </default>
        <swl name="front">
          <point0 x="#2 * Dp" y="0" z="#2 * Dp" />
          <point2 x="#15 * A" y="0" z="#2 * Dp" />
          <pointdp coefdp="0.5" />
        </swl>
        <swl name="height">
          <point0 x="#2 * Dp" y="0" z="#2 * Dp" />
          <point2 x="#2 * Dp" y="0" z="#2 * A" />
          <pointdp coefdp="0.5" />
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
      <parameter key="TimeMax" value="0.12" units_comment="s" />
      <parameter key="TimeOut" value="0.005" units_comment="s" />
    </parameters>
    <simulationdomain>
      <posmin x="default" y="default" z="default" />
      <posmax x="default" y="default" z="default + 50%" />
    </simulationdomain>
  </execution>
</case>
