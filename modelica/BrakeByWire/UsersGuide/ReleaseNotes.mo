within BrakeByWire.UsersGuide;
class ReleaseNotes "Release notes"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p>One version number for the library, the Python package and the FMUs (CHANGELOG.md of the repository has
every change; a test holds the numbers together). Before 0.2.0 the library alone called itself 0.2.0 while
the package and the FMUs said 0.1.0; the entries below follow the project's history.</p>
<h4>Version 0.2.0 (2026-12-22)</h4>
<ul>
<li>Vehicle corners: EHBCorner, EMBCorner, EWBCorner (each actuator with the one-wheel vehicle, coupled by bonds; the
EWB's wedge friction follows the disc's sliding speed); QuarterCar with a hub bond; OneWheel built from it; WedgePad;
road presets (Vehicle.Roads); Examples.EWBCornerOnWetAsphalt; UsersGuide.VehicleCorners.</li>
<li>Closed loops: ClosedLoop.EMBClosedLoop, EWBClosedLoop, EHBClosedLoop (the paper's experiment, reference and design
as parameters); the design records ClosedLoop.Designs; Control.Sampler; ClosedLoop.Controllers (the controller blocks
with the designed coefficients as defaults); UsersGuide.ClosedLoops.</li>
<li>Parameter dialogs: Table 1's parameters, the estimates of the repository's docs/parameters.md and the
numerical settings in their own groups and tabs; UsersGuide.Contact and UsersGuide.License; the connectors
documented.</li>
<li>Parameter checks at initialization keep the physical ranges only (positive quantities,
0 &lt; alpha &lt; pi/2, 0 &lt; C_d &lt;= 1): Table 1's bounds are the optimizer's search box, not a limit of
the model.</li>
</ul>
<h4>Version 0.1.0 (2026-12-15)</h4>
<ul>
<li>Bond-graph elements, the EHB, EMB and EWB actuators, the one-wheel vehicle, sampled controllers and examples.</li>
<li>User's Guide; the library carries its parameter provenance and modelling choices itself.</li>
<li>Diagrams: every component placed and every connection drawn from connector to connector, laid out by us
with the topology of Eqs 1-10 (the paper's Figure 2 was not in the text we had); measured signals wired
through connectors (effort and flow detectors, output connectors) instead of equations; the controllers built
from blocks.</li>
<li>Icons after BondLib: 0 and 1 junctions, element letters, the instance name and key parameter; pictures that tell
the actuators and the vehicle apart.</li>
<li>Units package (SI types after the MSL); parameter checks at initialization with messages naming the parameter.</li>
</ul></html>"));
end ReleaseNotes;
