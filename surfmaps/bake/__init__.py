"""Baking scenes into shader-ready assets.

- ``surfmaps.bake.scene``: ``bake_scene(scene, out_dir, formats, validate=)``,
  ``bake_material(material, mesh, out_dir, formats)``, ``load_bake_input(path, mesh)``;
  ``BakeResult`` (outputs, textures, per-target ScenePlans, left_out, seconds per stage).
- ``surfmaps.bake.gltf``: glTF 2.0 writer (.glb / .gltf + .bin), ``SURFMAPS_parallax``
  extension (docs/gltf-extension.md).
- ``surfmaps.bake.osg``: OpenSceneGraph .osgt writer, ``osg_shader_sources(plan)``, and
  ``summary(text)`` that reads every written field back for comparison after an osgconv trip.
- ``surfmaps.bake.textures``: each distinct plan.TextureSource baked to one PNG.

What each material gets is decided in ``surfmaps.material.plan`` only.
"""
