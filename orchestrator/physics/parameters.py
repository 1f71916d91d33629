"""The physical parameters of the three actuators: one place for every value, its unit and origin.

Table 1 of the paper gives, per actuator, the optimized parameters with their bounds and three
sets (initial, TF-based optimized, nonlinear optimized). The remaining constants come from
``docs/parameters.md``, which records where each one was read or how it was estimated.
The Modelica package ``modelica/BrakeByWire`` carries the same defaults and bounds; the test
``tests/test_modelica_parameters.py`` checks that the two agree.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from orchestrator import ACTUATORS
from orchestrator.physics.roads import ROADS

PARAMETER_SETS = ("initial", "paper_tf", "paper_nl")
"""Table 1's columns: initial values, TF-based optimized, nonlinear optimized."""

BOUND_SLACK = 1e-9
"""Relative slack on Table 1's bounds: a log-scaled search box reaches its corners only up to rounding."""

TABLE1 = "Table 1"
AUTHOR_CODE = "docs/parameters.md: first author's public model"
ESTIMATE = "docs/parameters.md: engineering estimate"


@dataclass(frozen=True)
class Domain:
    """The physically valid values of a parameter: an interval, each end open or closed."""

    lower: float = 0.0
    upper: float = math.inf
    lower_open: bool = True
    upper_open: bool = True

    def __contains__(self, value: float) -> bool:
        above = value > self.lower if self.lower_open else value >= self.lower
        below = value < self.upper if self.upper_open else value <= self.upper
        return above and below

    def text(self, name: str, unit: str) -> str:
        """E.g. '0 < alpha < 1.5708 rad' or 'x_0 >= 0 m'."""
        unit = "" if unit == "1" else f" {unit}"
        low = f"{self.lower:g} {'<' if self.lower_open else '<='} "
        if math.isinf(self.upper):
            return f"{name} {'>' if self.lower_open else '>='} {self.lower:g}{unit}"
        return f"{low}{name} {'<' if self.upper_open else '<='} {self.upper:g}{unit}"


POSITIVE = Domain()
"""Stiffnesses, masses, areas, resistances...: zero or less is no physical device."""
NONNEGATIVE = Domain(lower_open=False)
"""Dampings, friction levels, clearances: zero means absent."""
WEDGE_ANGLE = Domain(0.0, math.pi / 2)
"""A wedge between flat (0) and upright (pi/2) [rad]."""
COEFFICIENT = Domain(0.0, 1.0, upper_open=False)
"""A discharge coefficient: a fraction of the ideal flow."""


@dataclass(frozen=True)
class Parameter:
    """One physical parameter of an actuator model.

    ``value`` is the default (Table 1's initial set where Table 1 lists the parameter).
    ``lower``/``upper`` are Table 1's bounds; ``paper_tf``/``paper_nl`` its optimized values.
    """

    name: str
    unit: str
    value: float
    description: str
    origin: str
    lower: float | None = None
    upper: float | None = None
    paper_tf: float | None = None
    paper_nl: float | None = None
    domain: Domain = POSITIVE
    """Physically valid values (checked for every parameter, Table 1's or not, before any run)."""

    @property
    def optimized(self) -> bool:
        """True for the parameters Table 1 optimizes (those with bounds)."""
        return self.lower is not None


def _t1(name, unit, lower, upper, initial, tf, nl, description, domain=POSITIVE):
    return Parameter(name, unit, initial, description, TABLE1, lower, upper, tf, nl, domain)


def _deg(x: float) -> float:
    return math.radians(x)


# --- shared by the EMB and EWB: LuGre friction (Eq 10) ------------------------------------------
_SIGMA_0 = 1e3
_J_M_INITIAL = 2.9e-4
LUGRE = (
    Parameter("sigma_0", "N.m/rad", _SIGMA_0, "LuGre bristle stiffness",
              ESTIMATE + " (bristle mode sqrt(sigma_0/J_m) about 300 Hz, above the 200 Hz current loop)"),
    Parameter("sigma_1", "N.m.s/rad", round(2 * math.sqrt(_SIGMA_0 * _J_M_INITIAL), 4),
              "LuGre bristle damping",
              ESTIMATE + " (2 sqrt(sigma_0 J_m) at Table 1's initial J_m: critically damped bristles)",
              domain=NONNEGATIVE),
    Parameter("sigma_2", "N.m.s/rad", 0.0, "LuGre viscous coefficient",
              ESTIMATE + " (D_m of Eq 8b already carries the viscous friction)", domain=NONNEGATIVE),
    Parameter("omega_s", "rad/s", 0.5, "LuGre Stribeck speed", ESTIMATE),
    Parameter("j", "1", 2.0, "LuGre Stribeck shape exponent", ESTIMATE + " (Gaussian Stribeck curve)"),
    Parameter("C", "N.m", 0.0304, "Coulomb friction torque at no load (Eq 10d)", AUTHOR_CODE, domain=NONNEGATIVE),
    Parameter("G", "N.m/N", 1.17e-5, "Growth of Coulomb and static torque with clamp force (Eq 10d)",
              AUTHOR_CODE, domain=NONNEGATIVE),
    Parameter("tau_s", "N.m", 0.0379, "Static friction torque at no load (grows with G F_cl)", AUTHOR_CODE,
              domain=NONNEGATIVE),
)

