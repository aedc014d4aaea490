"""Run configuration: schema, loading (YAML + ``--set`` overrides) and plugin resolution."""

from ehdframe.config.assemble import ResolvedComponents, resolve
from ehdframe.config.loading import load_config, validate_config
from ehdframe.config.schema import RunConfig
from ehdframe.errors import ConfigError

__all__ = ["ConfigError", "ResolvedComponents", "RunConfig", "load_config", "resolve",
           "validate_config"]
