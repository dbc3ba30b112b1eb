"""Editing a user's glTF: open it strictly, run edits on the document in memory, save it
atomically. Every job that changes a user's model (``surfmaps tangents``, ``surfmaps apply``, a
scene's ``[[models]]``) goes through these two functions, so each one gets the same checks on
the way in (surfmaps.gltf.document.load, under the resource policy) and the same all-or-none
write on the way out (surfmaps.gltf.save.save); an edit only changes the document.
"""

from __future__ import annotations

import os
from typing import Callable, Sequence

from surfmaps.files.resources import ResourcePolicy
from surfmaps.gltf import document as gltf_document
from surfmaps.gltf import save as gltf_save
from surfmaps.gltf.accessors import GltfDocument

#: An edit: takes the open document, changes it in place, returns its report.
Edit = Callable[[GltfDocument], object]


def open_and_edit(source: str | os.PathLike, edits: Sequence[Edit], *,
                  policy: ResourcePolicy | None = None) -> tuple[GltfDocument, list]:
    """Load the .glb/.gltf ``source`` (every reference checked against ``policy``, default:
    the source's own folder) and run ``edits`` on it in order. Returns (the edited document,
    each edit's report). Nothing is written; an edit that raises stops here."""
    document = gltf_document.load(source, policy)
    return document, [edit(document) for edit in edits]


def edit_file(source: str | os.PathLike, output: str | os.PathLike, edits: Sequence[Edit], *,
              policy: ResourcePolicy | None = None) -> tuple[list, list[str]]:
    """``open_and_edit``, then save the document to ``output`` (.glb, or .gltf + .bin and
    images) all or none. Returns (each edit's report, the files written)."""
    document, reports = open_and_edit(source, edits, policy=policy)
    return reports, gltf_save.save(document, output)
