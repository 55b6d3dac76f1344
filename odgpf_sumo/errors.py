"""Exceptions that the command line reports as one ``error: ...`` line."""


class UserError(Exception):
    """Bad input from the user: a path, a config key, a value, a scenario that does not fit."""


class ConfigError(UserError):
    """A configuration value or key is invalid."""


class NetworkError(UserError):
    """A network folder or file cannot be used."""


class ScenarioError(UserError):
    """The scenario does not fit the network."""
