#!/usr/bin/env python3
"""Run the paper's ODG-PF obstacle-avoidance scenario in SUMO: python run_scenario.py NETWORK_DIR."""

import sys

from odgpf_sumo.cli.main import main

if __name__ == "__main__":
    sys.exit(main())
