"""``python -m odgpf_sumo``: the command line, as ``odgpf-sumo``."""

import sys

from odgpf_sumo.cli.main import main

if __name__ == "__main__":
    sys.exit(main())
