"""surfmaps tangents MESH -o OUT: per-vertex MikkTSpace-compatible tangents, written with the mesh."""

import click

from surfmaps import meshes, tangents
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors


@click.command(help=(
    "Compute per-vertex tangents (xyz + handedness w) and write the mesh with them "
    "(.glb, .obj, .npz). A normal map only looks right when the renderer rebuilds the same "
    "tangent frames the baker used: these follow MikkTSpace (the Blender/Substance/Unity/Unreal "
    "standard), and vertices on UV mirror lines are split so each side keeps its own handedness."))
@click.argument("mesh", type=click.Path(dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False),
              help="Mesh to write: .glb, .obj (tangents as '#tangent' comments) or .npz.")
@click.option("--mode", type=click.Choice(tangents.MODES), default=tangents.TangentOptions().mode,
              show_default=True,
              help="robust: relative thresholds for degenerate triangles; compat: MikkTSpace's own.")
@json_option
@quiet_option
@reports_errors
def command(mesh, output, mode, as_json, quiet):
    options = tangents.TangentOptions(mode=mode)
    loaded = meshes.load(mesh)
    results = [tangents.with_tangents(item, options) for item in loaded]
    meshes.save([result[0] for result in results], output)
    summaries = []
    for written, report in results:
        log(report.summary(), quiet=quiet or as_json)
        for note in written.notes:
            log(f"  note: {note}", quiet=quiet or as_json)
        summaries.append({**report.as_dict(), "output_vertices": written.vertex_count,
                          "mesh_notes": list(written.notes)})
    log(f"{mesh} → {output}", quiet=quiet or as_json)
    emit({"input": mesh, "output": output, "mode": mode, "meshes": summaries}, as_json=as_json)
