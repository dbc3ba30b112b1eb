"""surfmaps.batch: planning (pure), the manifest behind -u, running on executors, fault tolerance."""

from __future__ import annotations

import concurrent.futures as cf
import os
import time
from pathlib import Path

import pytest

from surfmaps import __version__, batch
from surfmaps.errors import UsageError
from surfmaps.files import images
from surfmaps.maps import convert, normals

from test_batch_tree import height_field, make_tree


def files_under(folder: Path) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}


def write_heights(folder: Path, count: int, size: int = 32, prefix: str = "m") -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in range(count):
        path = folder / f"{prefix}{i:02d}_height.png"
        images.write_image(path, height_field(i, size, size), bits=16)
        paths.append(path)
    return paths


def age(paths, seconds=60):
    """Move mtimes into the past, as for files that were not just written (see _RACY_NS)."""
    past = time.time() - seconds
    for path in paths:
        os.utime(path, (past, past))


def outputs_state(folder: Path) -> dict[str, tuple[int, bytes]]:
    return {key: ((folder / key).stat().st_mtime_ns, (folder / key).read_bytes())
            for key in files_under(folder) if not key.startswith(".")}


# --- hints and templates ------------------------------------------------------------------

@pytest.mark.parametrize("stem, hint", [
    ("rock_height", "_height"), ("Rock_Height_2K", "_Height_2K"), ("rock_disp-4k", "_disp-4k"),
    ("rock_displacement", "_displacement"), ("rock_bump_1024", "_bump_1024"), ("rock_h", "_h"),
    ("rock", None), ("_height", None), ("photo_hat", None), ("rock_normal", None),
])
def test_height_hint(stem, hint):
    assert batch.height_hint(stem) == hint


@pytest.mark.parametrize("template, bits, words", [
    ("{stem}_{nope}.png", 8, "bad field"),
    ("{stem}.jpg", 8, "cannot write"),
    ("{stem}.png", "half", "take sample types"),
    ("../{stem}.png", 8, "inside the output folder"),
    ("/abs/{stem}.png", 8, "inside the output folder"),
])
def test_bad_templates_are_usage_errors(template, bits, words):
    with pytest.raises(UsageError, match=words):
        batch.BatchOptions(template=template, bits=bits)


def test_nothing_to_write_is_a_usage_error():
    with pytest.raises(UsageError, match="nothing to write"):
        batch.BatchOptions(template=None)


# --- planning -----------------------------------------------------------------------------

def test_plan_is_pure_sorted_and_mirrors_sub_folders(tmp_path):
    tree = make_tree(tmp_path / "lib", locked=False)
    before = files_under(tree.root)
    plan = batch.plan(tree.root, tmp_path / "out")
    assert not (tmp_path / "out").exists() and files_under(tree.root) == before
    keys = [job.key for job in plan.jobs]
    assert keys == sorted(keys)
    assert set(keys) == set(tree.good) | set(tree.bad)
    job = next(job for job in plan.jobs if job.key == "Ünïcode dossier/café crème_height.png")
    assert job.normal_path == str(tmp_path / "out/Ünïcode dossier/café crème_height_normal.png")
    assert job.packed_path is None and job.options == normals.NormalOptions()
    assert plan.ignored == len(tree.other)
    assert not plan.problems


def test_plan_include_exclude_match_paths_and_names(tmp_path):
    tree = make_tree(tmp_path / "lib", locked=False)
    only_stone = batch.plan(tree.root, tmp_path / "out", batch.BatchOptions(include=("stone/*",)))
    assert {job.key for job in only_stone.jobs} == {k for k in tree.good if k.startswith("stone/")}
    no_exr = batch.plan(tree.root, tmp_path / "out", batch.BatchOptions(exclude=("*.exr",)))
    assert all(not job.key.endswith(".exr") for job in no_exr.jobs)
    assert any(job.key.endswith(".tif") for job in no_exr.jobs)


def test_plan_hint_override_and_all_images(tmp_path):
    write_heights(tmp_path / "lib", 2)
    images.write_image(tmp_path / "lib/rock_hgt.png", height_field(1, 32, 32))
    images.write_image(tmp_path / "lib/albedo.png", height_field(2, 32, 32))
    custom = batch.plan(tmp_path / "lib", tmp_path / "out", batch.BatchOptions(hints=("_hgt",)))
    assert [job.key for job in custom.jobs] == ["rock_hgt.png"]
    everything = batch.plan(tmp_path / "lib", tmp_path / "out", batch.BatchOptions(hints=None))
    assert len(everything.jobs) == 4


