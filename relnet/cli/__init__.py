"""The ``relnet`` command line: the parser of every sub-command
(:mod:`~relnet.cli.parsers`), one module of handlers per sub-command, and :func:`main`,
the console entry point, which imports only the command it runs."""
from relnet.cli.main import main
from relnet.cli.parsers import build_parser

__all__ = ["build_parser", "main"]
