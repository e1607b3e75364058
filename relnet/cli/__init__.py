"""The ``relnet`` command line: one module per sub-command, each adding its parser and
its handler; :func:`main` is the console entry point."""
from relnet.cli.main import build_parser, main

__all__ = ["build_parser", "main"]
