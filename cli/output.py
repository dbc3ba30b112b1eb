"""How every command talks: results on stdout (``--json``: one JSON document), logs on stderr,
library errors as one line ``surfmaps: <file>: <problem>`` with the error's exit code."""

from __future__ import annotations

import functools
import json
import sys

import click

from surfmaps.errors import SurfmapsError

json_option = click.option("--json", "as_json", is_flag=True,
                           help="Print a machine-readable JSON result on stdout.")
quiet_option = click.option("-q", "--quiet", is_flag=True, help="Print nothing on stderr.")


def log(message: str, *, quiet: bool = False) -> None:
    """A human message on stderr."""
    if not quiet:
        click.echo(message, err=True)


def emit(result, *, as_json: bool, human: str | None = None, quiet: bool = False) -> None:
    """The command's result: JSON on stdout with --json, else ``human`` on stdout."""
    if as_json:
        click.echo(json.dumps(result, indent=2, default=_jsonable))
    elif human is not None and not quiet:
        click.echo(human)


def quantization_table(quantization: dict | None) -> str:
    """The quantisation report of a conversion (``--report-error``) as a short table."""
    if quantization is None:
        return "quantisation error: none (float output keeps the computed values)"
    bits = quantization["bits"]
    lines = [f"quantisation error ({bits}-bit codes)",
             f"  normal angle  max {quantization['max_normal_error_deg']:.4g}°  "
             f"mean {quantization['mean_normal_error_deg']:.4g}°"]
    height = quantization.get("max_height_error")
    if height is not None:
        lines.append(f"  height        max {height:.3g}  ({height * ((1 << bits) - 1):.2f} codes)")
    return "\n".join(lines)


def _jsonable(value):
    if hasattr(value, "as_dict"):
        return value.as_dict()
    if hasattr(value, "tolist"):
        return value.tolist()
    return str(value)


def fail(message: str, code: int) -> None:
    click.echo(f"surfmaps: {message}", err=True)
    sys.exit(code)


def reports_errors(function):
    """Turn a SurfmapsError into one line on stderr and its exit code."""

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except SurfmapsError as error:
            fail(str(error).replace("\n", " "), error.exit_code)

    return wrapper
