"""`make vehicle`: the actuators with the one-wheel vehicle in the loop (issue 15).

- ``cases``: the stops (the stopping table's and the ranking's), how one is computed and what is
  kept of it, and the fingerprint of the code and FMUs that compute it.
- ``study``: running the stops resumably (the optimization's log and worker pool), the tables and
  the report.
- ``figures``: the stops over time, ABS off and on.
"""
