"""`python -m orchestrator.bench`: see :func:`orchestrator.bench.main`."""

from orchestrator.bench import main

main()
