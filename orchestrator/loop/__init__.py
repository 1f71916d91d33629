"""The closed loop: the recorded frame, the one Python master loop and the paths that use it.

``frame`` (columns, units, failure checks), ``plants`` (the Plant protocol and the reference plants),
``master`` (the fixed-rate master loop), ``closed_loop``
(Python controllers over a reference or FMU plant), ``fmu_loop`` (plant and controller FMUs),
``stop`` and ``fast_stop`` (the one-wheel vehicle's stop, Python and compiled), ``fastloop`` (the whole
loop compiled in C), ``metrics`` and ``stop_metrics`` (what a run is scored by).
"""
