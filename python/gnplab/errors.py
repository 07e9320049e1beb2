"""gnplab's exceptions. Every error the C++ core reports arrives as one of these (or as a
built-in ValueError for a bad argument); none is an abort."""
import re

__all__ = ["GnplabError", "ScenarioError", "PhysicsFault", "OutputRefused", "RunStopped"]

# "FILE:LINE:COLUMN: error: KEY: message", "FILE:LINE:COLUMN: error: message" or "FILE: error: message"
_LOCATED = re.compile(r"^(?P<file>.*?)(?::(?P<line>\d+):(?P<column>\d+))?: error: (?P<message>.*)$", re.S)
_KEY = re.compile(r"^(?P<key>[A-Za-z_][\w.\[\]]*): (?P<rest>.*)$", re.S)


class GnplabError(Exception):
    """The base of gnplab's own exceptions."""


class ScenarioError(GnplabError, ValueError):
    """A scenario (or a file it reads) that is not valid: ``file``, ``line``, ``column`` (1-based,
    None when the error is about the whole file), ``key`` (the scenario key, when one is at fault)
    and ``message`` say where and what; ``str()`` is gnplab's whole located message."""

    def __init__(self, text):
        super().__init__(text)
        self.file = self.line = self.column = self.key = None
        self.message = text
        m = _LOCATED.match(text)
        if m:
            self.file = m["file"]
            self.line = int(m["line"]) if m["line"] else None
            self.column = int(m["column"]) if m["column"] else None
            self.message = m["message"]
            k = _KEY.match(self.message)
            if k:
                self.key = k["key"]


class PhysicsFault(GnplabError, RuntimeError):
    """The world's state went wrong at a step (a NaN, a body off the pitch): the message names the
    step and the state."""


class OutputRefused(GnplabError, RuntimeError):
    """An output folder gnplab may not replace (a file, a folder that is not a gnplab run's)."""


class RunStopped(GnplabError, RuntimeError):
    """A run stopped while finishing (its held-out tests, its pictures): its folder is as it was."""
