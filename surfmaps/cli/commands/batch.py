"""surfmaps batch INPUT -o OUTPUT: every height map under a folder to normal (and packed) maps."""

from __future__ import annotations

import json
import sys
import time

import click

from surfmaps import batch
from surfmaps.cli.options import (
    INPUT_FILE,
    bits_option,
    build_normal_options,
    invert_option,
    normal_map_options,
    parse_bits,
    png_level_option,
)
from surfmaps.cli.output import json_option, log, quiet_option, reports_errors


@click.command(help="Convert every height map under INPUT (a folder, or one file) into normal "
                    "maps under OUTPUT, mirroring sub-folders. Height maps are recognised by "
                    f"name ({', '.join(batch.HEIGHT_HINTS)}, optionally followed by a size such "
                    "as _2k) or through material TOMLs. A bad file is reported and the batch goes "
                    "on; the exit code is 1 if any file failed.")
@click.argument("input_path", metavar="INPUT", type=INPUT_FILE)
@click.option("-o", "--output", required=True, type=click.Path(file_okay=False),
              help="Output folder (sub-folders of INPUT are mirrored; the manifest lives here).")
@click.option("--template", default=batch.DEFAULT_TEMPLATE, show_default=True,
              help="Normal map name; fields {stem} (rock_height), {name} (rock), {ext} (png). "
                   "The ending picks the format.")
@click.option("--no-normal", is_flag=True, help="Write no normal map (only --packed-template).")
@click.option("--packed-template", default=None,
              help="Also write a packed RGBA map (normal + height), e.g. '{name}_packed.png'.")
@click.option("--include", multiple=True, metavar="GLOB",
              help="Only paths (relative to INPUT) or names matching GLOB; repeatable.")
@click.option("--exclude", multiple=True, metavar="GLOB",
              help="Skip paths or names matching GLOB; repeatable.")
@click.option("--hint", "hints", multiple=True, metavar="SUFFIX",
              help="Name ending that marks a height map, replacing the defaults; repeatable.")
@click.option("--all-images", is_flag=True,
              help="Treat every image file as a height map (ignore name hints).")
@click.option("--no-materials", is_flag=True, help="Ignore material TOML files.")
@click.option("--only", multiple=True, metavar="RELPATH",
              help="Plan only this file (relative to INPUT), without walking the folder; "
                   "repeatable. What --emit-commands lines use.")
@normal_map_options
@invert_option
@bits_option()
@png_level_option
@click.option("--clean-nonfinite", is_flag=True,
              help="Replace NaN/Inf texels of float inputs instead of failing the file.")
@click.option("-j", "--jobs", type=click.IntRange(min=0), default=0, show_default=True,
              help="Worker processes; 0 = all cores. Never more than the cores, nor than the "
                   "files to convert.")
@click.option("--executor", default=None, metavar="URL",
              help="dask://HOST:PORT: run on a Dask cluster (pip install 'surfmaps[distributed]'); "
                   "workers must see INPUT and OUTPUT at the same paths.")
@click.option("-u", "--update", is_flag=True,
              help="Skip files already converted with the same content and parameters "
                   "(per the manifest in OUTPUT).")
@click.option("--fail-fast", is_flag=True, help="Stop at the first failed file.")
@click.option("-n", "--dry-run", is_flag=True, help="Print the plan; convert and write nothing.")
@click.option("--emit-commands", is_flag=True,
              help="Print one self-contained `surfmaps batch --only …` command per job (for "
                   "render-farm managers or GNU parallel) and convert nothing.")
