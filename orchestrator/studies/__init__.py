"""The studies: what is asked of many closed loops.

``objectives`` (Eqs 24 and 26), ``optimization`` (the crash-safe log, worker pools, searches),
``optimize`` and ``report`` (`make optimize`), ``pareto`` (the four-objective fronts), ``results``
and ``figures`` (Tables 2-3 and Figures 8-13), ``vehicle`` (`make vehicle`), ``reproduction`` (`make reproduce`: the audit of the paper's results), ``outputs`` (output
paths checked before a run).
"""
