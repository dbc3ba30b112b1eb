"""Executors other than our own process pool: ``executor_from_url`` for ``--executor``."""

from __future__ import annotations

from surfmaps.errors import UsageError


def executor_from_url(url: str):
    """An executor for ``--executor``: ``dask://HOST:PORT`` (or ``tcp://``) connects a
    dask.distributed Client and returns ``(client.get_executor(), client)``.

    Needs the optional extra ``surfmaps[distributed]``; the workers must reach the same paths.
    """
    scheme, _, rest = url.partition("://")
    if scheme not in ("dask", "tcp", "tls") or not rest:
        raise UsageError(f"executor {url!r}: expected dask://HOST:PORT")
    try:
        from dask.distributed import Client
    except ImportError:
        raise UsageError("executor dask://: dask.distributed is not installed "
                         "(pip install 'surfmaps[distributed]')") from None
    address = f"{'tcp' if scheme == 'dask' else scheme}://{rest}"
    try:
        client = Client(address, timeout=10)
    except (OSError, TimeoutError) as error:
        raise UsageError(f"executor {url}: cannot connect to the Dask scheduler: {error}") from None
    return client.get_executor(), client
