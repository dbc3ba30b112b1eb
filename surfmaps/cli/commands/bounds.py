"""surfmaps bounds MESH: the silhouette UV bounds (Umin, Umax, Vmin, Vmax), v up."""

import click

from surfmaps.cli.options import INPUT_FILE, resource_options
from surfmaps.cli.output import emit, json_option, reports_errors
from surfmaps.files import resources
from surfmaps.mesh import meshes, silhouette


@click.command(help=(
    "Print the UV bounds (Umin, Umax, Vmin, Vmax; library v-up UVs) that parallax mapping with "
    "silhouettes uses to discard fragments whose shifted UV leaves the surface. Per mesh "
    "(glTF primitive / OBJ group), per material, or per connected UV island (tighter when one "
    "mesh holds several charts). UVs outside [0, 1] (tiling) are reported."))
@click.argument("mesh", type=INPUT_FILE)
@click.option("--per", type=click.Choice(["mesh", "material", "island"]), default="mesh",
              show_default=True, help="What each bounds rectangle covers.")
@resource_options
@json_option
@reports_errors
def command(mesh, per, root, allow_outside_root, as_json):
    policy = resources.policy_for(mesh, root, allow_outside_root)
    found = silhouette.bounds(meshes.load(mesh, policy=policy), per=per)
    lines = [f"{b.name}: u {b.umin:.6g}..{b.umax:.6g}  v {b.vmin:.6g}..{b.vmax:.6g}"
             f"  ({b.triangle_count} triangles)" + ("  [leaves 0..1: tiling]" if b.outside_unit else "")
             for b in found]
    emit({"input": mesh, "per": per, "convention": "v up", "bounds": found}, as_json=as_json,
         human="\n".join(lines))
