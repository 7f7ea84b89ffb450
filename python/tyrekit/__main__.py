"""``python -m tyrekit``: the command line."""

from __future__ import annotations

from tyrekit.cli import main

raise SystemExit(main())
