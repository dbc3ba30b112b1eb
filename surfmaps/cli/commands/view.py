"""surfmaps view ASSET: the asset in the user's browser through the three.js plugin."""

from __future__ import annotations

import signal
import time
import webbrowser

import click

from surfmaps.cli.commands.preview import parse_view
from surfmaps.cli.options import resource_options
from surfmaps.cli.output import log, reports_errors
from surfmaps.errors import Terminated, UsageError
from surfmaps.files import resources
from surfmaps.render import asset_preview, browser, three_viewer


@click.command(help="Serve a glTF model (.glb/.gltf) on a local page, 127.0.0.1 only, and open "
                    "it in the browser: three.js with the SURFMAPS_parallax plugin (shipped "
                    "inside surfmaps: no network needed), orbit controls, the key light's "
                    "direction, and per material the method on or off and its step counts. "
                    "Prints the URL on stdout; the page's console warnings and errors go to "
                    "stderr. Ctrl-C (or SIGTERM) stops the server.")
@click.argument("input_path", metavar="ASSET", type=click.Path())
@click.option("--port", type=click.IntRange(0, 65535), default=0, show_default=True,
              help="Port on 127.0.0.1 (0: a free one).")
@click.option("--no-browser", is_flag=True, help="Only serve and print the URL.")
@click.option("--view", "view_angles", default=None,
              help="Start camera ELEVATION,AZIMUTH in degrees [default: 20,30].")
@click.option("-q", "--quiet", is_flag=True, help="Print only the URL.")
@resource_options
@reports_errors
def command(input_path, port, no_browser, view_angles, quiet, root, allow_outside_root):
    if not input_path.lower().endswith((".glb", ".gltf")):
        raise UsageError(f"{input_path}: surfmaps view shows a glTF model (.glb or .gltf)")
    policy = resources.policy_for(input_path, root, allow_outside_root)
    asset = asset_preview.load_gltf_asset(input_path, policy=policy)
    view = parse_view(view_angles) if view_angles else None
    job = three_viewer.job(input_path, asset, "view", views=(view,))

    def report(kind, payload):
        if kind == "log":
            log(f"{input_path}: page {payload.get('level')}: {payload.get('text')}")
        elif kind == "done" and not payload.get("ok"):
            log(f"{input_path}: page failed: {payload.get('error')}")
        elif kind == "done":
            ktx2 = payload.get("texture_images", {}).get("image/ktx2", 0)
            log(f"{input_path}: page ready (three.js r{payload.get('three')}, "
                f"{len(payload.get('materials', []))} material(s) with the plugin"
                + (f", {ktx2} KTX2 texture(s)" if ktx2 else "") + ")", quiet=quiet)

    with browser.PageServer(input_path, job, port=port, on_post=report) as server:
        click.echo(server.url)
        log(f"{input_path}: serving on {server.url} (Ctrl-C stops)", quiet=quiet)
        if not no_browser:
            webbrowser.open(server.url)
        previous = signal.signal(signal.SIGTERM, _terminated)
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:  # Ctrl-C, or SIGTERM as errors.Terminated
            log(f"{input_path}: stopped", quiet=quiet)
        finally:
            signal.signal(signal.SIGTERM, previous)


def _terminated(signum, frame):
    raise Terminated()
