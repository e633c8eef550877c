"""``python -m plates`` does what ``monge`` does."""

import sys

from plates.cli import main

sys.exit(main())
