"""Youla-parameterized controllers of the three actuators (paper Sections 2.2-2.3, Eqs 11-23).

``plants``: linear plants derived from the physical parameters; ``rational``: zero-pole-gain
algebra in a frequency-scaled variable; ``youla``: the generic one-loop design Y = T/G_p,
G_c = Y/(1 - T) with the interpolation conditions of Eqs 13-16; ``cascade``: the per-actuator
designs (Fig. 3 and Fig. 5); ``discrete``: the sampled controllers with saturation, anti-windup
and the EHB valve logic; ``steps``: one control sample of each cascade (Fig. 3, Fig. 5); ``figures``: the Bode magnitude plots of Figure 6.
"""
