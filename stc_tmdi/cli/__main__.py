"""``python3 -m stc_tmdi.cli``: the stc-tmdi command."""
import sys

from . import main

sys.exit(main())
