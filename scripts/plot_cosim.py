#!/usr/bin/env python3
"""aerowrench-plot-cosim from the source tree (aerowrench.plot; install it with scripts/install-deps)."""

from aerowrench.plot import main

main()
