"""Every hostile or broken input through the real CLI (a subprocess, as a build service runs it).

The contract (docs/hostile-input.md): the command returns within HANG_SECONDS; a refusal is one
stderr line ``surfmaps: …`` and exit 1 (2 for options), with no traceback; nothing under the
output folder holds bytes of a file outside the root; no hidden temporary is left behind; and
when an extreme-value case succeeds, the normals it wrote are finite and unit length.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hostile_corpus
from hostile_corpus import CANARY

#: A command that has not answered by then is taken as hanging (the slowest honest refusal
#: here, the PNG bomb, reads only the header: well under a second).
HANG_SECONDS = 60

pytestmark = pytest.mark.slow  # 34 real subprocesses


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    base = tmp_path_factory.mktemp("hostile")
    return base, {case.name: case for case in hostile_corpus.build_cases(base)}


def case_names():
    import tempfile

    with tempfile.TemporaryDirectory() as scratch:
        return [case.name for case in hostile_corpus.build_cases(Path(scratch))]


def run_cli(argv, cwd):
    environment = dict(os.environ, PYTHONUNBUFFERED="1")
    command = [sys.executable, "-c", "from surfmaps.cli.main import main; main()", *argv]
    return subprocess.run(command, cwd=cwd, capture_output=True, timeout=HANG_SECONDS,
                          stdin=subprocess.DEVNULL, env=environment)


def files_under(folder: Path):
    return [path for path in folder.rglob("*") if path.is_file() and not path.is_symlink()]


@pytest.mark.parametrize("name", case_names())
def test_hostile_input_is_refused_cleanly(corpus, name):
    base, cases = corpus
    case = cases[name]
    root = base / "root"
    try:
        result = run_cli(case.argv, root)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{name}: no answer within {HANG_SECONDS} s (hang)")
    stderr = result.stderr.decode("utf-8", "replace")
    assert result.returncode in case.exit_codes, (name, result.returncode, stderr)
    assert "Traceback" not in stderr, stderr
    if result.returncode != 0:
        lines = [line for line in stderr.splitlines() if line.strip()]
        if case.batch:  # one line per refused entry, the good entries converted, a summary
            refusals = [line for line in lines if line.startswith("surfmaps: ")]
            assert len(refusals) == 1 and len(lines) == 2 and "1 converted" in lines[-1], lines
        else:
            assert len(lines) == 1 and lines[0].startswith("surfmaps: "), lines
        for output in case.outputs:
            target = root / output
            assert not target.is_file() and not (target.is_dir() and files_under(target)), \
                f"{name}: refused but wrote {output}"
    for path in files_under(root / "out"):
        assert CANARY not in path.read_bytes(), f"{name}: {path} holds bytes from outside the root"
        assert not (path.name.startswith(".") and ".tmp" in path.name), \
            f"{name}: temporary {path} left behind"
    for word in ("SURFMAPS-CANARY",):
        assert word not in stderr + result.stdout.decode("utf-8", "replace")
    if result.returncode == 0 and case.check_normals:
        from surfmaps.files import images

        written = images.read_image(root / case.check_normals, nonfinite="clean").pixels
        assert np.isfinite(written).all()
        vectors = written[..., :3].astype(np.float64) * 2 - 1
        lengths = np.linalg.norm(vectors, axis=-1)
        # 8-bit codes move each component by up to 1/255: |n| within 1 ± 0.007; float exact.
        tolerance = 1e-5 if written.dtype == np.float32 and case.check_normals.endswith(".exr") \
            else 0.007
        assert np.abs(lengths - 1).max() <= tolerance, f"{name}: non-unit normals written"


def test_refusals_do_not_tell_whether_an_outside_file_exists(corpus):
    """An escape to a file that exists and one that does not get the same message."""
    base, _ = corpus
    root = base / "root"
    length = len(hostile_corpus.triangle_blob()) + len(CANARY)
    hostile_corpus.triangle_gltf(root / "probe_present.gltf",
                                 buffer_uri="../outside/secret.bin", byte_length=length)
    hostile_corpus.triangle_gltf(root / "probe_absent.gltf",
                                 buffer_uri="../outside/no_such_file.bin", byte_length=length)
    present = run_cli(["bounds", "probe_present.gltf"], root)
    absent = run_cli(["bounds", "probe_absent.gltf"], root)
    assert present.returncode == absent.returncode == 1
    normalise = lambda run: run.stderr.decode().replace("present", "X").replace(  # noqa: E731
        "absent", "X").replace("secret.bin", "F").replace("no_such_file.bin", "F")
    assert normalise(present) == normalise(absent)


@pytest.fixture(scope="module")
def baked_osgt(tmp_path_factory):
    """A surfmaps .osgt baked in ``root`` (its texture under root/baked/textures), and a
    folder outside the root with a texture, and a FIFO that anything opening it would hang on."""
    base = tmp_path_factory.mktemp("osgt")
    root, outside = base / "root", base / "outside"
    root.mkdir()
    outside.mkdir()
    hostile_corpus.height_png(root / "h_height.png")
    hostile_corpus.material_toml(root / "m.toml", "h_height.png")
    bake = run_cli(["bake", "m.toml", "-o", "baked", "--format", "osgt", "--no-validate",
                    "--mesh", "quad", "-q"], root)
    assert bake.returncode == 0, bake.stderr
    hostile_corpus.png_with_canary(outside / "secret.png")
    os.mkfifo(outside / "pipe.png")
    return root, outside


@pytest.mark.parametrize("file_name", ["../../outside/secret.png", "ABSOLUTE",
                                       "../../outside/absent.png", "../../outside/pipe.png",
                                       "../h_height.png/../../outside/secret.png"])
def test_osgt_texture_file_names_outside_the_root_are_refused_unread(baked_osgt, file_name):
    """An .osgt texture's FileName goes through the resource policy like a glTF image URI: an
    escape is refused in one line, the same whether the target exists, is absent or is a FIFO
    (opened, it would hang), and no picture is written."""
    root, outside = baked_osgt
    file_name = str(outside / "secret.png") if file_name == "ABSOLUTE" else file_name
    text = (root / "baked/m.osgt").read_text()
    assert text.count('FileName "textures/h_normal.png"') == 1
    evil = root / "baked" / "evil.osgt"
    evil.write_text(text.replace('"textures/h_normal.png"', f'"{file_name}"'))
    try:
        result = run_cli(["preview", "baked/evil.osgt", "-o", "picture.png"], root)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{file_name}: opened the FIFO outside the root (hang)")
    lines = result.stderr.decode().splitlines()
    assert result.returncode == 1 and len(lines) == 1, lines
    assert lines[0] == (f"surfmaps: baked/evil.osgt: quad: texture unit 0 FileName "
                        f"'{file_name}': refers outside the root (nothing outside the input "
                        f"folder is read)")
    assert not (root / "picture.png").exists()


def test_osgt_texture_inside_the_root_that_is_missing_or_a_fifo_is_one_line(baked_osgt):
    """Inside the root, existence is the user's business: "not found"; a FIFO is "not a
    regular file" and is never opened."""
    root, _ = baked_osgt
    os.mkfifo(root / "baked" / "fifo.png")
    text = (root / "baked/m.osgt").read_text()
    for name, words in (("textures/none.png", "not found"), ("fifo.png", "not a regular file")):
        (root / "baked" / "evil.osgt").write_text(
            text.replace('"textures/h_normal.png"', f'"{name}"'))
        result = run_cli(["preview", "baked/evil.osgt", "-o", "picture.png"], root)
        lines = result.stderr.decode().splitlines()
        assert result.returncode == 1 and len(lines) == 1 and lines[0].endswith(words), lines


