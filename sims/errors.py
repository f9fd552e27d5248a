"""The package's own error: bad input, named.

Every error that a user's input causes (a config key, a file, an option) is a :class:`UserError`
whose message names the key or file, the value and what is allowed; entry points report it as
one line ``error: …`` with exit status 2 (the CLI, :func:`sims.files.start_job` for workflow
jobs), where any other exception is a bug and keeps its traceback.
"""

from __future__ import annotations

__all__ = ["UserError"]


class UserError(ValueError):
    """Bad input; the message names the key or file, the value and what is allowed."""