def test_template_fields_and_packed_outputs(tmp_path):
    write_heights(tmp_path / "lib/sub", 1)
    with pytest.raises(UsageError, match="take sample types"):  # .png cannot hold half floats
        batch.BatchOptions(template="{name}_n.png", bits="half")
    ext_plan = batch.plan(tmp_path / "lib", tmp_path / "out", batch.BatchOptions(
        template="{name}_n.{ext}", bits="half"))  # the ending comes from the input: per job
    assert not ext_plan.jobs and "take sample types" in ext_plan.problems[0].reason
    options = batch.BatchOptions(template="normals/{name}_n.tif",
                                 packed_template="{name}_packed.exr", bits="half")
    (job,) = batch.plan(tmp_path / "lib", tmp_path / "out", options).jobs
    assert job.normal_path == str(tmp_path / "out/sub/normals/m00_n.tif")
    assert job.packed_path == str(tmp_path / "out/sub/m00_packed.exr")


def test_two_inputs_claiming_one_output_is_a_problem_not_a_crash(tmp_path):
    (tmp_path / "lib").mkdir()
    images.write_image(tmp_path / "lib/rock_height.png", height_field(1, 32, 32), bits=8)
    images.write_image(tmp_path / "lib/rock_disp.png", height_field(2, 32, 32), bits=8)
    plan = batch.plan(tmp_path / "lib", tmp_path / "out",
                      batch.BatchOptions(template="{name}_normal.png"))
    assert [job.key for job in plan.jobs] == ["rock_disp.png"]
    (problem,) = plan.problems
    assert problem.path.endswith("rock_height.png") and "already planned" in problem.reason


def test_outputs_inside_the_input_folder_are_not_read_back(tmp_path):
    write_heights(tmp_path / "lib", 2)
    summary = batch.run(batch.plan(tmp_path / "lib", tmp_path / "lib"), jobs=1)
    assert summary.done == 2
    again = batch.plan(tmp_path / "lib", tmp_path / "lib", batch.BatchOptions(hints=None))
    assert [job.key for job in again.jobs] == ["m00_height.png", "m01_height.png"]
    nested = batch.plan(tmp_path / "lib", tmp_path / "lib/out", batch.BatchOptions(hints=None))
    assert len(nested.jobs) == 4  # the two maps and the two outputs next to them, not lib/out
    batch.run(nested, jobs=1)
    assert len(batch.plan(tmp_path / "lib", tmp_path / "lib/out",
                          batch.BatchOptions(hints=None)).jobs) == 4


def test_plan_of_one_file_and_only(tmp_path):
    write_heights(tmp_path / "lib/sub", 3)
    (job,) = batch.plan(tmp_path / "lib/sub/m01_height.png", tmp_path / "out").jobs
    assert job.normal_path == str(tmp_path / "out/m01_height_normal.png")
    (job,) = batch.plan(tmp_path / "lib", tmp_path / "out", only=("sub/m02_height.png",)).jobs
    assert job.normal_path == str(tmp_path / "out/sub/m02_height_normal.png")
    with pytest.raises(UsageError, match="no such"):
        batch.plan(tmp_path / "missing", tmp_path / "out")


# --- running ------------------------------------------------------------------------------

def test_run_converts_good_reports_bad_and_leaves_nothing_partial(tmp_path):
    tree = make_tree(tmp_path / "lib", locked=False)
    seen = []
    summary = batch.run(batch.plan(tree.root, tmp_path / "out"), jobs=2, on_result=seen.append)
    assert summary.done == len(tree.good) and summary.failed == len(tree.bad)
    assert summary.exit_code == 1 and len(seen) == summary.planned
    reasons = {result.key: result.reason for result in seen if result.status == batch.FAILED}
    for key, word in tree.bad.items():
        assert reasons[key].startswith(str(tree.root / key)) and word in reasons[key], reasons[key]
        assert "\n" not in reasons[key]
    written = {k for k in files_under(tmp_path / "out") if not k.startswith(".")}
    assert written == {os.path.splitext(k)[0] + "_normal.png" for k in tree.good}
    for key in written:
        image = images.read_image(tmp_path / "out" / key)
        assert image.channels == 3 and image.sample_type == "uint8"
    assert not [k for k in files_under(tmp_path / "out") if ".tmp" in k]
    assert summary.stage_seconds["decode"] > 0 and summary.bytes > 0


