"""``python -m drafting`` does what ``monge`` does."""

import sys

from drafting.cli import main

sys.exit(main())
