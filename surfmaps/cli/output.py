"""How every command talks: results on stdout (``--json``: one JSON document), logs on stderr,
library errors as one line ``surfmaps: <file>: <problem>`` with the error's exit code."""

from __future__ import annotations

import contextlib
import functools
import json
import os
import sys
import warnings

import click

from surfmaps.errors import SurfmapsError
from surfmaps.files.outputs import finite_json

json_option = click.option("--json", "as_json", is_flag=True,
                           help="Print a machine-readable JSON result on stdout.")
quiet_option = click.option("-q", "--quiet", is_flag=True, help="Print nothing on stderr.")


def log(message: str, *, quiet: bool = False) -> None:
    """A human message on stderr."""
    if not quiet:
        click.echo(message, err=True)


def emit(result, *, as_json: bool, human: str | None = None, quiet: bool = False) -> None:
    """The command's result: JSON on stdout with --json, else ``human`` on stdout. The JSON is
    always valid: NaN/Infinity become null, flagged in ``nonfinite_fields``
    (surfmaps.files.outputs.finite_json)."""
    if as_json:
        plain = json.loads(json.dumps(result, default=_jsonable))
        click.echo(json.dumps(finite_json(plain), indent=2, allow_nan=False))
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


@contextlib.contextmanager
def one_line_usage_errors():
    """Click's own errors (a bad option value, a missing argument, an unknown option or
    command) as one line ``surfmaps: <problem>`` and their exit code (2 for usage), like every
    other refusal, instead of click's usage text, hint and "Error:" line. Help requested by
    running a command without arguments is left to click."""
    try:
        yield
    except click.exceptions.NoArgsIsHelpError:
        raise
    except click.ClickException as error:
        fail(" ".join(error.format_message().split()), error.exit_code)


def _first_argument() -> str | None:
    """The command's first positional argument (its input file), to name in a last-resort
    error line."""
    context = click.get_current_context(silent=True)
    if context is None:
        return None
    for parameter in context.command.params:
        if isinstance(parameter, click.Argument):
            value = context.params.get(parameter.name)
            if isinstance(value, (list, tuple)):
                value = value[0] if value else None
            return None if value is None else os.fspath(value)
    return None


def reports_errors(function):
    """Turn a SurfmapsError into one line on stderr and its exit code; so too running out of
    memory and an operating-system error that no library check caught (exit 1, naming the
    command's input). Python warnings (numpy's RuntimeWarnings) never reach stderr: the one
    line is the whole report."""

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                return function(*args, **kwargs)
        except SurfmapsError as error:
            fail(str(error).replace("\n", " "), error.exit_code)
        except MemoryError:
            subject = _first_argument()
            fail(f"{subject + ': ' if subject else ''}out of memory (the input is too large "
                 f"for the memory available)", 1)
        except OSError as error:
            subject = error.filename or _first_argument()
            reason = error.strerror or str(error)
            fail(f"{os.fspath(subject) + ': ' if subject else ''}{reason}", 1)

    return wrapper
