"""The library as a GUI shows it: every component placed, every connect drawn from connector to
connector, no two components on top of each other; `make diagrams` output current."""

from __future__ import annotations

import math
import re

import pytest

from orchestrator.library import diagrams
from orchestrator.library.annotations import Record, read_class

CLASSES = diagrams.drawable_classes()
WITH_DIAGRAM = [c for c in CLASSES if diagrams.has_diagram(c)]


@pytest.mark.parametrize("class_name", WITH_DIAGRAM)
def test_diagram_is_complete_and_lines_end_on_connectors(class_name):
    assert diagrams.problems(class_name) == []


def test_every_connect_of_the_library_has_a_line_and_every_component_a_placement():
    connects = sum(len(read_class(c).connections) for c in CLASSES)
    drawn = sum(1 for c in CLASSES for k in read_class(c).connections if k.line is not None)
    components = [k for c in WITH_DIAGRAM for k in diagrams.diagram_objects(c)]
    assert connects == drawn and connects > 0
    assert all(k.placement is not None for k in components)


def test_the_checks_find_what_is_wrong():
    # A deliberately misplaced Line end and an overlapping component are reported.
    ehb = "BrakeByWire.Actuators.EHB"
    connection = read_class(ehb).connections[0]
    saved = connection.line
    try:
        connection.line = Record("Line", {"points": [[0, 0], [1, 1]]})
        assert any("not on" in p for p in diagrams.problems(ehb))
        connection.line = None
        assert any("has no Line" in p for p in diagrams.problems(ehb))
    finally:
        connection.line = saved
    assert diagrams._overlap((0, 0, 10, 10), (5, 5, 15, 15))
    assert not diagrams._overlap((0, 0, 10, 10), (10, 0, 20, 10))   # touching is fine


def test_placement_transform_rotates_about_the_origin_and_flips_with_the_extent():
    rotated = diagrams.Transform(((-10, -10), (10, 10)), 90.0, (50.0, 0.0))
    assert rotated.apply((-100, 0)) == pytest.approx((50, -10))      # a port on the left ends below
    flipped = diagrams.Transform(((10, -10), (-10, 10)))
    assert flipped.apply((-100, 0)) == pytest.approx((10, 0))        # x2 < x1 mirrors
    assert math.isclose(diagrams.Transform(((0, 0), (40, 20))).apply((100, 100))[1], 20)


@pytest.mark.parametrize("class_name", CLASSES)
def test_committed_svgs_are_what_make_diagrams_draws(class_name):
    layers = {"icon": diagrams.icon_svg(class_name)}
    if diagrams.has_diagram(class_name):
        layers["diagram"] = diagrams.diagram_svg(class_name)
    for layer, svg in layers.items():
        path = diagrams.IMAGES / diagrams.image_name(class_name, layer)
        assert path.is_file() and path.read_text() == svg, f"{path.name} is stale: run `make diagrams`"
    for primitive in ("<polyline", "<polygon", "<text"):
        if class_name.endswith(("EHB", "EMB", "EWB")):
            assert primitive in layers["diagram"]


@pytest.mark.parametrize("class_name", [c for c in CLASSES if read_class(c).kind != "connector"
                                        and ".Examples." not in c and not c.startswith("BrakeByWire.Interfaces.")])
def test_icons_show_the_instance_name_and_real_parameters(class_name):
    """%name on every placeable icon; every %parameter of an icon Text names a declared parameter."""
    chain = diagrams.class_chain(class_name)
    texts = [g.get("textString", "") for source in chain for g in source.icon if g.name == "Text"]
    keys = [key for text in texts for key in re.findall(r"%(\w+)", text)]
    declared = {c.name for source in chain for c in source.components}
    assert "name" in keys, f"{class_name}: the icon shows no %name"
    assert not [k for k in keys if k != "name" and k not in declared], f"{class_name}: {keys}"
