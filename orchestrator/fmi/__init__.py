"""The FMI side: the project's FMUs and what uses them one at a time.

``build`` (the BrakeByWire targets of `make fmus`, built through :mod:`modelica_compiler`),
``documentation`` (the FMUs' documentation/index.html with Table 1), ``archive`` (an FMU file
checked before use), ``plant`` (an actuator FMU as the closed loop's plant), ``controllers`` (the
sampled controllers as parameters of the controller FMUs), ``ssp`` (a closed loop as an SSP file,
run by libcosim), ``linearize`` (finite-difference linearization through Model Exchange).
"""