# --- outputs that are not regular files (issue 21.3) ------------------------------------------

def _make_special(path: Path, kind: str) -> None:
    """A FIFO, a character device (a copy of /dev/null's numbers), a socket, or a link to a
    FIFO at ``path``; skips where this machine does not let the test make it."""
    import socket
    import stat

    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "device":
        try:
            os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(1, 3))
        except PermissionError:
            pytest.skip("cannot make a device node here (needs CAP_MKNOD)")
    elif kind == "socket":
        server = socket.socket(socket.AF_UNIX)
        server.bind(str(path))
        server.close()
    else:
        os.mkfifo(path.with_name("target_fifo"))
        path.symlink_to("target_fifo")


def _kind(path: Path) -> int:
    import stat

    return stat.S_IFMT(os.stat(path).st_mode)


@pytest.mark.parametrize("kind", ["fifo", "device", "socket", "link-to-fifo"])
@pytest.mark.parametrize("command", ["normal", "tangents-gltf", "tangents-bin", "bake-texture"])
def test_outputs_that_exist_and_are_not_regular_files_are_never_replaced(tmp_path, kind, command):
    """A device node, FIFO or socket named as an output (or behind a link) is refused in one
    line before anything is written: it is still there, of its kind, and no temporary is left."""
    root = tmp_path
    hostile_corpus.height_png(root / "h_height.png")
    hostile_corpus.material_toml(root / "m.toml", "h_height.png")
    hostile_corpus.triangle_gltf(root / "t.gltf")
    (root / "out/textures").mkdir(parents=True)
    special, argv = {
        "normal": ("out/n.png", ["normal", "h_height.png", "-o", "out/n.png"]),
        "tangents-gltf": ("out/t.gltf", ["tangents", "t.gltf", "-o", "out/t.gltf"]),
        "tangents-bin": ("out/t.bin", ["tangents", "t.gltf", "-o", "out/t.gltf"]),
        "bake-texture": ("out/textures/h_normal.png",
                         ["bake", "m.toml", "-o", "out", "--no-validate", "--mesh", "quad"]),
    }[command]
    _make_special(root / special, kind)
    before = _kind(root / special)
    try:
        result = run_cli(argv, root)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{command} onto a {kind}: opened it (hang)")
    lines = result.stderr.decode().splitlines()
    assert result.returncode == 1 and len(lines) == 1, lines
    assert lines[0].startswith("surfmaps: ") and "not a regular file" in lines[0], lines
    assert _kind(root / special) == before
    left = [p.name for p in (root / "out").rglob("*")
            if p.name.startswith(".") or p.suffix == ".tmp" or ".tmp." in p.name]
    assert not left, left
    if command != "bake-texture":
        assert {p.name for p in (root / "out").iterdir()} <= {"textures", "target_fifo",
                                                               Path(special).name}


