"""Optimization machinery: a crash-safe evaluation log, parallel evaluation and seeded global search.

``space``: the bounded parameter space (log-scaled where bounds span decades); ``log``: the
append-only evaluation log that doubles as checkpoint; ``parallel``: serial, process-pool and
Dask back ends; ``search``: differential evolution with a local polish, resumable from the log;
``multiobjective``: pymoo's NSGA-II over the same log and back ends, with the hypervolume per generation.
"""