EMB = (
    _t1("L_m", "H", 4.48e-5, 5e-3, 5.6e-5, 6.36e-5, 2.8e-3, "Motor inductance"),
    _t1("R_m", "Ohm", 2.5e-2, 1e-1, 5e-2, 2.5e-2, 3.76e-2, "Motor resistance"),
    _t1("J_m", "kg.m2", 6.0e-5, 5.8e-4, 2.9e-4, 7.19e-5, 1.03e-4,
        "Moment of inertia of motor, gears and screw (Table 1 prints kg m^2 s^-2)"),
    _t1("D_m", "N.m.s/rad", 2.0e-4, 1.5e-2, 9e-3, 2.02e-4, 9.0e-4, "Viscous friction of the drive train"),
    _t1("N_s", "m/rad", 7.96e-5, 1.3e-3, 6.37e-4, 1.3e-3, 1.2e-3, "Screw lead per radian (Table 1 N_s)"),
    _t1("N_p", "1", 6 / 266, 18 / 266, 4.14e-2, 6.74e-2, 6.26e-2, "Gear reduction (Table 1 N_p)"),
    _t1("K_cal", "N/m", 2.3e7, 4.3e7, 3.35e7, 4.3e7, 4.19e7, "Caliper stiffness"),
    _t1("K_t", "N.m/A", 5.0e-2, 5.2e-1, 6.97e-2, 1.59e-1, 4.3e-1, "Motor torque and back-EMF constant"),
    Parameter("x_0", "m", 0.15e-3, "Caliper clearance", AUTHOR_CODE, domain=NONNEGATIVE),
) + LUGRE

EWB = (
    _t1("L_m", "H", 4.48e-5, 5e-3, 5.6e-5, 4.7e-3, 4.48e-5, "Motor inductance"),
    _t1("R_m", "Ohm", 2.5e-2, 1e-1, 5e-2, 2.5e-2, 2.6e-2, "Motor resistance"),
    _t1("J_m", "kg.m2", 6.0e-5, 5.8e-4, 2.9e-4, 5.8e-4, 9.26e-5,
        "Moment of inertia of motor, gears and screw (Table 1 prints kg m^2 s^-2)"),
    _t1("D_m", "N.m.s/rad", 2.0e-4, 1.5e-2, 9e-3, 2.0e-4, 2.1e-4, "Viscous friction of the drive train"),
    _t1("N_s", "m/rad", 7.96e-5, 7.96e-4, 4.77e-4, 7.96e-4, 7.89e-4, "Screw lead per radian (Table 1 N_s)"),
    # Table 1 prints the TF-based EWB N_p as 6.77e-2, its own upper bound 18/266 = 0.067669 rounded
    # to three digits; taken as the bound so the set stays inside Table 1's box.
    _t1("N_p", "1", 6 / 266, 18 / 266, 4.17e-2, 18 / 266, 6.76e-2, "Gear reduction (Table 1 N_p)"),
    _t1("K_cal", "N/m", 2.3e7, 4.3e7, 3.35e7, 4.3e7, 4.29e7, "Caliper and wedge-to-disc stiffness"),
    _t1("K_t", "N.m/A", 5.0e-2, 5.2e-1, 6.97e-2, 5.0e-2, 5.88e-2, "Motor torque and back-EMF constant"),
    _t1("alpha", "rad", _deg(10), _deg(24.5), _deg(10), _deg(24.5), _deg(24), "Wedge angle", WEDGE_ANGLE),
    _t1("m_w", "kg", 0.1, 0.5, 0.3, 2.9e-1, 3.15e-1, "Wedge mass"),
    Parameter("x_0", "m", 0.0, "Clearance of the pad in the normal direction",
              "Eqs 9e and 9g, which carry no clearance (docs/parameters.md gives none for the EWB)",
              domain=NONNEGATIVE),
    Parameter("mu_cal", "1", 0.35, "Friction coefficient between pad and disc", AUTHOR_CODE, domain=NONNEGATIVE),
    Parameter("K_ax", "N/m", 7.5e8, "Axial stiffness of the shaft", AUTHOR_CODE),
    Parameter("D_ax", "N.s/m", 9.3279e-5, "Axial damping of the shaft", AUTHOR_CODE, domain=NONNEGATIVE),
) + LUGRE

