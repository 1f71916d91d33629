"""``python -m modelica_compiler``: see :mod:`modelica_compiler.cli`."""
import sys

from modelica_compiler.cli import main

sys.exit(main())
