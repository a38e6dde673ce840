"""The command-line tools (pyproject.toml [project.scripts]; scripts/ has a wrapper of each)."""
