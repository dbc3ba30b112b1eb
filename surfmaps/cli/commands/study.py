"""surfmaps study -o DIR [--quick]: error against cost of every parallax method, measured
against the exact ground truth; writes report.json, report.md and Pareto plots into DIR."""

import os
from dataclasses import replace

import click

from surfmaps.batch.scheduler import EXIT_CODES, Interruptions, kill_workers, worker_pool
from surfmaps.cli.output import emit, fail, json_option, log, quiet_option, reports_errors
from surfmaps.files import outputs
from surfmaps.render.context import get_context
from surfmaps.study import report as report_module
from surfmaps.study import runner


@click.command(help="Measure every parallax method's UV error (texels) against the exact "
                    "first hit of the bilinear height field the renderer samples, next to its "
                    "fetch count, over height fields x views x scales. The thesis measured "
                    "only speed; a fixed step budget that is fast can still land tens of "
                    "texels off at grazing views, and this shows where. Writes report.json, "
                    "report.md and pareto_*.png into DIR only.")
@click.option("-o", "--output", required=True, type=click.Path(file_okay=False),
              help="Folder for report.json, report.md and the plots (created if missing).")
@click.option("--quick", is_flag=True,
              help="Small grid (256² maps, 32² rays, 5 fields + 1 sample, elevations "
                   "45/10/5/2/1° × azimuths 0/45°, scale 0.05): under a minute.")
@click.option("--size", type=click.IntRange(4, 4096), default=None,
              help="Map size N (N×N texels); default 256, with or without --quick.")
@click.option("--rays", type=click.IntRange(8, 1024), default=None,
              help="Entry grid side (rays per view = rays², one jittered ray per grid cell); "
                   "default 64, or 32 with --quick.")
@click.option("--seed", type=int, default=None,
              help="Seed of the jittered entry points (recorded in report.json); default 0.")
@click.option("-j", "--jobs", type=click.IntRange(1, 64), default=1, show_default=True,
              help="Worker processes (one (field, scale) task each); capped at the number of "
                   "tasks and of cores.")
@click.option("--no-plots", is_flag=True, help="Skip the PNG Pareto plots.")
@click.option("--glsl", is_flag=True,
              help="Also run the shaders' study mode (OpenGL 3.3 needed; exit 3 without) and "
                   "compare it with the CPU reference pixel by pixel.")
@json_option
@quiet_option
@reports_errors
def command(output, quick, size, rays, seed, jobs, no_plots, glsl, as_json, quiet):
    outputs.check_output_folder(output)  # before minutes of computing, not after
    options = runner.quick_options() if quick else runner.full_options()
    if size is not None:
        options = replace(options, size=size)
    if rays is not None:
        options = replace(options, rays=(rays, rays))
    if seed is not None:
        options = replace(options, seed=seed)
    if glsl:
        get_context()  # no OpenGL: RenderUnavailableError (exit 3) before the long CPU part
        options = replace(options, glsl=True)

    def progress(done, total, name):
        log(f"[{done}/{total}] {name}", quiet=quiet or as_json)

    # never more workers than tasks or cores: -j 64 on 2 cores would only add memory and startup
    jobs = min(jobs, len(runner.tasks(options)), os.cpu_count() or 1)
    # Ctrl-C and SIGTERM stop it anywhere (nothing is written until the end; a half-written
    # report's temporaries go with the exception) and end the workers at once; the workers are
    # batch's: they die with this process and let go of its pipes.
    with Interruptions() as interruptions:
        try:
            result, paths = _run(options, jobs, progress, output, no_plots)
        except KeyboardInterrupt:
            fail(f"{output}: study interrupted ({interruptions.signal or 'SIGINT'}); no report "
                 f"written", EXIT_CODES[interruptions.signal or "SIGINT"])
    failed = [case["name"] for case in result["stiff"] if not case["passed"]]
    nonfinite = (sum(row["nonfinite"] for row in result["rows"])
                 + sum(row.get("gl_nonfinite", 0) for row in result["glsl"]))
    log(f"study → {os.path.join(output, 'report.md')} ({len(result['rows'])} rows, "
        f"{result['elapsed_s']:.0f} s)", quiet=quiet or as_json)
    summary = {"output": output, "files": paths, "rows": len(result["rows"]),
               "elapsed_s": result["elapsed_s"], "nonfinite": nonfinite,
               "stiff_failed": failed}
    emit(summary, as_json=as_json,
         human=None if not failed and not nonfinite else
         f"stiff cases failed: {', '.join(failed) or 'none'}; non-finite values: {nonfinite}")
    if failed or nonfinite:
        raise SystemExit(1)


def _run(options, jobs, progress, output, no_plots):
    """The study on ``jobs`` workers (batch's pool, killed at once when interrupted), then its
    report: (result, paths written)."""
    if jobs > 1:
        pool = worker_pool(jobs)
        try:
            result = runner.run(options, executor=pool, progress=progress)
        except BaseException:
            kill_workers(pool)
            raise
        pool.shutdown(wait=True)
    else:
        result = runner.run(options, progress=progress)
    return result, report_module.write(result, output, plots=not no_plots)
