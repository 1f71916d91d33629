within BrakeByWire.UsersGuide;
class Parameters "Parameters: values and where they come from"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p>Every parameter's description ends with its origin. Defaults are Table 1's initial set; <code>min</code>,
<code>max</code> and the initialization checks are the physical ranges. Table 1's bounds, the optimizer's search box, are in
the repository's orchestrator/physics/parameters.py and on each FMU's documentation page. The constants Table 1 does not give:</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>symbol</th><th>value</th><th>unit</th><th>origin</th><th>confidence</th></tr>
<tr><td>x_0 (EMB)</td><td>0.15e-3</td><td>m</td><td>first author's public model</td><td>high</td></tr>
<tr><td>C, G, tau_s</td><td>0.0304, 1.17e-5, 0.0379</td><td>N.m, N.m/N, N.m</td><td>first author's public model</td><td>high, high, med</td></tr>
<tr><td>mu_cal, K_ax, D_ax (EWB)</td><td>0.35, 7.5e8, 9.3279e-5</td><td>1, N/m, N.s/m</td><td>first author's public model</td><td>high</td></tr>
<tr><td>M, J_y, R_eff, b_w</td><td>400, 1.17, 0.3, 0.01</td><td>kg, kg.m2, m, N.m.s/rad</td><td>first author's public model</td><td>high</td></tr>
<tr><td>c1, c2, c3 (Burckhardt, dry asphalt)</td><td>1.2801, 23.99, 0.52</td><td>1</td><td>Burckhardt (1993); first author's public model</td><td>high</td></tr>
<tr><td>c1, c2, c3 of wet asphalt, snow, ice (Vehicle.Roads)</td><td>0.857, 33.822, 0.347; 0.1946, 94.129, 0.0646; 0.05, 306.39, 0</td><td>1</td><td>Burckhardt (1993), as tabulated by Kiencke and Nielsen</td><td>high</td></tr>
<tr><td>v_start (corners)</td><td>27.78 (100 km/h)</td><td>m/s</td><td>issue 15: the stop from 100 km/h</td><td>-</td></tr>
<tr><td>j, omega_s</td><td>2, 0.5</td><td>1, rad/s</td><td>estimate: Gaussian Stribeck curve, typical Stribeck speed</td><td>med, low</td></tr>
<tr><td>sigma_0, sigma_1, sigma_2</td><td>1e3, 1.077, 0</td><td>N.m/rad, N.m.s/rad, N.m.s/rad</td><td>estimate: bristle mode near 300 Hz, critically damped; D_m carries the viscous part</td><td>low, low, med</td></tr>
<tr><td>P_in</td><td>10e6</td><td>Pa</td><td>estimate inside the physical 8-16 MPa; the EHB's energy depends mostly on it</td><td>low</td></tr>
<tr><td>C_d, S_d, rho, beta_hf</td><td>0.62, 4e-7, 850, 1.4e9</td><td>1, m2, kg/m3, Pa</td><td>estimates: sharp-edged orifice, S_d = S_b, oil defaults</td><td>med, low, low, low</td></tr>
<tr><td>b_p, x_0 (EHB)</td><td>2e3, 0.15e-3</td><td>N.s/m, m</td><td>estimates: damping ratio about 0.1, as the EMB</td><td>low</td></tr>
<tr><td>r_disc</td><td>0.11</td><td>m</td><td>estimate: passenger-car disc</td><td>low</td></tr>
</table>
<p>The Python package <code>orchestrator.physics.parameters</code> of the repository holds the same values (a test checks that
they agree); the repository's <code>docs/parameters.md</code> explains each choice.</p></html>"));
end Parameters;
