"""dlcrunner: design-load-case campaigns for wind turbines that support grid frequency."""

__version__ = "0.2.0"

from dlcrunner._kernel_cache import configure_numba_cache as _configure_numba_cache

_configure_numba_cache()
