"""bake subpackage."""