def test_a_link_to_a_regular_file_is_still_replaced(tmp_path):
    """As before: a link to a regular file is replaced by the new file (the link's target is
    left as it was)."""
    hostile_corpus.height_png(tmp_path / "h_height.png")
    (tmp_path / "old.png").write_bytes(b"old")
    (tmp_path / "n.png").symlink_to("old.png")
    result = run_cli(["normal", "h_height.png", "-o", "n.png"], tmp_path)
    assert result.returncode == 0, result.stderr
    assert not (tmp_path / "n.png").is_symlink() and (tmp_path / "old.png").read_bytes() == b"old"
    assert (tmp_path / "n.png").read_bytes().startswith(b"\x89PNG")


# --- links out of the output folder (issue 21.2) ----------------------------------------------

def _textured_gltf(folder: Path) -> None:
    """t.gltf with an external image textures/a.png (a material's normalTexture)."""
    (folder / "textures").mkdir(parents=True)
    hostile_corpus.height_png(folder / "textures" / "a.png")

    def add_image(document):
        document.update(images=[{"uri": "textures/a.png"}], textures=[{"source": 0}],
                        materials=[{"normalTexture": {"index": 0}}])
        document["meshes"][0]["primitives"][0]["material"] = 0

    hostile_corpus.triangle_gltf(folder / "t.gltf", mutate=add_image)


@pytest.mark.parametrize("command", ["bake", "tangents"])
def test_a_sub_folder_of_the_output_that_links_out_is_refused(tmp_path, command):
    """``bake -o out`` / ``tangents t.gltf -o out/t.gltf`` with out/textures a link to a folder
    elsewhere: one line, nothing written there or anywhere in out."""
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    hostile_corpus.height_png(tmp_path / "h_height.png")
    hostile_corpus.material_toml(tmp_path / "m.toml", "h_height.png")
    _textured_gltf(tmp_path / "in")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "textures").symlink_to(elsewhere)
    argv = (["bake", "m.toml", "-o", "out", "--no-validate", "--mesh", "quad"]
            if command == "bake" else ["tangents", "in/t.gltf", "-o", "out/t.gltf"])
    result = run_cli(argv, tmp_path)
    lines = result.stderr.decode().splitlines()
    assert result.returncode == 1 and len(lines) == 1, lines
    assert lines[0].endswith(": textures is a link that leads out of the output folder; "
                             "nothing is written through it"), lines
    assert not list(elsewhere.iterdir())
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["textures"]


def test_a_sub_folder_link_that_stays_inside_the_output_is_written_through(tmp_path):
    hostile_corpus.height_png(tmp_path / "h_height.png")
    hostile_corpus.material_toml(tmp_path / "m.toml", "h_height.png")
    (tmp_path / "out" / "kept").mkdir(parents=True)
    (tmp_path / "out" / "textures").symlink_to("kept")
    result = run_cli(["bake", "m.toml", "-o", "out", "--no-validate", "--mesh", "quad"],
                     tmp_path)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "out" / "kept" / "h_normal.png").is_file()