def test_outputs_are_deterministic_across_executors(tmp_path):
    write_heights(tmp_path / "lib", 6, size=48)
    batch.run(batch.plan(tmp_path / "lib", tmp_path / "a"), jobs=2)
    with cf.ThreadPoolExecutor(3) as pool:
        batch.run(batch.plan(tmp_path / "lib", tmp_path / "b"), executor=pool)
    a, b = outputs_state(tmp_path / "a"), outputs_state(tmp_path / "b")
    assert a.keys() == b.keys() and len(a) == 6
    assert all(a[key][1] == b[key][1] for key in a)


def test_update_on_a_finished_batch_does_no_work(tmp_path):
    inputs = write_heights(tmp_path / "lib", 5)
    age(inputs)
    plan = batch.plan(tmp_path / "lib", tmp_path / "out")
    assert batch.run(plan, jobs=1).done == 5
    before = outputs_state(tmp_path / "out")
    summary = batch.run(plan, jobs=1, update=True)
    assert (summary.done, summary.up_to_date) == (0, 5)
    assert summary.stage_seconds.get("hash", 0.0) == 0.0  # trusted stamps: nothing re-read
    assert outputs_state(tmp_path / "out") == before


def test_update_redoes_only_what_changed(tmp_path):
    inputs = write_heights(tmp_path / "lib", 5)
    age(inputs)
    plan = batch.plan(tmp_path / "lib", tmp_path / "out")
    batch.run(plan, jobs=1)
    before = outputs_state(tmp_path / "out")

    # Touch without changing content: hashed again, nothing converted.
    os.utime(inputs[1])
    results = []
    summary = batch.run(plan, jobs=1, update=True, on_result=results.append)
    assert (summary.done, summary.up_to_date) == (0, 5)
    assert [r.key for r in results if r.check == "verify"] == ["m01_height.png"]
    assert outputs_state(tmp_path / "out") == before

    # New content in one input: only that one is redone.
    images.write_image(inputs[3], height_field(42, 32, 32), bits=16)
    results = []
    summary = batch.run(plan, jobs=1, update=True, on_result=results.append)
    assert [r.key for r in results if r.status == batch.DONE] == ["m03_height.png"]
    after = outputs_state(tmp_path / "out")
    changed = {key for key in after if after[key] != before[key]}
    assert changed == {"m03_height_normal.png"}

    # A deleted output is redone; a changed parameter redoes everything it touches.
    (tmp_path / "out/m00_height_normal.png").unlink()
    summary = batch.run(plan, jobs=1, update=True)
    assert (summary.done, summary.up_to_date) == (1, 4)
    steeper = batch.plan(tmp_path / "lib", tmp_path / "out",
                         batch.BatchOptions(normal=normals.NormalOptions(scale=0.2)))
    summary = batch.run(steeper, jobs=1, update=True)
    assert (summary.done, summary.up_to_date) == (5, 0)
    assert batch.run(steeper, jobs=1, update=True).done == 0


def test_manifest_records_hash_parameters_and_version(tmp_path):
    (source,) = write_heights(tmp_path / "lib", 1)
    plan = batch.plan(tmp_path / "lib", tmp_path / "out")
    batch.run(plan, jobs=1)
    manifest = batch.Manifest.load(tmp_path / "out")
    entry = manifest.entries["m00_height_normal.png"]
    assert entry["sha256"] == batch.file_sha256(str(source))
    assert entry["version"] == __version__ and entry["input"] == "m00_height.png"
    assert entry["params"] == plan.jobs[0].params(str(tmp_path / "out"))
    assert not (tmp_path / "out" / batch.JOURNAL_NAME).exists()  # compacted


def test_a_job_is_journaled_by_the_worker_that_finished_it(tmp_path):
    (source,) = write_heights(tmp_path / "lib", 1)
    (job,) = batch.plan(tmp_path / "lib", tmp_path / "out").jobs
    result = batch.execute(job, output_root=str(tmp_path / "out"))
    assert result.status == batch.DONE
    # No compaction happened (as after a SIGKILL of the parent): the journal alone counts.
    assert os.listdir(tmp_path / "out" / batch.JOURNAL_NAME)
    assert batch.Manifest.load(tmp_path / "out").check(job)[0] in ("current", "verify")
    with open(tmp_path / "out" / batch.JOURNAL_NAME / "torn.jsonl", "w") as handle:
        handle.write('{"output": "m00_height_normal.png", "sha')  # a torn last line is ignored
    assert batch.Manifest.load(tmp_path / "out").check(job)[0] in ("current", "verify")


