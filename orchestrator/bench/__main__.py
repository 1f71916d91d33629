"""`python -m orchestrator.bench`: see :func:`orchestrator.bench.main`."""

from . import main

main()
