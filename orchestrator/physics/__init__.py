"""The physical model and its data: the bottom layer of the orchestrator.

``parameters`` (every value, unit, Table 1 bound and origin), ``paper`` (the paper's Tables 2-3 as
data), ``scenarios`` and ``signals`` (the reference and test signals), ``stop`` (the vehicle stop
scenario), ``roads`` (Burckhardt's tyre-road law), ``reference`` and ``corner`` (the actuator and
actuator-plus-wheel equations in numpy: the oracle of the FMUs), ``stiff`` (their fixed-step SDIRK
integrator), ``bounds`` (physical lower bounds on energies), ``examples`` (the open-loop examples'
inputs), ``plant_signals`` (each plant's inputs and outputs with units).
"""
