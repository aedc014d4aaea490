"""Exception types. User errors become exit code 2 in the CLI; never a traceback."""


class EhdframeError(Exception):
    """Base class of every ehdframe exception."""


class ConfigError(EhdframeError):
    """Invalid user input: names the field path, the bad value and what is allowed."""


class PluginError(EhdframeError):
    """A plugin is missing, duplicated or malformed."""


class NumericalFailure(EhdframeError):
    """The simulation reached a numerical singularity (NaN, pinch-off, self-intersection).

    ``status`` is the summary status to report: ``"breakup"`` or ``"failed"``.
    """

    def __init__(self, message: str, status: str = "failed"):
        super().__init__(message)
        self.status = status