# --- written URIs never collide (issue 21.10) -------------------------------------------------

def _gltf_with_image(path: Path, image_name: str) -> bytes:
    """A one-triangle .gltf whose normalTexture is the PNG ``image_name`` beside it; returns
    the PNG's bytes."""
    hostile_corpus.height_png(path.parent / image_name)

    def add_image(document):
        document.update(images=[{"uri": image_name, "mimeType": "image/png"}],
                        textures=[{"source": 0}], materials=[{"normalTexture": {"index": 0}}])
        document["meshes"][0]["primitives"][0]["material"] = 0

    hostile_corpus.triangle_gltf(path, mutate=add_image)
    return (path.parent / image_name).read_bytes()


@pytest.mark.parametrize("image_name, output", [("y.bin", "out/y.gltf"), ("y.gltf", "out/y.gltf"),
                                                ("y.bin", "in/y.gltf")])
def test_written_uris_never_collide(tmp_path, image_name, output):
    """An image named like the output's own buffer (or the document itself) gets a name of its
    own, copied or kept beside its input: every URI of the written document names a distinct
    file holding what it should (the image's bytes unchanged, the buffer readable)."""
    from surfmaps.gltf import document as gltf_document

    (tmp_path / "in").mkdir()
    (tmp_path / "out").mkdir()
    picture = _gltf_with_image(tmp_path / "in" / "x.gltf", image_name)
    result = run_cli(["tangents", "in/x.gltf", "-o", output], tmp_path)
    assert result.returncode == 0, result.stderr
    written = tmp_path / output
    document = __import__("json").loads(written.read_text())
    image_uri, buffer_uri = document["images"][0]["uri"], document["buffers"][0]["uri"]
    paths = {written.resolve(), (written.parent / image_uri).resolve(),
             (written.parent / buffer_uri).resolve()}
    assert len(paths) == 3, (image_uri, buffer_uri)
    assert (written.parent / image_uri).read_bytes() == picture
    loaded = gltf_document.load(written)
    assert len(loaded.buffers[0]) == document["buffers"][0]["byteLength"]
    assert "TANGENT" in document["meshes"][0]["primitives"][0]["attributes"]


# --- -o into a folder that does not exist yet (issue 21.16) -----------------------------------

@pytest.mark.parametrize("output", ["new/deeper/y.gltf", "new/y.glb", "new/y.obj"])
def test_tangents_and_apply_make_the_output_folder(tmp_path, output):
    """As bake makes its output folder, tangents and apply make the folder ``-o`` names."""
    def named_material(document):
        document["materials"] = [{"name": "M"}]
        document["meshes"][0]["primitives"][0]["material"] = 0

    hostile_corpus.triangle_gltf(tmp_path / "t.gltf", mutate=named_material)
    hostile_corpus.height_png(tmp_path / "h_height.png")
    hostile_corpus.material_toml(tmp_path / "m.toml", "h_height.png")
    tangents = run_cli(["tangents", "t.gltf", "-o", f"a/{output}"], tmp_path)
    assert tangents.returncode == 0, tangents.stderr
    assert (tmp_path / "a" / output).is_file()
    if output.endswith(".obj"):
        return
    apply = run_cli(["apply", "t.gltf", "-m", "M=m.toml", "-o", f"b/{output}", "--no-validate"],
                    tmp_path)
    assert apply.returncode == 0, apply.stderr
    assert (tmp_path / "b" / output).is_file()


def test_an_output_folder_that_cannot_be_made_is_one_line(tmp_path):
    hostile_corpus.triangle_gltf(tmp_path / "t.gltf")
    (tmp_path / "file").write_text("a file, not a folder")
    result = run_cli(["tangents", "t.gltf", "-o", "file/new/y.gltf"], tmp_path)
    lines = result.stderr.decode().splitlines()
    assert result.returncode == 1 and len(lines) == 1 and "cannot be made" in lines[0], lines


def test_a_failed_save_removes_the_folders_it_made(tmp_path, monkeypatch):
    """All or none: when the write fails, the folders made for it are gone again."""
    from surfmaps.gltf import document as gltf_document
    from surfmaps.gltf import save as gltf_save

    hostile_corpus.triangle_gltf(tmp_path / "t.gltf")
    doc = gltf_document.load(tmp_path / "t.gltf")

    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(gltf_save.os, "replace", full_disk)
    with pytest.raises(OSError):
        gltf_save.save(doc, tmp_path / "new" / "deeper" / "y.gltf")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.gltf"]