@json_option
@quiet_option
@reports_errors
def command(input_path, output, template, no_normal, packed_template, include, exclude, hints,
            all_images, no_materials, only, filter_name, scale, depth, texture_size, edges,
            convention, invert, bits, png_level, clean_nonfinite, jobs, executor, update,
            fail_fast, dry_run, emit_commands, as_json, quiet):
    if all_images and hints:
        raise click.UsageError("give --hint or --all-images, not both")
    options = batch.BatchOptions(
        template=None if no_normal else template, packed_template=packed_template,
        include=include, exclude=exclude,
        hints=None if all_images else (tuple(hints) or batch.HEIGHT_HINTS),
        materials=not no_materials,
        normal=build_normal_options(filter_name, scale, depth, texture_size, edges, convention),
        bits=parse_bits(bits), nonfinite="clean" if clean_nonfinite else "reject",
        invert=invert, png_level=png_level)
    plan = batch.plan(input_path, output, options, only=only)
    if emit_commands:
        for line in batch.emit_commands(plan, update=update):
            click.echo(line)
        for problem in plan.problems:
            log(f"surfmaps: {problem.path}: {problem.reason}", quiet=quiet)
        sys.exit(1 if plan.problems else 0)
    if dry_run:
        _print_plan(plan, update=update, as_json=as_json, quiet=quiet)
        sys.exit(1 if plan.problems else 0)

    pool, client = None, None
    if executor:
        pool, client = batch.executor_from_url(executor)
    progress = _Progress(len(plan.jobs) + len(plan.problems),
                         enabled=not (quiet or as_json) and sys.stderr.isatty())

    def on_result(result):
        if as_json:
            click.echo(json.dumps(result.as_dict(), default=str))
        elif result.status == batch.FAILED:
            progress.clear()
            log(f"surfmaps: {result.reason}", quiet=quiet)
        progress.update(result)

    try:
        summary = batch.run(plan, executor=pool, jobs=jobs, update=update, fail_fast=fail_fast,
                            on_result=on_result, compact=not only,
                            lock="shared" if only else "exclusive")
    finally:
        progress.clear()
        if client is not None:
            client.close()
    if as_json:
        click.echo(json.dumps(summary.as_dict(), default=str))
    else:
        log(_summary_line(summary), quiet=quiet)
    sys.exit(summary.exit_code)


def _print_plan(plan, *, update, as_json, quiet):
    manifest = batch.Manifest.load(plan.output_root) if update else None
    todo = 0
    for job in plan.jobs:
        state = manifest.check(job)[0] if manifest is not None else "planned"
        todo += state != "current"
        if as_json:
            click.echo(json.dumps({"type": "plan", "input": job.input, "key": job.key,
                                   "outputs": list(job.outputs), "state": state,
                                   "material": job.material}))
        elif not quiet:
            click.echo(f"{job.key} → {', '.join(job.outputs)}"
                       + (f"  [{state}]" if manifest is not None else ""))
    for problem in plan.problems:
        if as_json:
            click.echo(json.dumps({"type": "problem", **problem.as_dict()}))
        else:
            log(f"surfmaps: {problem.path}: {problem.reason}", quiet=quiet)
    if as_json:
        click.echo(json.dumps({"type": "summary", "planned": len(plan.jobs), "to_do": todo,
                               "problems": len(plan.problems), "ignored": plan.ignored,
                               "dry_run": True}))
    else:
        log(f"{len(plan.jobs)} job(s), {todo} to do, {len(plan.problems)} problem(s), "
            f"{plan.ignored} other file(s) ignored (dry run: nothing written)", quiet=quiet)


def _summary_line(summary) -> str:
    parts = [f"{summary.done} converted", f"{summary.up_to_date} up to date",
             f"{summary.failed} failed"]
    if summary.cancelled:
        parts.append(f"{summary.cancelled} not run")
    text = ", ".join(parts) + f" in {summary.seconds:.1f} s ({summary.bytes / 1e6:.1f} MB written)"
    if summary.interrupted:
        text += "; interrupted: run again with -u to finish"
    elif summary.stopped:
        text += f"; stopped ({summary.stopped})"
    return text


class _Progress:
    """A one-line progress bar on stderr (only on a terminal)."""

    def __init__(self, total: int, *, enabled: bool):
        self.total, self.enabled = total, enabled and total > 0
        self.counts = {batch.DONE: 0, batch.UP_TO_DATE: 0, batch.FAILED: 0, batch.CANCELLED: 0}
        self.started = time.perf_counter()
        self.shown = False

    def update(self, result) -> None:
        self.counts[result.status] = self.counts.get(result.status, 0) + 1
        if not self.enabled:
            return
        finished = sum(self.counts.values())
        width = 30
        filled = int(width * finished / self.total)
        rate = finished / max(time.perf_counter() - self.started, 1e-9)
        sys.stderr.write(
            f"\r[{'#' * filled}{'.' * (width - filled)}] {finished}/{self.total} "
            f"ok {self.counts[batch.DONE]} skip {self.counts[batch.UP_TO_DATE]} "
            f"failed {self.counts[batch.FAILED]}  {rate:.1f} files/s ")
        sys.stderr.flush()
        self.shown = True

    def clear(self) -> None:
        if self.shown:
            sys.stderr.write("\r\x1b[K")
            sys.stderr.flush()
            self.shown = False
