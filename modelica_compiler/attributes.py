"""The declared attributes of the flat model's variables: honoured, or refused with the declaration.

What the embedded back end does with each attribute (modelica_compiler/README.md lists it):

* ``start`` and ``fixed`` of a state: ``fixed=true`` makes the start value the initial value;
  otherwise the initialization system determines the state, from its start value only where
  nothing else does (as Modelica tools do).
* ``start`` and ``fixed=true`` of a variable that is not a state: an initial equation
  ``variable = start`` of the initialization system (initialization.py).
* ``parameter ... (fixed=false)``: an unknown of the initialization system.
* ``start`` without ``fixed`` on a variable that is not a state: the Newton start guess of the
  initialization system.
* ``stateSelect``: the states are the variables under ``der()`` (no index reduction), so ``never``
  on such a variable and ``always`` on any other are refused; ``avoid`` and ``prefer`` are hints
  that this structure satisfies as far as it allows.
* ``nominal``: literal numbers only (modelDescription, CVODE's absolute tolerance, Newton's scale).
* ``final`` parameters: not tunable (calculatedParameter in the FMU).
"""
from __future__ import annotations

from modelica_compiler.errors import BuildError


def check_attributes(class_name: str, variables: dict, states: list[str], discrete: list[str]) -> None:
    """BuildError for an attribute the embedded back end cannot honour, naming the declaration."""
    state_set, discrete_set = set(states), set(discrete)
    for name, v in variables.items():
        where = f"{class_name}, {v.declaration}"
        is_state = name in state_set
        if v.state_select == "Never" and is_state:
            raise BuildError(where, f"'{name}' has stateSelect=StateSelect.never but is differentiated (der({name})), "
                             "so it is a state; the embedded back end does no index reduction and cannot choose "
                             "another state", f"remove stateSelect=StateSelect.never from '{name}' (or build with "
                             "COMPILER=omc)")
        if v.state_select == "Always" and not is_state and name not in discrete_set:
            raise BuildError(where, f"'{name}' has stateSelect=StateSelect.always but is not differentiated; the "
                             "embedded back end does no index reduction, so it cannot make it a state",
                             f"write the model with der({name}) (the variable of the differential equation), or "
                             "use StateSelect.prefer or default")
        if v.nominal_given and v.nominal is None:
            raise BuildError(where, f"the nominal value of '{name}' is not a literal number",
                             "write a number, e.g. nominal=1e-3")
        if v.nominal is not None and not v.nominal > 0:
            raise BuildError(where, f"the nominal value of '{name}' is {v.nominal:g}; it must be positive",
                             "write a positive number, the variable's typical magnitude")
