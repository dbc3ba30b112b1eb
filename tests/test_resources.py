"""surfmaps.files.resources: the one resource policy (issue 16.1), unit-level and through the CLI.

Every hostile reference must be refused with one line, exit 1, and the same message whether
the target exists or not; a FIFO must not hang the reader.
"""

from __future__ import annotations

import base64
import json
import os
import subprocess
import sys

import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import ResourceError
from surfmaps.files import resources

from gltf_fixtures import build, grid, normal_material, write_glb, write_gltf


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


@pytest.fixture
def tree(tmp_path):
    """tmp/root/model.gltf (buffer uri data.bin) and its buffer bytes; tmp/ is outside the root."""
    root = tmp_path / "root"
    root.mkdir()
    positions, normals, uvs, indices = grid(2)
    materials, extra = normal_material()
    doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs},
                        "indices": indices, "material": 0}], materials=materials, extra=extra)
    return root, doc, blob


def with_uri(root, doc, blob, uri, where="buffer"):
    """model.gltf in root whose buffer (or image) uri is ``uri``."""
    doc = json.loads(json.dumps(doc))
    if where == "buffer":
        doc["buffers"][0]["uri"] = uri
    else:
        doc["buffers"][0]["uri"] = "data.bin"
        (root / "data.bin").write_bytes(blob)
        doc["images"][0]["uri"] = uri
    path = root / "model.gltf"
    path.write_text(json.dumps(doc))
    return path


def refusal(path, command):
    args = [command, path] + (["-o", path.parent / "out.glb"] if command == "tangents" else [])
    result = run(*args)
    assert result.exit_code == 1, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"surfmaps: {path}: "), lines
    assert not (path.parent / "out.glb").exists()
    return lines[0]


HOSTILE = {
    "absolute": lambda outside: str(outside),
    "dotdot": lambda outside: f"../{outside.name}",
    "encoded-dotdot": lambda outside: f"%2E%2E/{outside.name}",
    "encoded-slash": lambda outside: f"..%2F{outside.name}",
    "file-uri": lambda outside: f"file://{outside}",
}


@pytest.mark.parametrize("where", ["buffer", "image"])
@pytest.mark.parametrize("kind", sorted(HOSTILE))
@pytest.mark.parametrize("command", ["tangents", "bounds"])
def test_escapes_are_refused_alike_whether_the_target_exists(tree, kind, where, command):
    root, doc, blob = tree
    outside = root.parent / "secret.bin"
    path = with_uri(root, doc, blob, HOSTILE[kind](outside), where)
    missing = refusal(path, command)
    outside.write_bytes(blob)  # now the target exists, and is even a valid buffer
    present = refusal(path, command)
    assert missing == present
    assert "outside the root" in present or "schemes" in present


@pytest.mark.parametrize("command", ["tangents", "bounds"])
def test_symlink_escaping_the_root_is_refused_alike(tree, command):
    root, doc, blob = tree
    outside = root.parent / "elsewhere.bin"
    os.symlink(outside, root / "link.bin")
    path = with_uri(root, doc, blob, "link.bin")
    missing = refusal(path, command)
    outside.write_bytes(blob)
    assert refusal(path, command) == missing and "outside the root" in missing


@pytest.mark.parametrize("uri", ["/proc/self/environ", "../../../../../../proc/self/environ",
                                 "/dev/zero", "/etc/passwd"])
def test_kernel_and_system_files_are_refused(tree, uri):
    root, doc, blob = tree
    line = refusal(with_uri(root, doc, blob, uri), "tangents")
    assert "outside the root" in line
    assert "PATH=" not in line and "root:" not in line.split(": ", 2)[-1]


def test_kernel_files_refused_even_when_trusted(tree):
    root, doc, blob = tree
    path = with_uri(root, doc, blob, "/proc/self/environ")
    result = run("bounds", path, "--allow-outside-root")
    assert result.exit_code == 1 and "not a regular file" in result.stderr
    assert "PATH=" not in result.stderr


@pytest.mark.parametrize("where", ["buffer", "image"])
def test_fifo_is_refused_without_hanging(tree, where):
    root, doc, blob = tree
    os.mkfifo(root / "pipe.bin")
    path = with_uri(root, doc, blob, "pipe.bin", where)
    # A subprocess with a timeout: a reader that opened the FIFO would block forever.
    out = subprocess.run([sys.executable, "-m", "surfmaps.cli.main", "tangents", str(path), "-o",
                          str(root / "out.glb")], capture_output=True, text=True, timeout=60)
    assert out.returncode == 1, out.stderr
    assert out.stderr.strip().splitlines() == [f"surfmaps: {path}: "
                                               f"{'buffers[0]' if where == 'buffer' else 'images[0]'}"
                                               ".uri 'pipe.bin': not a regular file"]


def test_fifo_as_the_named_input_does_not_hang(tmp_path):
    os.mkfifo(tmp_path / "model.glb")
    out = subprocess.run([sys.executable, "-m", "surfmaps.cli.main", "bounds",
                          str(tmp_path / "model.glb")], capture_output=True, text=True, timeout=60)
    assert out.returncode == 1 and "not a regular file" in out.stderr


