#!/usr/bin/env python3
"""aerowrench-summarise-studies from the source tree (aerowrench.cli.summarise_studies; install it with scripts/install-deps)."""

from aerowrench.cli.summarise_studies import main

main()
