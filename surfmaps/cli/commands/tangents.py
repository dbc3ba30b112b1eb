"""surfmaps tangents MESH -o OUT: per-vertex MikkTSpace-compatible tangents, written with the mesh.

glTF in and glTF out edits the user's document (surfmaps.gltf.edit with
surfmaps.mesh.gltf_tangents): only TANGENT (and, at split vertices, the primitive's vertex data)
changes. Other combinations go through
surfmaps.mesh.meshes (bare geometry: .obj, .npz, or .glb from OBJ/PLY/.npz)."""

import os

import click

from surfmaps.cli.options import INPUT_FILE, OUTPUT_FILE, resource_options
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors
from surfmaps.errors import UsageError
from surfmaps.files import resources
from surfmaps.gltf import edit
from surfmaps.mesh import gltf_tangents, meshes, tangents

_GLTF = (".glb", ".gltf")
_OUTPUTS = (".glb", ".gltf", ".obj", ".npz")


@click.command(help=(
    "Compute per-vertex tangents (xyz + handedness w) and write the mesh with them "
    "(.glb, .gltf, .obj, .npz). A normal map only looks right when the renderer rebuilds the "
    "same tangent frames the baker used: these follow MikkTSpace (the Blender/Substance/Unity/"
    "Unreal standard), and vertices on UV mirror lines are split so each side keeps its own "
    "handedness. glTF to glTF keeps everything else in the file (materials, textures, nodes, "
    "skins, animations, extensions); each primitive's tangents follow the UV set (and "
    "KHR_texture_transform) its normal texture uses."))
@click.argument("mesh", type=INPUT_FILE)
@click.option("-o", "--output", required=True, type=OUTPUT_FILE,
              help="Mesh to write: .glb, .gltf (+ .bin), .obj (tangents as '#tangent' comments) "
                   "or .npz.")
@click.option("--mode", type=click.Choice(tangents.MODES), default=tangents.TangentOptions().mode,
              show_default=True,
              help="mikktspace (default): MikkTSpace rule for rule, what normal maps are baked "
                   "against; robust: relative degenerate-triangle thresholds, for maps not "
                   "baked with MikkTSpace.")
@click.option("--all", "all_primitives", is_flag=True,
              help="glTF: also give TANGENT to primitives whose material has no normal texture "
                   "(from TEXCOORD_0); by default they get none, since nothing reads it.")
@click.option("--overwrite", is_flag=True,
              help="glTF: replace authored TANGENT. By default it is kept; the report compares it "
                   "with the recomputed tangents either way.")
@resource_options
@json_option
@quiet_option
@reports_errors
def command(mesh, output, mode, all_primitives, overwrite, root, allow_outside_root, as_json, quiet):
    options = tangents.TangentOptions(mode=mode)
    out_ext = os.path.splitext(output)[1].lower()
    if out_ext not in _OUTPUTS:
        raise UsageError(f"unsupported output format '{out_ext or output}' (expected one of "
                         f"{', '.join(_OUTPUTS)})", path=output)
    policy = resources.policy_for(mesh, root, allow_outside_root)
    silent = quiet or as_json
    if os.path.splitext(mesh)[1].lower() in _GLTF and out_ext in _GLTF:
        (results,), _written = edit.edit_file(
            mesh, output, [lambda document: gltf_tangents.add_tangents(
                document, options, all_primitives=all_primitives, overwrite=overwrite)],
            policy=policy)
        for result in results:
            if result.status != "skipped":
                log(result.summary(), quiet=silent)
            for note in result.notes:
                log(f"  note: {note}", quiet=silent)
        for labels, reason in gltf_tangents.skipped_by_reason(results):
            log(f"{labels}: skipped ({reason})", quiet=silent)
        if any("no normal texture" in r.reason for r in results):
            log("  (--all gives TANGENT to primitives without a normal texture)", quiet=silent)
        if not any(r.status in ("computed", "replaced") for r in results):
            log("no TANGENT written: the output differs from the input only in layout",
                quiet=silent)
        log(f"{mesh} → {output}", quiet=silent)
        emit({"input": mesh, "output": output, "mode": mode,
              "meshes": [r.as_dict() for r in results]}, as_json=as_json)
        return
    loaded = meshes.load(mesh, policy=policy)
    results = [tangents.with_tangents(item, options) for item in loaded]
    meshes.save([result[0] for result in results], output)
    summaries = []
    for written, report in results:
        log(report.summary(), quiet=silent)
        for note in written.notes:
            log(f"  note: {note}", quiet=silent)
        summaries.append({**report.as_dict(), "status": "computed",
                          "output_vertices": written.vertex_count,
                          "mesh_notes": list(written.notes)})
    log(f"{mesh} → {output}", quiet=silent)
    emit({"input": mesh, "output": output, "mode": mode, "meshes": summaries}, as_json=as_json)
