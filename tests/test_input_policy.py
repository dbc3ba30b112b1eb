"""The one resource policy on every path a material or scene names (issue 16 item 1), through
the library (surfmaps.material.inputs) and the real commands (bake, validate, preview, in process).

Each path field × each hostile value: one line, exit 1, and — for the escapes — the very same
line whether the outside target exists or not. ``--allow-outside-root`` accepts the escapes
(not FIFOs or kernel files); ``--root`` widens the root."""

from __future__ import annotations

import os
import shutil

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import ResourceError, SurfmapsError
from surfmaps.files import images, resources
from surfmaps.material import inputs

#: (field, TOML text with {value}, a valid outside target's file name, how to make it)
FIELDS = {
    "height_map": ('method = "pom"\nheight_map = "{value}"\n', "secret_height.png"),
    "base_color_map": ('method = "phong"\nbase_color_map = "{value}"\n', "secret_color.png"),
    "normal_map": ('method = "normal"\nnormal_map = "{value}"\n', "secret_normal.png"),
    "source": ('[materials.m]\nmethod = "phong"\n[[meshes]]\nsource = "{value}"\n'
               'material = "m"\n', "secret.obj"),
    "file": ('[materials.m]\nfile = "{value}"\n[[meshes]]\nsource = "quad"\nmaterial = "m"\n',
             "secret.toml"),
}
IS_SCENE = {"source", "file"}
ESCAPES = ("absolute", "dotdot", "symlink")


def _make_target(path, name):
    if name.endswith(".png"):
        pixels = np.full((8, 8, 3), 0.5, np.float32) if "height" not in name else \
            np.linspace(0, 1, 64, dtype=np.float32).reshape(8, 8)
        images.write_image(path, pixels, bits=8)
    elif name.endswith(".obj"):
        path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
                        "f 1/1/1 2/2/1 3/3/1\n")
    else:
        path.write_text('method = "phong"\n')


@pytest.fixture
def tree(tmp_path, monkeypatch):
    """base/root (the working directory) and base/outside (valid targets of every field)."""
    root, outside = tmp_path / "root", tmp_path / "outside"
    root.mkdir()
    outside.mkdir()
    for _, name in FIELDS.values():
        _make_target(outside / name, name)
    monkeypatch.chdir(root)
    return root, outside


def _value(case, root, outside, name):
    if case == "absolute":
        return str(outside / name)
    if case == "dotdot":
        return f"../outside/{name}"
    if case == "symlink":
        link = root / f"link_{name}"
        if not os.path.lexists(link):
            link.symlink_to(outside / name)
        return link.name
    if case == "fifo":
        fifo = root / f"fifo_{name}"
        if not os.path.exists(fifo):
            os.mkfifo(fifo)
        return fifo.name
    assert case == "proc"
    return "/proc/self/environ"


def _write_input(root, field, value):
    text, _ = FIELDS[field]
    path = root / ("scene.toml" if field in IS_SCENE else "material.toml")
    path.write_text(text.format(value=value))
    return path


def _argv(command, path, field, *extra):
    mesh = [] if field in IS_SCENE else ["--mesh", "quad"]
    if command == "bake":
        return ["bake", path.name, "-o", "out", "--no-validate", *mesh, *extra]
    if command == "preview":
        return ["preview", path.name, "-o", "out.png", *extra]
    return ["validate", path.name, *extra]


def _run(argv):
    result = CliRunner().invoke(cli, argv)
    assert isinstance(result.exception, (SystemExit, type(None))), result.exception
    return result


def _one_line(result):
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("surfmaps: "), result.stderr
    return lines[0]


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("case", ESCAPES)
def test_escapes_are_refused_alike_whether_the_target_exists(tree, field, case):
    root, outside = tree
    name = FIELDS[field][1]
    path = _write_input(root, field, _value(case, root, outside, name))
    with pytest.raises(ResourceError, match="refers outside the root"):
        inputs.load_bake_input(str(path), None if field in IS_SCENE else "quad")
    present = _run(_argv("bake", path, field))
    assert present.exit_code == 1
    line = _one_line(present)
    assert "refers outside the root" in line and field in line
    (outside / name).unlink()  # the very same reference to a file that does not exist
    absent = _run(_argv("bake", path, field))
    assert absent.exit_code == 1 and _one_line(absent) == line
    assert not (root / "out").exists()


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("case", ("fifo", "proc"))
def test_fifos_and_kernel_files_are_refused_even_when_trusted(tree, field, case):
    root, outside = tree
    path = _write_input(root, field, _value(case, root, outside, FIELDS[field][1]))
    for extra in ((), ("--allow-outside-root",)):
        result = _run(_argv("bake", path, field, *extra))
        assert result.exit_code == 1
        line = _one_line(result)
        assert ("not a regular file" in line) or (case == "proc" and not extra
                                                  and "refers outside the root" in line), line
        assert "SURFMAPS" not in line and "PATH=" not in line  # no byte of the target echoed
    assert not (root / "out").exists()


