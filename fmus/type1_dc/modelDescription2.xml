<?xml version="1.0" encoding="UTF-8"?>
<!-- The Type I robot of the embedded MPC lab (hilbench/model/robot.py) as a co-simulation FMU.
     Integrator: ETDRK4 on the armature current, RK4 on the mechanics (hilbench/plants/native.py),
     `substeps` internal steps per communication step. Value references match src/type1_dc_model.h. -->
<fmiModelDescription fmiVersion="2.0" modelName="type1_dc" guid="{8c4e3f1a-5b7d-4c2e-9a61-7d3b2f0e1c55}"
  description="cart-pendulum robot driven through a wheel by an ideal geared DC motor"
  generationTool="hilbench fmus/type1_dc" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="type1_dc" canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m.s"><BaseUnit kg="1" m="2" s="-1"/></Unit>
    <Unit name="N.m/A"><BaseUnit kg="1" m="2" s="-2" A="-1"/></Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="u_volts" valueReference="1" causality="input" variability="continuous" description="armature voltage">
      <Real start="0.0" unit="V"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="v" valueReference="2" causality="output" variability="continuous" initial="calculated" description="cart velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="omega" valueReference="3" causality="output" variability="continuous" initial="calculated" description="pendulum angular rate">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="x" valueReference="4" causality="output" variability="continuous" initial="calculated" description="cart position">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="theta" valueReference="5" causality="output" variability="continuous" initial="calculated" description="pendulum angle from upright">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="current" valueReference="6" causality="output" variability="continuous" initial="calculated" description="armature current">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="mc" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="cart mass with motor, gearbox and wheels lumped in">
      <Real start="1.0" unit="kg"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="mp" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="pendulum mass">
      <Real start="0.2" unit="kg"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="l" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="pivot to pendulum centre of mass">
      <Real start="0.3" unit="m"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="J" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="pendulum inertia about its centre of mass (mp*l^2/3 for a uniform rod)">
      <Real start="0.006" unit="kg.m2"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="dc" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="cart viscous damping">
      <Real start="0.5" unit="N.s/m"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="dp" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="pendulum viscous damping">
      <Real start="0.002" unit="N.m.s"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="r" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="wheel radius">
      <Real start="0.03" unit="m"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="K" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="motor gyrator (torque / back-emf) constant">
      <Real start="0.03" unit="N.m/A"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="N" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="gear ratio">
      <Real start="5.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="R" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="armature resistance">
      <Real start="2.0" unit="Ohm"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="L" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="armature inductance">
      <Real start="0.002" unit="H"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="g" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="gravitational acceleration">
      <Real start="9.81" unit="m/s2"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="theta0" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="initial pendulum angle from upright">
      <Real start="0.05" unit="rad"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="x0" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="initial cart position">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="substeps" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="internal integration steps per communication step">
      <Integer start="1" min="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
