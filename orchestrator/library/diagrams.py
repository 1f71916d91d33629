"""The Modelica library's Diagram and Icon layers as SVG, and the checks a GUI user would make of them.

``make diagrams`` runs ``python -m orchestrator.library.diagrams``: for every model, block and connector of
``modelica/BrakeByWire`` it draws the Icon layer (the class's own graphics after its base classes')
and, for classes with components, the Diagram layer (each placed component's icon with its
connectors, and the Line of each connect), into ``modelica/BrakeByWire/Resources/Images``. It draws
the primitives the library uses: Line, Rectangle, Ellipse, Polygon and Text (``%name`` and
``%parameter`` substituted, text kept upright as the Modelica tools draw it). Coordinates are the
Modelica ones (y up, a class's coordinate system {{-100,-100},{100,100}}).

:func:`problems` lists what is wrong with a class's diagram: a component without a Placement, a
connect without a Line, a Line whose end points are not on the two connectors, two components that
overlap.
"""

from __future__ import annotations

import argparse
import html
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

from orchestrator.library import frontend as modelica
from orchestrator.library.annotations import (
    Component, Record, class_chain, connectors, is_connector, placed_components, read_class)

IMAGES = modelica.MODELICA_ROOT / modelica.PACKAGE / "Resources" / "Images"
"""Where ``make diagrams`` writes (``modelica://BrakeByWire/Resources/Images/...``)."""
ON_CONNECTOR = 1e-6
"""A Line end point within this distance of a connector's position is on it (diagram units)."""
SIGNAL_COLOR = (0, 0, 127)
BOND_COLOR = (0, 0, 0)

Point = tuple[float, float]