def test_root_and_allow_outside_root_options(tree, monkeypatch):
    root, doc, blob = tree
    (root.parent / "shared.bin").write_bytes(blob)
    path = with_uri(root, doc, blob, "../shared.bin")
    assert run("bounds", path).exit_code == 1
    assert run("bounds", path, "--root", root.parent).exit_code == 0
    assert run("bounds", path, "--allow-outside-root").exit_code == 0
    monkeypatch.chdir(root.parent)  # the cwd holds the input: it is the root
    assert run("bounds", path).exit_code == 0
    result = run("tangents", path, "-o", root / "t.gltf")  # .gltf out: buffer written beside it
    assert result.exit_code == 0, result.output
    assert json.loads((root / "t.gltf").read_text())["buffers"][0]["uri"] == "t.bin"


def test_references_inside_the_root(tree):
    root, doc, blob = tree
    (root / "sub").mkdir()
    (root / "sub" / "my data.bin").write_bytes(blob)
    path = with_uri(root, doc, blob, "sub/my%20data.bin")
    assert run("bounds", path).exit_code == 0
    missing = with_uri(root, doc, blob, "sub/none.bin")
    assert "'sub/none.bin': not found" in refusal(missing, "bounds")


def test_glb_with_hostile_image_uri(tree):
    root, doc, blob = tree
    doc = json.loads(json.dumps(doc))
    doc["images"][0]["uri"] = "../../etc/passwd"
    path = write_glb(root / "model.glb", doc, blob)
    assert "outside the root" in refusal(path, "tangents")


# --- unit level ------------------------------------------------------------------------------


def test_policy_root_rules(tmp_path, monkeypatch):
    (tmp_path / "a").mkdir()
    monkeypatch.chdir(tmp_path)
    assert resources.policy_for(tmp_path / "a" / "m.glb").root == tmp_path.resolve()
    monkeypatch.chdir(tmp_path / "a")
    elsewhere = tmp_path / "b" / "m.glb"
    assert resources.policy_for(elsewhere).root == (tmp_path / "b").resolve()
    assert resources.policy_for(elsewhere, root=tmp_path).root == tmp_path.resolve()


def test_root_prefix_is_not_enough(tmp_path):
    """/x/root2 is not inside /x/root."""
    (tmp_path / "root").mkdir()
    (tmp_path / "root2").mkdir()
    (tmp_path / "root2" / "f.bin").write_bytes(b"x")
    policy = resources.ResourcePolicy(tmp_path.resolve() / "root")
    with pytest.raises(ResourceError, match="outside the root"):
        resources.resolve(policy, tmp_path / "root" / "m.gltf", "../root2/f.bin")


def test_data_uri_size_checked_before_decoding():
    payload = base64.b64encode(b"\0" * 3000).decode()
    mime, data = resources.check_data_uri(f"data:application/octet-stream;base64,{payload}")
    assert mime == "application/octet-stream" and len(data) == 3000
    with pytest.raises(ResourceError, match="more than the 1000 allowed"):
        resources.check_data_uri(f"data:application/octet-stream;base64,{payload}", limit=1000)
    with pytest.raises(ResourceError, match="invalid base64"):
        resources.check_data_uri("data:application/octet-stream;base64,@@@@")


def test_read_bytes_is_bounded(tmp_path):
    (tmp_path / "big").write_bytes(b"x" * 100)
    assert resources.read_bytes(tmp_path / "big") == b"x" * 100
    with pytest.raises(ResourceError, match="more than the 10 allowed"):
        resources.read_bytes(tmp_path / "big", limit=10)
    with pytest.raises(ResourceError, match="not a regular file"):
        resources.read_bytes(tmp_path)


def test_gltf_inside_root_with_data_uri_buffer(tree):
    root, doc, blob = tree
    path = with_uri(root, doc, blob, "data:application/octet-stream;base64,"
                    + base64.b64encode(blob).decode())
    result = run("tangents", path, "-o", root / "o.glb")
    assert result.exit_code == 0, result.output


def test_write_gltf_fixture_round_trips(tree):
    root, doc, blob = tree
    path = write_gltf(root, "plain.gltf", doc, blob)
    assert run("bounds", path).exit_code == 0


def test_plain_paths_are_taken_literally(tmp_path):
    """Material/scene/batch paths (is_uri=False): no percent-decoding, same escape rules."""
    (tmp_path / "a%20b.png").write_bytes(b"x")
    policy = resources.ResourcePolicy(tmp_path.resolve())
    material = tmp_path / "m.toml"
    assert resources.resolve(policy, material, "a%20b.png", is_uri=False).name == "a%20b.png"
    with pytest.raises(ResourceError, match="not found"):
        resources.resolve(policy, material, "a%20b.png")  # as a URI it names "a b.png"
    for hostile in ("../x.png", "/etc/passwd", "file:///etc/passwd", "sub/../../x.png"):
        with pytest.raises(ResourceError, match="outside the root|schemes"):
            resources.resolve(policy, material, hostile, is_uri=False)
