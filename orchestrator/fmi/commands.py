"""What the fmi layer's writing commands (``make records``, ``make ssp``) share: bad input as a message."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable


def run_writer(write: Callable[[], list[Path]], where: Path) -> int:
    """Call ``write``; print how many files it wrote under ``where`` (exit status 0), or its ValueError or
    FileNotFoundError as one line naming what was wrong (exit status 2, no traceback)."""
    try:
        paths = write()
    except (ValueError, FileNotFoundError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {len(paths)} files under {where}")
    return 0
