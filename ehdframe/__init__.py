"""ehdframe: axisymmetric boundary-integral electrohydrodynamics of drops, capsules, vesicles."""

import pluggy

hookimpl = pluggy.HookimplMarker("ehdframe")

__version__ = "0.1.0"
__all__ = ["hookimpl", "__version__"]
