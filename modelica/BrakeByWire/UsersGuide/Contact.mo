within BrakeByWire.UsersGuide;
class Contact "Contact"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p>The library is developed by the BrakeByWire contributors together with the rest of the toolchain (the
FMU compiler and the Python orchestrator) in one repository. Questions, errors and proposals go to that
repository's issue tracker; please name the class, the tool and its version, and what you saw.</p>
<p>The models reproduce, and go past, E. Arasteh and F. Assadian, A Comparative Analysis of Brake-by-Wire
Smart Actuators Using Optimization Strategies, <i>Energies</i> 15 (2022) 634, doi:10.3390/en15020634
(see <a href=\"modelica://BrakeByWire.UsersGuide.References\">References</a>). The paper's authors are not
the authors of this library; questions about the library belong to its tracker, not to them.</p>
</html>"));
end Contact;