@pytest.mark.parametrize("command", ("validate", "preview"))
@pytest.mark.parametrize("field", ("height_map", "file"))
def test_validate_and_preview_refuse_before_rendering(tree, command, field):
    root, outside = tree
    path = _write_input(root, field, _value("dotdot", root, outside, FIELDS[field][1]))
    result = _run(_argv(command, path, field))
    assert result.exit_code == 1
    assert "refers outside the root" in _one_line(result)
    assert not (root / "out.png").exists()


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("case", ESCAPES)
def test_allow_outside_root_accepts_the_escapes(tree, field, case):
    root, outside = tree
    name = FIELDS[field][1]
    path = _write_input(root, field, _value(case, root, outside, name))
    policy = resources.policy_for(path, allow_outside=True)
    scene = inputs.load_bake_input(str(path), None if field in IS_SCENE else "quad", policy)
    material = next(iter(scene.materials.values()))
    if field == "file":  # the outside material file was read: its method, not the default
        assert material.method == "phong"
        return
    named = {"height_map": material.height_map, "base_color_map": material.base_color_map,
             "normal_map": material.normal_map, "source": scene.meshes[0].source}[field]
    assert os.path.samefile(named, outside / name)


@pytest.mark.parametrize("field", FIELDS)
def test_root_widens_the_root(tree, field):
    root, outside = tree
    name = FIELDS[field][1]
    path = _write_input(root, field, f"../outside/{name}")
    policy = resources.policy_for(path, root=root.parent)
    scene = inputs.load_bake_input(str(path), None if field in IS_SCENE else "quad", policy)
    assert scene.meshes
    # and the real command: bake with --root writes the asset (lighting-only fields bake fast)
    if field in ("source", "file", "base_color_map"):
        result = _run(_argv("bake", path, field, "--root", str(root.parent)))
        assert result.exit_code == 0, result.stderr
        assert (root / "out" / f"{path.stem}.glb").is_file()


def test_nested_material_file_uses_the_scenes_policy(tree):
    """A material file inside the root whose own map escapes is refused (the scene's policy
    travels into it), and with the root widened it is read."""
    root, outside = tree
    (root / "mat.toml").write_text('method = "pom"\nheight_map = "../outside/secret_height.png"\n')
    path = _write_input(root, "file", "mat.toml")
    with pytest.raises(ResourceError, match=r"mat\.toml: height_map .*refers outside the root"):
        inputs.load_bake_input(str(path))
    scene = inputs.load_bake_input(str(path), policy=resources.policy_for(path,
                                                                          root=root.parent))
    assert os.path.samefile(scene.materials["m"].height_map, outside / "secret_height.png")


def test_root_defaults_to_the_inputs_folder_outside_the_working_directory(tree, tmp_path):
    """Run from elsewhere: the root is the input's own folder, so ../ is refused there too,
    while a path inside that folder is read."""
    root, outside = tree
    (tmp_path / "elsewhere").mkdir()
    os.chdir(tmp_path / "elsewhere")  # a working directory that does not hold the input
    path = _write_input(root, "height_map", "../outside/secret_height.png")
    with pytest.raises(ResourceError, match="refers outside the root"):
        inputs.load_bake_input(str(path), "quad")
    shutil.copy(outside / "secret_height.png", root / "h.png")
    path = _write_input(root, "height_map", "h.png")
    assert inputs.load_bake_input(str(path), "quad").meshes


def test_fifo_named_as_the_input_does_not_hang(tree):
    """toml_is_scene and the loaders read the named TOML bounded and non-blocking."""
    root, _ = tree
    os.mkfifo(root / "pipe.toml")
    assert inputs.toml_is_scene(root / "pipe.toml") is None
    with pytest.raises(SurfmapsError, match="not a regular file"):
        inputs.load_bake_input(str(root / "pipe.toml"))


def test_a_mesh_named_on_the_command_line_keeps_its_own_buffers(tree):
    """``bake mat.toml --mesh /elsewhere/m.gltf``: the named mesh is the user's choice, so its
    .bin beside it is read (its own folder is its root), while a scene inside the root still
    cannot reach it."""
    from surfmaps.mesh import meshes, primitives

    root, outside = tree
    meshes.save([primitives.BUILDERS["quad"]()], outside / "m.gltf")
    assert (outside / "m.bin").is_file()
    material = _write_input(root, "base_color_map", "c.png")
    shutil.copy(outside / "secret_color.png", root / "c.png")
    result = _run(["bake", material.name, "--mesh", str(outside / "m.gltf"), "-o", "out",
                   "--no-validate"])
    assert result.exit_code == 0, result.stderr
    assert (root / "out" / "material.glb").is_file()
    scene = _write_input(root, "source", str(outside / "m.gltf"))
    assert "refers outside the root" in _one_line(_run(_argv("bake", scene, "source")))