@dataclass(frozen=True)
class Transform:
    """A Placement's transformation: child coordinates {{-100,-100},{100,100}} -> parent coordinates."""

    extent: tuple[Point, Point]
    rotation: float = 0.0
    origin: Point = (0.0, 0.0)

    @classmethod
    def of(cls, placement: Record | None, icon: bool = False) -> "Transform | None":
        """The diagram's transformation, or with ``icon`` the icon's (iconTransformation where given)."""
        if placement is None or placement.get("transformation") is None:
            return None
        t = placement.get("iconTransformation") if icon and placement.get("iconTransformation") is not None \
            else placement.get("transformation")
        (x1, y1), (x2, y2) = t.get("extent")
        origin = t.get("origin", [0, 0])
        return cls(((float(x1), float(y1)), (float(x2), float(y2))), float(t.get("rotation", 0)),
                   (float(origin[0]), float(origin[1])))

    def apply(self, p: Point) -> Point:
        (x1, y1), (x2, y2) = self.extent
        x = (x1 + x2) / 2 + (x2 - x1) / 200 * p[0]
        y = (y1 + y2) / 2 + (y2 - y1) / 200 * p[1]
        c, s = math.cos(math.radians(self.rotation)), math.sin(math.radians(self.rotation))
        return (self.origin[0] + c * x - s * y, self.origin[1] + s * x + c * y)

    def box(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the child's coordinate system in the parent."""
        return _bounding([self.apply(p) for p in ((-100, -100), (100, -100), (100, 100), (-100, 100))])


@dataclass(frozen=True)
class Chain:
    """Transforms applied innermost first (a connector inside a component inside the diagram)."""

    steps: tuple[Transform, ...]

    def apply(self, p: Point) -> Point:
        for step in self.steps:
            p = step.apply(p)
        return p


IDENTITY = Chain(())


def _bounding(points: Iterable[Point]) -> tuple[float, float, float, float]:
    xs, ys = zip(*points)
    return min(xs), min(ys), max(xs), max(ys)


def _center(placement: Record, icon: bool = False) -> Point:
    """Where a placed connector sits: the center of its transformation (``icon``: as the icon shows it)."""
    return Transform.of(placement, icon).apply((0.0, 0.0))


def connector_position(class_name: str, reference: str) -> Point:
    """Where ``reference`` (``u``, ``comp.port`` or ``comp.ports[2]``) sits in the diagram of ``class_name``.

    KeyError naming the reference when the component or the connector is not placed.
    """
    path = re.sub(r"\[[^\]]*\]", "", reference).split(".")
    own = connectors(class_name)
    if len(path) == 1:
        if own.get(path[0]) is None:
            raise KeyError(f"{class_name}: connector {reference} has no Placement")
        return _center(own[path[0]])
    component = next((c for c in _all_components(class_name) if c.name == path[0]), None)
    if component is None or Transform.of(component.placement) is None:
        raise KeyError(f"{class_name}: component {path[0]} has no Placement")
    inner = connectors(component.type_name).get(path[1])
    if inner is None:
        raise KeyError(f"{class_name}: {component.type_name} has no placed connector {path[1]}")
    return Transform.of(component.placement).apply(_center(inner, icon=True))


def _all_components(class_name: str) -> list[Component]:
    return [c for source in class_chain(class_name) for c in source.components]


def diagram_objects(class_name: str) -> list[Component]:
    """What the diagram of ``class_name`` shows: its components and its own connectors."""
    own = [c for source in class_chain(class_name) for c in source.components if is_connector(c)]
    return placed_components(class_name) + own


def problems(class_name: str) -> list[str]:
    """Everything a GUI user would find wrong in the diagram of ``class_name`` (empty when none)."""
    found = []
    boxes = {}
    for component in diagram_objects(class_name):
        transform = Transform.of(component.placement)
        if transform is None:
            found.append(f"{component.name} has no Placement")
        else:
            boxes[component.name] = transform.box()
    names = sorted(boxes)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if _overlap(boxes[a], boxes[b]):
                found.append(f"{a} and {b} overlap")
    for source in class_chain(class_name):
        for connection in source.connections:
            where = f"connect({connection.a}, {connection.b}) ({source.file.name}:{connection.source_line})"
            if connection.line is None:
                found.append(f"{where} has no Line")
                continue
            points = connection.line.get("points")
            try:
                ends = connector_position(class_name, connection.a), connector_position(class_name, connection.b)
            except KeyError as error:
                found.append(f"{where}: {error.args[0]}")
                continue
            for point, end, name in ((points[0], ends[0], connection.a), (points[-1], ends[1], connection.b)):
                if math.dist(point, end) > ON_CONNECTOR:
                    found.append(f"{where}: the Line ends at {tuple(point)}, not on {name} at {end}")
    return found


def _overlap(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    """True when the interiors of two boxes intersect (touching edges is fine)."""
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


# ---------------------------------------------------------------------------------------------- SVG

def _color(value: Any, default: tuple[int, int, int] = (0, 0, 0)) -> str:
    r, g, b = value if isinstance(value, list) else default
    return f"rgb({int(r)},{int(g)},{int(b)})"


class _Canvas:
    """SVG elements in Modelica coordinates (y flipped when written)."""

    def __init__(self) -> None:
        self.elements: list[str] = []
        self.points: list[Point] = []

    def _xy(self, p: Point) -> str:
        self.points.append(p)
        return f"{p[0]:.3f},{-p[1]:.3f}"

    def polyline(self, points: list[Point], stroke: str, fill: str = "none", closed: bool = False,
                 width: float = 0.5, dash: bool = False) -> None:
        tag = "polygon" if closed else "polyline"
        extra = ' stroke-dasharray="3,2"' if dash else ""
        self.elements.append(f'<{tag} points="{" ".join(self._xy(p) for p in points)}" fill="{fill}" '
                             f'stroke="{stroke}" stroke-width="{width}"{extra}/>')

    def ellipse(self, corners: list[Point], stroke: str, fill: str) -> None:
        xmin, ymin, xmax, ymax = _bounding(corners)
        self._xy((xmin, ymin))
        self._xy((xmax, ymax))
        self.elements.append(f'<ellipse cx="{(xmin + xmax) / 2:.3f}" cy="{-(ymin + ymax) / 2:.3f}" '
                             f'rx="{(xmax - xmin) / 2:.3f}" ry="{(ymax - ymin) / 2:.3f}" fill="{fill}" '
                             f'stroke="{stroke}" stroke-width="0.5"/>')

    def text(self, corners: list[Point], string: str, color: str) -> None:
        """A Text in the box of its four transformed corners (x1,y1), (x2,y1), (x2,y2), (x1,y2): turned with
        the component, but never upside down (as the Modelica tools keep text readable): a component
        turned by 90 deg reads bottom to top, one turned by -90 deg too (not top to bottom)."""
        xmin, ymin, xmax, ymax = _bounding(corners)
        if not string:
            return
        self._xy((xmin, ymin))
        self._xy((xmax, ymax))
        width, height = math.dist(corners[0], corners[1]), math.dist(corners[1], corners[2])
        angle = math.degrees(math.atan2(corners[1][1] - corners[0][1], corners[1][0] - corners[0][0]))
        angle = -((90 - angle) % 180 - 90)       # readable: within (-90, 90]
        size = max(min(0.8 * height, 1.6 * width / max(len(string), 1)), 0.5)
        cx, cy = (xmin + xmax) / 2, -(ymin + ymax) / 2
        turn = f' transform="rotate({-angle:.1f} {cx:.3f} {cy:.3f})"' if abs(angle) > 1e-6 else ""
        self.elements.append(f'<text x="{cx:.3f}" y="{cy:.3f}" font-size="{size:.2f}" '
                             f'font-family="sans-serif" text-anchor="middle" dominant-baseline="central" '
                             f'fill="{color}"{turn}>{html.escape(string)}</text>')

    def svg(self, margin: float = 4.0) -> str:
        xmin, ymin, xmax, ymax = _bounding(self.points or [(-100, -100), (100, 100)])
        x, y, w, h = xmin - margin, -ymax - margin, xmax - xmin + 2 * margin, ymax - ymin + 2 * margin
        scale = 4.0
        return (f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{x:.3f} {y:.3f} {w:.3f} {h:.3f}" '
                f'width="{w * scale:.0f}" height="{h * scale:.0f}">\n'
                f'<rect x="{x:.3f}" y="{y:.3f}" width="{w:.3f}" height="{h:.3f}" fill="white"/>\n'
                + "\n".join(self.elements) + "\n</svg>\n")


DISPLAY_UNITS = {"BrakeByWire.Units.Angle": (180 / math.pi, " deg")}
"""Types whose displayUnit differs from their unit (BrakeByWire.Units): factor from the unit, suffix."""


def _shown(value: str, type_name: str | None) -> str:
    """A value as a tool's icon shows it: a number with 6 significant digits, in its display unit."""
    try:
        number = float(value)
    except ValueError:
        return value                            # an expression or a parameter's name, as written
    factor, suffix = DISPLAY_UNITS.get(type_name, (1.0, ""))
    return f"{number * factor:.6g}{suffix}"


def _substitute(text: str, name: str, component: Component | None, class_name: str) -> str:
    """%name and %parameter of a Text, as a tool shows them: the instance name, the modifier or default."""
    def value(match: re.Match) -> str:
        key = match.group(1)
        if key == "name":
            return name
        if component is not None and key in component.modifiers:
            return component.modifiers[key]
        for source in reversed(class_chain(class_name)):
            for declared in source.components:
                if declared.name == key and declared.binding is not None:
                    return _shown(declared.binding, declared.type_name)
        return key
    return re.sub(r"%(\w+)", value, text)


def draw_graphics(canvas: _Canvas, graphics: list[Record], transform: Chain | Transform, name: str,
                  component: Component | None, class_name: str) -> None:
    """The primitives of one Icon or Diagram layer through ``transform``."""
    for item in graphics:
        if not isinstance(item, Record):
            continue
        fill = _color(item.get("fillColor"), (255, 255, 255)) if item.get("fillPattern", "").endswith("Solid") \
            else "none"
        line_color = _color(item.get("lineColor"))
        dash = str(item.get("pattern", "")).endswith("Dash")
        origin = item.get("origin", [0, 0])

        def place(p: list[float]) -> Point:
            return transform.apply((p[0] + origin[0], p[1] + origin[1]))

        if item.name == "Line":
            canvas.polyline([place(p) for p in item.get("points")], _color(item.get("color")),
                            width=0.5 * float(item.get("thickness", 1)) ** 0.5, dash=dash)
        elif item.name == "Polygon":
            canvas.polyline([place(p) for p in item.get("points")], line_color, fill, closed=True, dash=dash)
        elif item.name in ("Rectangle", "Ellipse", "Text"):
            (x1, y1), (x2, y2) = item.get("extent")
            corners = [place(p) for p in ((x1, y1), (x2, y1), (x2, y2), (x1, y2))]
            if item.name == "Rectangle":
                canvas.polyline(corners, line_color, fill, closed=True, dash=dash)
            elif item.name == "Ellipse":
                canvas.ellipse(corners, line_color, fill)
            else:
                color = _color(item.get("textColor", item.get("lineColor")))
                canvas.text(corners, _substitute(str(item.get("textString", "")), name, component, class_name), color)


def draw_icon(canvas: _Canvas, class_name: str, transform: Chain | Transform, name: str,
              component: Component | None = None, with_connectors: bool = True) -> None:
    """A class's icon (base classes first) and its connectors' icons."""
    for source in class_chain(class_name):
        draw_graphics(canvas, source.icon, transform, name, component, class_name)
    if not with_connectors:
        return
    for connector_name, placement in connectors(class_name).items():
        inner = Transform.of(placement, icon=True)
        if inner is None:
            continue
        connector_class = next(c.type_name for c in _all_components(class_name) if c.name == connector_name)
        steps = (inner,) + (transform.steps if isinstance(transform, Chain) else (transform,))
        draw_icon(canvas, connector_class, Chain(steps), connector_name, with_connectors=False)


def icon_svg(class_name: str) -> str:
    """The Icon layer of ``class_name``, as a tool shows the class in its library browser."""
    canvas = _Canvas()
    draw_icon(canvas, class_name, IDENTITY, class_name.rpartition(".")[2])
    return canvas.svg()


def diagram_svg(class_name: str) -> str:
    """The Diagram layer: the class's own diagram graphics, every placed component, every connect Line."""
    canvas = _Canvas()
    for source in class_chain(class_name):
        draw_graphics(canvas, source.diagram, IDENTITY, class_name.rpartition(".")[2], None, class_name)
    for component in diagram_objects(class_name):
        transform = Transform.of(component.placement)
        if transform is None:
            continue
        own_layer = [g for source in class_chain(component.type_name) for g in source.diagram]
        if is_connector(component) and own_layer:
            # A class's own connector shows its Diagram layer in the class's diagram (the MSL's are half
            # the icon's size and carry %name), its Icon layer elsewhere.
            draw_graphics(canvas, own_layer, Chain((transform,)), component.name, component, component.type_name)
        else:
            draw_icon(canvas, component.type_name, Chain((transform,)), component.name, component,
                      with_connectors=not is_connector(component))
    for source in class_chain(class_name):
        for connection in source.connections:
            if connection.line is not None:
                draw_graphics(canvas, [connection.line], IDENTITY, "", None, class_name)
    return canvas.svg()


def has_diagram(class_name: str) -> bool:
    return bool(placed_components(class_name)) or any(s.diagram for s in class_chain(class_name))


def drawable_classes() -> list[str]:
    """The models, blocks and connectors of the library (what a user places or opens)."""
    return [c for c in modelica.list_classes() if read_class(c).kind in ("model", "block", "connector")]


def image_name(class_name: str, layer: str) -> str:
    """File name of a layer's SVG: ``Actuators.EHB.diagram.svg``."""
    return f"{class_name.removeprefix(modelica.PACKAGE + '.')}.{layer}.svg"


def render_all(output: Path = IMAGES) -> list[Path]:
    """Write every class's icon and (where it has components) diagram; returns the files written."""
    output.mkdir(parents=True, exist_ok=True)
    written = []
    for class_name in drawable_classes():
        layers = {"icon": icon_svg(class_name)}
        if has_diagram(class_name):
            layers["diagram"] = diagram_svg(class_name)
        for layer, svg in layers.items():
            path = output / image_name(class_name, layer)
            path.write_text(svg)
            written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m orchestrator.library.diagrams", description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", type=Path, default=IMAGES, help="directory for the SVG files")
    args = parser.parse_args(argv)
    bad = {c: problems(c) for c in drawable_classes()}
    for class_name, found in bad.items():
        for problem in found:
            print(f"warning: {class_name}: {problem}", file=sys.stderr)
    written = render_all(args.output)
    print(f"{len(written)} SVG files in {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
