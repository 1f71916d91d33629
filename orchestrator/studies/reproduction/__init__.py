"""The reproduction study (`make reproduce`): every energy and response statement of the paper's
results beside ours, the paper's open choices measured, and what its own numbers allow.

``runs`` (one closed loop under a set of open choices), ``cells`` (Tables 2-3's 18 cells and what a
run says besides its energy), ``statements`` (Section 3's claims), ``sensitivity`` (the open choices
and the table), ``fit`` (the calibration to the paper's energies), ``audit`` (all of it, and the
causes and contradictions derived from it), ``report`` (results/reproduction.md).
"""
