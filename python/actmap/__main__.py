"""``python -m actmap``: the same as the ``actmap`` console script."""

from .cli import run

run()
