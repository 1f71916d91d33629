"""What the renderer of `make diagrams` shows as a Modelica tool would: text in a turned component
reads bottom to top, a parameter's value in its display unit with 6 significant digits, a class's
own connectors through their Diagram layer (half the icon's size, labelled with %name), the icon's
connectors where iconTransformation puts them."""

from __future__ import annotations

import re

from orchestrator.library import diagrams
from orchestrator.library.diagrams import _Canvas


def rotations(svg: str, string: str) -> list[float]:
    """The rotation [deg, SVG's clockwise] of every <text> showing ``string``."""
    found = []
    for attributes, text in re.findall(r"<text ([^>]*)>([^<]*)</text>", svg):
        if text == string:
            turn = re.search(r'rotate\((-?[\d.]+)', attributes)
            found.append(float(turn.group(1)) if turn else 0.0)
    return found


def test_text_turned_with_a_component_reads_bottom_to_top():
    # The EHB's build valve is turned by 90 deg, its dump valve by -90 deg: a tool shows both 'MR's
    # reading upwards (SVG rotate(-90)), never top to bottom.
    assert rotations(diagrams.diagram_svg("BrakeByWire.Actuators.EHB"), "MR") == [-90.0, -90.0]
    canvas = _Canvas()
    canvas.text([(0, 0), (0, 10), (-5, 10), (-5, 0)], "up", "black")        # a box turned by +90 deg
    canvas.text([(0, 0), (0, -10), (5, -10), (5, 0)], "down", "black")      # and by -90 deg
    canvas.text([(0, 0), (-10, 0), (-10, -5), (0, -5)], "flipped", "black")  # and by 180 deg
    svg = canvas.svg()
    assert rotations(svg, "up") == rotations(svg, "down") == [-90.0] and rotations(svg, "flipped") == [0.0]


def test_a_parameter_is_shown_as_a_tool_shows_it():
    icon = diagrams.icon_svg("BrakeByWire.Actuators.EWB")
    assert ">alpha=10 deg<" in icon and "0.17453292519943295" not in icon


def test_a_classs_own_connectors_are_drawn_small_and_labelled_in_its_diagram():
    svg = diagrams.diagram_svg("BrakeByWire.Actuators.EMB")
    for output in ("F_cl", "P_usage", "E_usage", "I_m", "omega_m", "V_in"):
        assert f">{output}</text>" in svg, output
    # The input's triangle in the diagram: 10 units high (half its 20-unit diagram extent), not 40.
    emb = diagrams.diagram_objects("BrakeByWire.Actuators.EMB")
    v_in = next(c for c in emb if c.name == "V_in")
    xmin, ymin, xmax, ymax = diagrams.Transform.of(v_in.placement).box()
    assert ymax - ymin == 20.0
    icon_box = diagrams.Transform.of(v_in.placement, icon=True).box()
    assert icon_box[3] - icon_box[1] == 40.0


def crossings(class_name: str) -> list[tuple[str, str]]:
    """Pairs of connections whose Lines cross (a segment of one passes through the inside of a segment
    of the other); wires leaving the same connector branch, they do not cross."""
    from orchestrator.library.annotations import class_chain

    wires = [(c, [tuple(map(float, p)) for p in c.line.get("points")])
             for source in class_chain(class_name) for c in source.connections if c.line is not None]

    def inside(a: float, lo: float, hi: float) -> bool:
        return min(lo, hi) < a < max(lo, hi)

    found = []
    for i, (first, p) in enumerate(wires):
        for second, q in wires[i + 1:]:
            if {first.a, first.b} & {second.a, second.b}:
                continue
            for (x1, y1), (x2, y2) in zip(p, p[1:]):
                for (u1, v1), (u2, v2) in zip(q, q[1:]):
                    if (x1 == x2 and v1 == v2 and inside(x1, u1, u2) and inside(v1, y1, y2)) or \
                       (y1 == y2 and u1 == u2 and inside(u1, x1, x2) and inside(y1, v1, v2)):
                        found.append((f"connect({first.a}, {first.b})", f"connect({second.a}, {second.b})"))
    return found


def test_no_wire_crosses_another_in_the_actuators():
    for actuator in ("EHB", "EMB", "EWB"):
        assert not crossings(f"BrakeByWire.Actuators.{actuator}"), actuator
