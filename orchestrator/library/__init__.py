"""Tooling of the Modelica library ``modelica/BrakeByWire``.

``frontend`` (rumoca: locate, flatten, simulate, errors with file and line), ``annotations`` (the
graphical annotations read from the source), ``diagrams`` (the Icon and Diagram layers as SVG and the
checks a GUI user makes of them).
"""
