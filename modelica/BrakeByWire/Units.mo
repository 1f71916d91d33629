within BrakeByWire;
package Units "Physical types (SI) of the library's parameters and variables"
  extends BrakeByWire.Icons.UnitsPackage;

  type Time = Real (final quantity="Time", final unit="s") "Time [s]";
  type Length = Real (final quantity="Length", final unit="m") "Length or displacement [m]";
  type Area = Real (final quantity="Area", final unit="m2", min=0) "Area [m2]";
  type Volume = Real (final quantity="Volume", final unit="m3", min=0) "Volume [m3]";
  type Angle = Real (final quantity="Angle", final unit="rad", displayUnit="deg") "Angle [rad]";
  type Velocity = Real (final quantity="Velocity", final unit="m/s") "Velocity [m/s]";
  type Acceleration = Real (final quantity="Acceleration", final unit="m/s2") "Acceleration [m/s2]";
  type AngularVelocity = Real (final quantity="AngularVelocity", final unit="rad/s") "Angular velocity [rad/s]";
  type Mass = Real (final quantity="Mass", final unit="kg", min=0) "Mass [kg]";
  type MomentOfInertia = Real (final quantity="MomentOfInertia", final unit="kg.m2", min=0) "Moment of inertia [kg.m2]";
  type Density = Real (final quantity="Density", final unit="kg/m3", min=0) "Density [kg/m3]";
  type Force = Real (final quantity="Force", final unit="N") "Force [N]";
  type ForceRate = Real (final quantity="ForceRate", final unit="N/s") "Rate of change of a force [N/s]";
  type Torque = Real (final quantity="Torque", final unit="N.m") "Torque [N.m]";
  type TorquePerForce = Real (final quantity="TorquePerForce", final unit="N.m/N")
    "Torque per force, a lever arm of a friction law [N.m/N]";
  type Pressure = Real (final quantity="Pressure", final unit="Pa") "Pressure [Pa]";
  type BulkModulus = Real (final quantity="Pressure", final unit="Pa", min=0)
    "Bulk modulus of a fluid [Pa]";
  type VolumeFlowRate = Real (final quantity="VolumeFlowRate", final unit="m3/s") "Volume flow rate [m3/s]";
  type TranslationalSpringConstant = Real (final quantity="TranslationalSpringConstant", final unit="N/m")
    "Translational stiffness [N/m]";
  type TranslationalDampingConstant = Real (final quantity="TranslationalDampingConstant", final unit="N.s/m")
    "Translational damping [N.s/m]";
  type RotationalSpringConstant = Real (final quantity="RotationalSpringConstant", final unit="N.m/rad")
    "Rotational stiffness [N.m/rad]";
  type RotationalDampingConstant = Real (final quantity="RotationalDampingConstant", final unit="N.m.s/rad")
    "Rotational damping [N.m.s/rad]";
  type LeadPerAngle = Real (final quantity="LeadPerAngle", final unit="m/rad")
    "Travel of a screw per angle of rotation [m/rad]";
  type Voltage = Real (final quantity="ElectricPotential", final unit="V") "Voltage [V]";
  type Current = Real (final quantity="ElectricCurrent", final unit="A") "Electric current [A]";
  type Resistance = Real (final quantity="Resistance", final unit="Ohm") "Electric resistance [Ohm]";
  type Inductance = Real (final quantity="Inductance", final unit="H") "Inductance [H]";
  type ElectricalTorqueConstant = Real (final quantity="ElectricalTorqueConstant", final unit="N.m/A")
    "Torque (and back-EMF) constant of a motor [N.m/A]";
  type Power = Real (final quantity="Power", final unit="W") "Power [W]";
  type Energy = Real (final quantity="Energy", final unit="J") "Energy [J]";
  type DimensionlessRatio = Real (final quantity="DimensionlessRatio", final unit="1")
    "A ratio or coefficient without dimension [1]";

  annotation (Documentation(info="<html>
<p>The types of the library's parameters and variables, named and defined as in the SI units package of the Modelica Standard Library
(without depending on it), plus the few quantities of the brake actuators the MSL does
not name: <code>LeadPerAngle</code> (a screw's travel per radian, Table 1's N_s), <code>TorquePerForce</code>
(Eq 10d's G), <code>ForceRate</code> (the ramp's rate) and <code>BulkModulus</code>.
Quantities that cannot be negative carry <code>min=0</code>.</p>
<p>Signal connectors keep a <code>unit</code> modifier (as the MSL's <code>RealInput u(unit=\"V\")</code>), and the
domain-neutral bond-graph elements carry no unit: their efforts and flows are voltages, torques, forces or
pressures depending on the bond.</p></html>"));
end Units;
