package FmuTests "Small models that exercise the embedded FMU back end"

  model MassSpringDamper "Mass on a spring and damper, pushed by an input force against a stiff stop"
    parameter Real m(unit="kg", min=0.1, max=10) = 1 "Mass";
    parameter Real k(unit="N/m", min=0) = 100 "Spring stiffness";
    parameter Real d(unit="N.s/m", min=0) = 2 "Damping coefficient";
    parameter Real x_stop(unit="m") = 0.01 "Position of the stop";
    parameter Real k_stop(unit="N/m") = 1e4 "Stiffness of the stop";
    input Real F(unit="N") "Applied force";
    output Real x(unit="m", start=0, fixed=true) "Position";
    Real v(unit="m/s", start=0, fixed=true) "Velocity";
    output Real F_stop(unit="N") "Contact force of the stop (event: relation outside noEvent)";
    output Real P_in(unit="W") "Input power while the mass moves forward (noEvent)";
    output Real x_plus(unit="m") "Position clipped at zero (max, which needs an event indicator)";
  equation
    der(x) = v;
    m*der(v) = F - k*x - d*v - F_stop;
    F_stop = if x > x_stop then k_stop*(x - x_stop) else 0;
    P_in = noEvent(if v > 0 then F*v else 0);
    x_plus = max(x, 0);
    annotation(experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=0.001));
  end MassSpringDamper;

  model NonlinearLoop "A state-driven nonlinear algebraic loop of two equations"
    input Real u "Excitation";
    output Real a "First loop unknown";
    output Real b "Second loop unknown";
    Real s(start=0, fixed=true) "State";
  equation
    a + b^3 = u + s;
    b = 0.5*a + 0.1*sin(a);
    der(s) = b - s;
  end NonlinearLoop;

  model Derived "Calculated parameters and a start value taken from a parameter"
    parameter Real tau(unit="s", min=1e-3) = 0.1 "Time constant";
    parameter Real gain = 2 "Static gain";
    parameter Real rate(unit="1/s") = 1/tau "Inverse time constant (calculated)";
    parameter Real y0 = 0.5*gain "Initial output (calculated)";
    input Real u "Input";
    output Real y(start=y0, fixed=true) "First-order lag of gain*u";
  equation
    der(y) = rate*(gain*u - y);
  end Derived;

  model InitialEquation "A state initialized by an initial equation on parameters"
    parameter Real x0 = 2 "Parameter the initial value depends on";
    output Real x "Decaying state";
  initial equation
    x = 3*x0;
  equation
    der(x) = -x;
  end InitialEquation;

  model Saturation "No states: an output limited by a relation on the input"
    parameter Real limit = 1 "Output limit";
    input Real u "Input";
    output Real y "min(u, limit)";
  equation
    y = if u > limit then limit else u;
  end Saturation;

end FmuTests;
