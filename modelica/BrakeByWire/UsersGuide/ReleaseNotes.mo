within BrakeByWire.UsersGuide;
class ReleaseNotes "Release notes"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<h4>Unreleased</h4>
<ul>
<li>Vehicle corners: EHBCorner, EMBCorner, EWBCorner (each actuator with the one-wheel vehicle, coupled by bonds; the
EWB's wedge friction follows the disc's sliding speed); QuarterCar with a hub bond; OneWheel built from it; WedgePad;
road presets (Vehicle.Roads); Examples.EWBCornerOnWetAsphalt; UsersGuide.VehicleCorners.</li>
<li>Closed loops: ClosedLoop.EMBClosedLoop, EWBClosedLoop, EHBClosedLoop (the paper's experiment, reference and design
as parameters); the design records ClosedLoop.Designs; Control.Sampler; ClosedLoop.Controllers (the controller blocks
with the designed coefficients as defaults); UsersGuide.ClosedLoops.</li>
</ul>
<h4>Version 0.2.0</h4>
<ul>
<li>User's Guide; the library carries its parameter provenance and modelling choices itself.</li>
<li>Diagrams: every component placed and every connection drawn from connector to connector; the actuators laid out
as the paper's Figure 2; measured signals wired through connectors (effort and flow detectors, output connectors)
instead of equations; the controllers built from blocks.</li>
<li>Icons after BondLib: 0 and 1 junctions, element letters, the instance name and key parameter; pictures that tell
the actuators and the vehicle apart.</li>
<li>Units package (SI types after the MSL); parameter checks at initialization (Table 1's bounds, positive
physical quantities, 0 &lt; alpha &lt; pi/2) with messages naming the parameter.</li>
</ul>
<h4>Version 0.1.0</h4>
<ul>
<li>Bond-graph elements, the EHB, EMB and EWB actuators, the one-wheel vehicle, sampled controllers and examples.</li>
</ul></html>"));
end ReleaseNotes;
