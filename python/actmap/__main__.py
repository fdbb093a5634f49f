"""``python -m actmap``: the same as the ``actmap`` console script."""

import sys

from .cli import main

sys.exit(main())
