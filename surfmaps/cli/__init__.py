"""The surfmaps command line: a thin click skin over the library (installed as surfmaps.cli)."""
