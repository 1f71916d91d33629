package FmuDiscrete "Sampled models that exercise the embedded back end's discrete support"

  model Sampled "A sampled state space driving an integrator: sample clocks, pre(), arrays, Booleans"
    parameter Real Ts(unit="s", min=0) = 0.1 "Sample period";
    parameter Real[2, 2] A = {{0.5, 0.1}, {0, 0.8}} "State matrix";
    parameter Real[2] B = {1, 0.5} "Input matrix";
    parameter Real[2] C = {1, 1} "Output matrix";
    input Real u "Input";
    Real v "The input as seen by the update (rumoca takes pre() of locals only)";
    output Real y "Output C x";
    output Real z(start=0, fixed=true) "Integral of y (a continuous state)";
    output Boolean high "y above 1";
    output Boolean latched "high at some earlier tick";
    discrete Real x[2](each start=0, each fixed=true) "Sampled state";
    discrete Boolean was_high(start=false, fixed=true) "high at an earlier tick";
  equation
    v = u;
    y = C*x;
    der(z) = y;
    high = y > 1;
    latched = was_high or high;
    when sample(Ts, Ts) then
      x = A*pre(x) + B*pre(v);
      was_high = pre(latched);
    end when;
    annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
  end Sampled;

  model ReadsCurrent "An update that reads a variable at the event instead of its pre()"
    input Real u "Input";
    discrete Real x(start=0, fixed=true) "Sampled state";
    output Real y "Output";
  equation
    y = x;
    when sample(0.1, 0.1) then
      x = pre(x) + u;
    end when;
  end ReadsCurrent;

  model StateEventWhen "sample() combined with a state-event condition, which the embedded back end does not translate"
    input Real u "Input";
    discrete Real x(start=0, fixed=true) "Sampled state";
    output Real y "Output";
  equation
    y = x;
    when sample(0, 0.1) and u > 1 then
      x = pre(x) + 1;
    end when;
  end StateEventWhen;

end FmuDiscrete;
