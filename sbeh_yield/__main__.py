"""``python -m sbeh_yield``: the ``sbeh-yield`` command line."""

from sbeh_yield.cli.main import command_line

command_line()