EHB = (
    _t1("V_cyl", "m3", 1.6e-5, 1.28e-4, 1.6e-5, 1.6e-5, 7.93e-5, "Cylinder fluid volume"),
    _t1("S_b", "m2", 1e-7, 4e-7, 4.0e-7, 4.0e-7, 2.16e-7, "Build valve area when fully open"),
    _t1("S_p", "m2", 6.38e-4, 1.02e-2, 1.6e-3, 1.7e-3, 3.7e-3, "Piston area"),
    _t1("m_p", "kg", 5e-1, 2.0, 1.973, 1.967, 1.25, "Piston and pad mass"),
    _t1("K_cal", "N/m", 2.3e7, 4.3e7, 4.3e7, 4.3e7, 3.69e7, "Caliper stiffness"),
    Parameter("S_d", "m2", 4e-7, "Dump valve area when fully open", ESTIMATE + " (same as S_b)"),
    Parameter("P_in", "Pa", 10e6, "Supply (master cylinder / accumulator) pressure",
              ESTIMATE + " (range 8-16 MPa; 10 kN on S_p = 1.6e-3 m2 needs 6.25 MPa)"),
    Parameter("C_d", "1", 0.62, "Valve discharge coefficient", ESTIMATE + " (sharp-edged orifice)", domain=COEFFICIENT),
    Parameter("rho", "kg/m3", 850.0, "Brake fluid density", ESTIMATE + " (hydraulic oil default)"),
    Parameter("beta_hf", "Pa", 1.4e9, "Bulk modulus of the brake fluid", ESTIMATE),
    Parameter("b_p", "N.s/m", 2e3, "Pad damping", ESTIMATE + " (damping ratio about 0.1 on K_cal)", domain=NONNEGATIVE),
    Parameter("x_0", "m", 0.15e-3, "Caliper clearance", ESTIMATE + " (same as the EMB)", domain=NONNEGATIVE),
    Parameter("dp_smooth", "Pa", 1e3, "Pressure drop below which the orifice law turns linear",
              "numerical choice (errata: smooth sign(dp) sqrt(|dp|) near dp = 0)"),
)

_DRY = ROADS["dry_asphalt"]

VEHICLE = (
    Parameter("M", "kg", 400.0, "Quarter-car mass", AUTHOR_CODE),
    Parameter("J_y", "kg.m2", 1.17, "Wheel inertia", AUTHOR_CODE),
    Parameter("R_eff", "m", 0.3, "Wheel effective radius", AUTHOR_CODE),
    Parameter("b_w", "N.m.s/rad", 0.01, "Wheel bearing damping", AUTHOR_CODE, domain=NONNEGATIVE),
    # The tyre's defaults are Burckhardt's dry-asphalt row, defined once in physics/roads.py.
    Parameter("c1", "1", _DRY.c1, "Burckhardt coefficient c1 (dry asphalt)", _DRY.source + "; " + AUTHOR_CODE),
    Parameter("c2", "1", _DRY.c2, "Burckhardt coefficient c2 (dry asphalt)", _DRY.source + "; " + AUTHOR_CODE),
    Parameter("c3", "1", _DRY.c3, "Burckhardt coefficient c3 (dry asphalt)", _DRY.source + "; " + AUTHOR_CODE,
              domain=NONNEGATIVE),
    Parameter("g_n", "m/s2", 9.81, "Gravitational acceleration", "standard value"),
    Parameter("mu_pad", "1", 0.35, "Pad-to-disc friction coefficient of the brake",
              AUTHOR_CODE + " (the EWB's mu_cal)", domain=NONNEGATIVE),
    Parameter("r_disc", "m", 0.11, "Effective friction radius of the brake disc",
              ESTIMATE + " (passenger-car disc, low confidence)"),
    Parameter("v_min", "m/s", 0.1, "Speed below which the slip definition is regularized",
              "numerical choice"),
    Parameter("omega_smooth", "rad/s", 0.1, "Wheel speed below which the brake torque is regularized",
              "numerical choice"),
    Parameter("v_start", "m/s", 100 / 3.6, "Initial vehicle speed, the wheel rolling without slip",
              "issue 15: the stop from 100 km/h", domain=NONNEGATIVE),
)

_TABLES = {"EHB": EHB, "EMB": EMB, "EWB": EWB, "Vehicle": VEHICLE}


