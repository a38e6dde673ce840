"""Python helpers of aerowrench's scripts: run metrics and sweeps over the bundled master."""
