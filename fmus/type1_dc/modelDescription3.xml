<?xml version="1.0" encoding="UTF-8"?>
<!-- The Type I robot of the embedded MPC lab (hilbench/model/robot.py) as a co-simulation FMU.
     Integrator: ETDRK4 on the armature current, RK4 on the mechanics (hilbench/plants/native.py),
     `substeps` internal steps per communication step. Value references match src/type1_dc_model.h. -->
<fmiModelDescription fmiVersion="3.0" modelName="type1_dc" instantiationToken="{8c4e3f1a-5b7d-4c2e-9a61-7d3b2f0e1c55}"
  description="cart-pendulum robot driven through a wheel by an ideal geared DC motor"
  generationTool="hilbench fmus/type1_dc" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="type1_dc" canHandleVariableCommunicationStepSize="true"
    canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="false" canSerializeFMUState="false"
    providesIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s" description="simulation time"/>
    <Float64 name="u_volts" valueReference="1" causality="input" variability="continuous" start="0.0" unit="V" description="armature voltage"/>
    <Float64 name="v" valueReference="2" causality="output" variability="continuous" initial="calculated" unit="m/s" description="cart velocity"/>
    <Float64 name="omega" valueReference="3" causality="output" variability="continuous" initial="calculated" unit="rad/s" description="pendulum angular rate"/>
    <Float64 name="x" valueReference="4" causality="output" variability="continuous" initial="calculated" unit="m" description="cart position"/>
    <Float64 name="theta" valueReference="5" causality="output" variability="continuous" initial="calculated" unit="rad" description="pendulum angle from upright"/>
    <Float64 name="current" valueReference="6" causality="output" variability="continuous" initial="calculated" unit="A" description="armature current"/>
    <Float64 name="mc" valueReference="10" causality="parameter" variability="fixed" start="1.0" unit="kg" description="cart mass with motor, gearbox and wheels lumped in"/>
    <Float64 name="mp" valueReference="11" causality="parameter" variability="fixed" start="0.2" unit="kg" description="pendulum mass"/>
    <Float64 name="l" valueReference="12" causality="parameter" variability="fixed" start="0.3" unit="m" description="pivot to pendulum centre of mass"/>
    <Float64 name="J" valueReference="13" causality="parameter" variability="fixed" start="0.006" unit="kg.m2" description="pendulum inertia about its centre of mass (mp*l^2/3 for a uniform rod)"/>
    <Float64 name="dc" valueReference="14" causality="parameter" variability="fixed" start="0.5" unit="N.s/m" description="cart viscous damping"/>
    <Float64 name="dp" valueReference="15" causality="parameter" variability="fixed" start="0.002" unit="N.m.s" description="pendulum viscous damping"/>
    <Float64 name="r" valueReference="16" causality="parameter" variability="fixed" start="0.03" unit="m" description="wheel radius"/>
    <Float64 name="K" valueReference="17" causality="parameter" variability="fixed" start="0.03" unit="N.m/A" description="motor gyrator (torque / back-emf) constant"/>
    <Float64 name="N" valueReference="18" causality="parameter" variability="fixed" start="5.0" description="gear ratio"/>
    <Float64 name="R" valueReference="19" causality="parameter" variability="fixed" start="2.0" unit="Ohm" description="armature resistance"/>
    <Float64 name="L" valueReference="20" causality="parameter" variability="fixed" start="0.002" unit="H" description="armature inductance"/>
    <Float64 name="g" valueReference="21" causality="parameter" variability="fixed" start="9.81" unit="m/s2" description="gravitational acceleration"/>
    <Float64 name="theta0" valueReference="22" causality="parameter" variability="fixed" start="0.05" unit="rad" description="initial pendulum angle from upright"/>
    <Float64 name="x0" valueReference="23" causality="parameter" variability="fixed" start="0.0" unit="m" description="initial cart position"/>
    <Int32 name="substeps" valueReference="24" causality="parameter" variability="fixed" start="1" min="1" description="internal integration steps per communication step"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2"/>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
  </ModelStructure>
</fmiModelDescription>