PROFILES = {
    "paper-fit": {
        "EHB": {"P_in": 16e6},
        "EMB": {"x_0": 0.0},
        "EWB": {"x_0": 0.0},
    },
}
"""Named alternatives to the defaults. None is ever the default nor mixed in silently.

``paper-fit`` is a **calibration**: the open constants fitted to the paper's own energies (Tables 2-3),
per actuator, inside their physical ranges (``orchestrator.studies.reproduction.fit``, `make
reproduce`; tests/test_reproduction.py holds it to that fit). EHB: P_in = 16 MPa, the top of the
8-16 MPa range of brake supplies (the least RMS of log(ours/paper) over the six EHB cells; no P_in
fits step and ramp together). EMB: no clearance (x_0 = 0; the first author's 0.15 mm is in code he
left commented out), the reading under which the three EMB sets respond alike as Section 3 says.
EWB: x_0 = 0, its default (any clearance raises step and ramp together, away from the paper's ramp).
What it costs in plausibility: 16 MPa is the top of the range, and a caliper with no clearance
drags (the paper's own equations carry one)."""


def profile_values(actuator: str, profile: str | None) -> dict[str, float]:
    """The values [SI] profile ``profile`` sets for ``actuator`` (empty for None or an actuator it leaves alone)."""
    if profile is None:
        return {}
    if profile not in PROFILES:
        raise ValueError(f"unknown parameter profile {profile!r}: choose one of {', '.join(PROFILES)}")
    return dict(PROFILES[profile].get(actuator, {}))


def parameters(model: str) -> dict[str, Parameter]:
    """All parameters of ``model`` ('EHB', 'EMB', 'EWB' or 'Vehicle'), keyed by name."""
    try:
        table = _TABLES[model]
    except KeyError:
        raise ValueError(f"unknown model {model!r}: choose one of {', '.join(_TABLES)}") from None
    return {p.name: p for p in table}


def parameter_set(actuator: str, name: str = "initial") -> dict[str, float]:
    """Values of every parameter of ``actuator`` for one of Table 1's sets.

    ``name`` is 'initial', 'paper_tf' or 'paper_nl'; parameters Table 1 does not optimize keep
    their defaults in every set.
    """
    if actuator not in ACTUATORS:
        raise ValueError(f"unknown actuator {actuator!r}: choose one of {', '.join(ACTUATORS)}")
    if name not in PARAMETER_SETS:
        raise ValueError(f"unknown parameter set {name!r}: choose one of {', '.join(PARAMETER_SETS)}")
    values = {}
    for p in parameters(actuator).values():
        column = {"initial": p.value, "paper_tf": p.paper_tf, "paper_nl": p.paper_nl}[name]
        values[p.name] = p.value if column is None else column
    return values


class OutsideTable1Bounds(UserWarning):
    """A physical value outside Table 1's bounds: outside the paper's search box, simulated anyway."""


def table1_excursions(actuator: str, values: dict[str, float]) -> list[str]:
    """What lies outside Table 1's bounds in ``values`` (physical, checked values), one message each."""
    table = parameters(actuator)
    return [_outside_bounds(actuator, table[name], float(value)) for name, value in values.items()
            if name in table and table[name].optimized and not _inside_bounds(table[name], float(value))]


def _inside_bounds(p: Parameter, value: float) -> bool:
    return p.lower * (1 - BOUND_SLACK) <= value <= p.upper * (1 + BOUND_SLACK)


def _outside_bounds(actuator: str, p: Parameter, value: float) -> str:
    unit = "" if p.unit == "1" else f" {p.unit}"
    return f"{actuator}.{p.name} = {value:g}{unit} is outside Table 1's bounds [{p.lower:g}, {p.upper:g}]{unit}"


def check_values(actuator: str, values: dict[str, float], *, box: bool = True) -> dict[str, float]:
    """Complete ``values`` with the defaults and check names, physical validity and Table 1's bounds.

    ``box=False`` leaves Table 1's bounds (the optimizer's search box) unchecked: a user's simulation
    may go beyond them (``table1_excursions`` names what does). Raises ValueError naming the offending
    parameter, its allowed range and unit.
    """
    table = parameters(actuator)
    unknown = sorted(set(values) - set(table))
    if unknown:
        raise ValueError(f"{actuator} has no parameter(s) {', '.join(unknown)}; "
                         f"known: {', '.join(table)}")
    full = {name: p.value for name, p in table.items()}
    for name, value in values.items():
        p = table[name]
        value = float(value)
        if not math.isfinite(value):
            raise ValueError(f"{actuator}.{name} = {value} is not a finite number; allowed: "
                             f"{p.domain.text(name, p.unit)}")
        if value not in p.domain:
            raise ValueError(f"{actuator}.{name} = {value:g}{'' if p.unit == '1' else ' ' + p.unit} is not physical "
                             f"({p.description}); "
                             f"allowed: {p.domain.text(name, p.unit)}")
        if box and p.optimized and not _inside_bounds(p, value):
            raise ValueError(_outside_bounds(actuator, p, value))
        full[name] = value
    return full