def test_fail_fast_stops_after_the_first_failure(tmp_path):
    write_heights(tmp_path / "lib", 30)
    (tmp_path / "lib/a_height.png").write_bytes(b"")
    summary = batch.run(batch.plan(tmp_path / "lib", tmp_path / "out"), jobs=1, fail_fast=True,
                        max_in_flight=1)
    assert summary.failed == 1 and summary.stopped == "fail-fast"
    assert summary.done == 0 and summary.cancelled == 30 and summary.exit_code == 1


def test_a_worker_that_dies_fails_its_job_and_the_batch_goes_on(tmp_path, monkeypatch):
    if cf.ProcessPoolExecutor()._mp_context.get_start_method() != "fork":
        pytest.skip("needs fork workers to inherit the patched converter")
    write_heights(tmp_path / "lib", 8)
    real = convert.height_to_maps

    def dies_on_m03(path, **kwargs):
        if str(path).endswith("m03_height.png"):
            os._exit(9)  # as if the OOM killer struck
        return real(path, **kwargs)

    monkeypatch.setattr(convert, "height_to_maps", dies_on_m03)
    results = []
    summary = batch.run(batch.plan(tmp_path / "lib", tmp_path / "out"), jobs=2,
                        on_result=results.append)
    assert (summary.done, summary.failed) == (7, 1)
    (failure,) = summary.failures
    assert failure["input"].endswith("m03_height.png") and "worker process died" in failure["reason"]


def test_material_tomls_are_baked_with_their_parameters(tmp_path):
    from surfmaps.material import records as materials

    if not hasattr(materials, "load_material"):
        pytest.skip("surfmaps.material.records.load_material has not landed yet")
    write_heights(tmp_path / "lib/maps", 2)
    (tmp_path / "lib/mats").mkdir()
    (tmp_path / "lib/mats/rock.toml").write_text(
        'height_map = "../maps/m00_height.png"\nscale = 0.1\nfilter = "sobel5"\nbits = 16\n')
    (tmp_path / "lib/mats/bad.toml").write_text('height_map = "../maps/m01_height.png"\nnope = 1\n')
    (tmp_path / "lib/mats/broken.toml").write_text('height_map = "unterminated\n')
    (tmp_path / "lib/scene.toml").write_text('[materials.rock]\nfile = "mats/rock.toml"\n')
    (tmp_path / "lib/tool.toml").write_text('[tool]\nname = "not a material"\n')
    plan = batch.plan(tmp_path / "lib", tmp_path / "out")
    jobs = {job.key: job for job in plan.jobs}
    assert set(jobs) == {"maps/m00_height.png", "maps/m01_height.png"}  # baked once each
    rock = jobs["maps/m00_height.png"]
    assert rock.material.endswith("rock.toml") and rock.options.scale == 0.1
    assert rock.options.filter == "sobel5" and rock.bits == 16
    assert rock.normal_path == str(tmp_path / "out/maps/m00_height_normal.png")
    assert jobs["maps/m01_height.png"].material is None  # by its name, with the defaults
    problems = {Path(problem.path).name: problem.reason for problem in plan.problems}
    assert set(problems) == {"bad.toml", "broken.toml"}
    assert "nope" in problems["bad.toml"] and "TOML" in problems["broken.toml"]
    assert plan.ignored == 2  # scene.toml, tool.toml
    summary = batch.run(plan, jobs=1)
    assert (summary.done, summary.failed) == (2, 2)
    assert images.read_image(rock.normal_path).sample_type == "uint16"
    without = batch.plan(tmp_path / "lib", tmp_path / "out", batch.BatchOptions(materials=False))
    assert all(job.material is None for job in without.jobs) and not without.problems


def test_a_killed_runs_temporary_files_are_removed_and_others_kept(tmp_path):
    write_heights(tmp_path / "lib", 1)
    out = tmp_path / "out"
    out.mkdir()
    stale = out / ".m00_height_normal.abcd1234.tmp.png"  # as files.atomic.atomic_path names them
    other = out / ".m00_height_normal.v2.abcd1234.tmp.png"  # another output's, left alone
    stale.write_bytes(b"\x89PNG half")
    other.write_bytes(b"\x89PNG half")
    batch.run(batch.plan(tmp_path / "lib", out), jobs=1)
    assert not stale.exists() and other.exists()


def test_only_stays_inside_the_input_folder(tmp_path):
    write_heights(tmp_path / "lib", 1)
    with pytest.raises(UsageError, match="inside the input folder"):
        batch.plan(tmp_path / "lib", tmp_path / "out", only=("../lib/m00_height.png",))
