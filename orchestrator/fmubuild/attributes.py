"""The declared attributes of the flat model's variables: honoured, or refused with the declaration.

What the embedded back end does with each attribute (orchestrator/fmubuild/README.md lists it):

* ``start`` and ``fixed`` of a state: its initial value (``fixed=false`` without an initial equation
  for it leaves the start value as the initial value, as Modelica tools do for an under-determined
  initialization); a state with ``fixed=true`` that an initial equation also sets is refused
  (over-determined).
* ``start`` and ``fixed=true`` of a variable that is not a state: that is an initial equation
  (``variable = start``), and the embedded back end solves no initialization system: refused.
* ``parameter ... (fixed=false)``: an unknown of initialization: refused likewise.
* ``stateSelect``: the states are the variables under ``der()`` (no index reduction), so ``never``
  on such a variable and ``always`` on any other are refused; ``avoid`` and ``prefer`` are hints
  that this structure satisfies as far as it allows.
* ``nominal``: literal numbers only (modelDescription, CVODE's absolute tolerance, Newton's scale).
* ``final`` parameters: not tunable (calculatedParameter in the FMU).
"""
from __future__ import annotations

from .errors import BuildError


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
        if v.fixed and not is_state and name not in discrete_set and v.kind in ("local", "output"):
            raise BuildError(where, f"'{name}' has fixed=true but is not a state (it appears under no der()): its "
                             "start value is an initial equation, and the embedded back end solves no "
                             "initialization system, so it would be dropped",
                             f"put the start value with fixed=true on the state that determines '{name}' (the "
                             "variable under der()), computed from the value wanted for it")
        if v.kind == "parameter" and v.fixed is False:
            raise BuildError(where, f"parameter '{name}' has fixed=false: it is an unknown of the initialization, "
                             "which the embedded back end does not solve, so it would keep its start value",
                             f"bind '{name}' to an expression of other parameters (parameter Real {name} = ...), "
                             "or build with COMPILER=omc")
        if v.nominal_given and v.nominal is None:
            raise BuildError(where, f"the nominal value of '{name}' is not a literal number",
                             "write a number, e.g. nominal=1e-3")
        if v.nominal is not None and not v.nominal > 0:
            raise BuildError(where, f"the nominal value of '{name}' is {v.nominal:g}; it must be positive",
                             "write a positive number, the variable's typical magnitude")
