"""Errors raised by unthrottled."""
import re

_WHERE = re.compile(r"^(?P<source>.*?):(?P<line>\d+): (?P<key>[A-Za-z_][\w.\[\]]*): (?P<problem>.*)$")


class InputError(ValueError):
    """Bad input (a scenario, a dict, a data file), as the CLI reports it with exit code 2:
    one line ``SOURCE:LINE: key: what is wrong``. ``source``, ``line``, ``key`` and
    ``problem`` are its parts (None where the message has no such part)."""

    def __init__(self, message):
        super().__init__(message)
        match = _WHERE.match(message)
        self.source = match["source"] if match else None
        self.line = int(match["line"]) if match else None
        self.key = match["key"] if match else None
        self.problem = match["problem"] if match else message


class PlanError(RuntimeError):
    """A plan that did not solve (the CLI's exit code 3); ``plan`` holds its result."""

    def __init__(self, message, plan):
        super().__init__(message)
        self.plan = plan
