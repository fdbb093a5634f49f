"""``python -m actmap.validation DOMAIN PROBLEM PLAN`` (same as ``actmap-validate``)."""

from __future__ import annotations

import sys

from .cli import main

sys.exit(main())
