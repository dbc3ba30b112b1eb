"""Entry point of the ``surfmaps`` console script.

Every module in surfmaps.cli.commands that defines ``command`` becomes a sub-command, so a new
command is one new file. Modules are imported only when their command runs (or for --help), so
the heavy ones (moderngl for preview) cost nothing elsewhere.
"""

from __future__ import annotations

import importlib
import pkgutil

import click

from surfmaps import __version__
from surfmaps.cli import commands as commands_package
from surfmaps.cli.output import one_line_usage_errors


def _command_modules() -> dict[str, str]:
    names = {}
    for module in pkgutil.iter_modules(commands_package.__path__):
        if not module.name.startswith("_"):
            names[module.name.replace("_", "-")] = f"{commands_package.__name__}.{module.name}"
    return names


class LazyGroup(click.Group):
    """The sub-commands of surfmaps.cli.commands, imported when they run; click's usage errors
    (the group's and every command's) come out as one ``surfmaps:`` line
    (``one_line_usage_errors``)."""

    def make_context(self, info_name, args, parent=None, **extra):
        with one_line_usage_errors():
            return super().make_context(info_name, args, parent, **extra)

    def invoke(self, ctx):
        with one_line_usage_errors():
            return super().invoke(ctx)

    def list_commands(self, ctx):
        return sorted(_command_modules())

    def get_command(self, ctx, name):
        module_name = _command_modules().get(name)
        if module_name is None:
            return None
        return importlib.import_module(module_name).command


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="surfmaps")
def cli():
    """surfmaps: height maps to normal maps, packed textures, tangents and shader-ready assets."""


def main(argv=None):
    cli.main(args=argv, prog_name="surfmaps")


if __name__ == "__main__":
    main()
