# placegrasp: the C++ library's functions and classes (the `_placegrasp` extension), and
# `placegrasp.distributed`, which runs an experiment's shards on a Dask cluster.
from placegrasp._placegrasp import *  # noqa: F401,F403
from placegrasp._placegrasp import __doc__, __version__  # noqa: F401
